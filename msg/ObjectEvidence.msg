# Object-level evidence in the world frame (REP-103: metres, radians).
string id
string label
float32 score
string region
string[] views
geometry_msgs/Pose pose
grab_tamp/Measurement length         # oriented bounding box, length >= width
grab_tamp/Measurement width
grab_tamp/Measurement height
grab_tamp/Measurement opening        # cavity rim diameter
grab_tamp/Measurement inner_depth    # cavity depth inside the rim
grab_tamp/Measurement support_height
grab_tamp/Measurement support_length
grab_tamp/Measurement support_width
grab_tamp/Measurement support_area
grab_tamp/Measurement free_area
string tip_type                      # driver tip, or fastener head drive
string[] tip_read_types              # each tip type recognition read, with how often
int32[] tip_read_counts              # (parallel arrays; empty where tip_type was read once)
grab_tamp/Measurement tip_size
grab_tamp/Measurement grasp_width
grab_tamp/Measurement nominal_size   # a screw's shank diameter, a hole's width, as recognised
float64[] thin_end                   # elongated, ends unlike: [x, y, z] from the centre to its thinner end's middle; empty if unknown
