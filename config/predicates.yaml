# Thresholds of the predicate vocabulary (SI units: metres, square metres).
# Relations and requirements in a task spec may override any of them through
# their `params`. Every predicate must list every threshold it uses.

uncertainty:
  # A condition is decided only when |slack| >= z * stddev of the evidence
  # involved; closer than that it is "unknown" (too uncertain), not violated.
  z: 2.0

predicates:
  OPEN_CAVITY:        # unary: the rim opening and the depth inside it
    min_opening: 0.04
    min_inner_depth: 0.03
  ELONGATED_OBJECT:   # unary: long and slender
    min_length: 0.10
    min_elongation: 3.0
  PLANAR_SUPPORT:     # unary: a flat top at a usable height
    min_area: 0.04
    min_height: 0.30
    max_height: 1.20
  GRASPABLE:          # unary: within the parallel gripper's stroke
    min_grasp_width: 0.001   # the fingers close to a 0 mm gap (scenes/robot/robot.xml); under 1 mm they hold nothing
    max_grasp_width: 0.085
  INSERTABLE_IN:      # binary: width + clearance <= opening of the container
    clearance: 0.01
  REACHES_BOTTOM:     # binary: length >= inner depth + what the gripper holds above the rim
    min_protrusion: 0.04
  FITS_ON:            # binary: footprint + margin within the top, area within its free area
    edge_margin: 0.02
  NEAR_SEAT:          # binary: planar centre distance of support and seat
    max_distance: 1.1
  FITS_TOOL_HEAD:     # binary: same tip type, sizes within tolerance
    size_tolerance: 0.0005
  FITS_IN:            # binary: hole - max_clearance <= shank <= hole (nominal sizes, as recognised)
    max_clearance: 0.001
  NEAR_WORKPIECE:     # binary: planar centre distance to the workpiece
    max_distance: 0.6
  FITS_SET_ON:        # set: every item fits the top; their footprints / packing efficiency fit the free area
    edge_margin: 0.02
    packing_efficiency: 0.7
