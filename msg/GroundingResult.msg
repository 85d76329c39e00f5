# Result of one grounding round: phi* when sufficient, Delta otherwise.
std_msgs/Header header
string level
bool sufficient
grab_tamp/RoleAssignment[] grounding
float64 score
uint64 groundings_found
bool groundings_complete
grab_tamp/RoleCandidates[] candidates
grab_tamp/CheckRecord[] relation_failures  # per relation no candidate pair satisfies: its closest failing pair
grab_tamp/CheckRecord[] unknown_relations  # candidate pairs whose relation check is unknown: what a closer look may decide
uint32 semantic_checks
uint32 unary_checks
uint32 binary_checks
uint32 set_level_checks
string reason
grab_tamp/ReasonItem[] reason_items
