# Thresholds of the process model (scenes/process_model.h): when physical
# states earn contents, stirred and fastened. Metres and radians.
pour_tilt: 1.4            # a source pours once tilted this far from upright
pour_reach: 0.05          # its opening within this (planar) of the target's opening
pour_height: 0.25         # and at most this far above it
stir_floor: 0.012         # a stirrer's end this close to the inner floor reaches the bottom
tip_reach: 0.01           # a driver's tip this close to a screw head engages it
tip_size_tolerance: 0.0005
hole_tolerance: 0.003     # a screw axis this close to the hole's centre stands in it
hole_max_clearance: 0.001 # a shank this much thinner than the hole does not hold
