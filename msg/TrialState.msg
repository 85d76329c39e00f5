# A transition of the coordinator's state machine with its evidence.
std_msgs/Header header
string state
string detail
uint32 inspection_step
uint32 graph_objects
uint32 candidates
uint32 checks
string region
