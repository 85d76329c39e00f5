std_msgs/Header header
grab_tamp/PlanStep[] steps
