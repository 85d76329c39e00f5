# An inspectable region (drawer, cabinet, bin) or an open surface.
string id
string kind
bool inspected
bool open                    # its door or drawer stands open (open surfaces always)
string[] contains
geometry_msgs/Pose pose
