# What the simulator knows about each instance of its segmentation images
# (/camera/<view>/segmentation/image_raw, 32SC1: index into these arrays,
# -1 for background). Only the `sim` detector reads it, through its noise model.
std_msgs/Header header
string[] categories
string[] tip_types        # drive type of a driver or screw head, "" if none
float64[] tip_sizes       # metres, 0 if none
float64[] nominal_sizes   # a screw's shank diameter, a hole's width: metres, 0 if none
