# Free-form relation and requirement names an FM may use, per predicate of the
# vocabulary. Matching ignores case, punctuation and word order.
OPEN_CAVITY:      [open cavity, has cavity, hollow, can hold liquid, open container, has opening, concave]
ELONGATED_OBJECT: [elongated, long, long and thin, slender, long enough, rod shaped, stick like]
PLANAR_SUPPORT:   [planar support, flat surface, flat top, can support, surface, table top, supports objects]
GRASPABLE:        [graspable, can be grasped, pickable, can be picked up, holdable, fits gripper]
INSERTABLE_IN:    [insertable in, fits inside, fits into, can be inserted into, goes into, fits in opening, can enter]
REACHES_BOTTOM:   [reaches bottom, long enough to reach the bottom, reaches the bottom of, deep enough reach, touches bottom]
FITS_ON:          [fits on, can rest on, rests on, placeable on, can be placed on, sits on]
FITS_SET_ON:      [fits set on, all fit on, set fits on, together fit on, fit together on]
NEAR_SEAT:        [near seat, next to seat, close to seat, reachable from seat, beside seat, within reach of seat]
FITS_TOOL_HEAD:   [fits tool head, tip matches head, matches screw head, bit fits, driver fits screw, compatible tip]
FITS_IN:          [fits in hole, fits hole, screw fits hole, goes into hole, matches hole, shank fits]
NEAR_WORKPIECE:   [near workpiece, close to workpiece, next to workpiece, within reach of workpiece, beside workpiece]
