# An inspectable region (drawer, cabinet, bin) or an open surface.
string id
string kind
bool inspected
string[] contains
geometry_msgs/Pose pose
