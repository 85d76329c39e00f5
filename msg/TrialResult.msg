string SUCCESS=SUCCESS
string GROUNDING_FAILURE=GROUNDING_FAILURE
string PLANNING_FAILURE=PLANNING_FAILURE
string EXECUTION_FAILURE=EXECUTION_FAILURE
string ERROR=ERROR
std_msgs/Header header
string outcome
string reason
string result_json           # the full trial record, as written to the result file
