# The motion primitives that execute each PDDL action (src/motion/primitives.h),
# and which of the action's arguments (0-based positions) are the primitive's
# object, target and region (a region of the map, or a perceived support);
# a place may choose its spot within reach of the perceived objects of some
# categories (toward, within metres).
# SI units.
motion:
  pour_tilt: 1.5          # radians from upright while pouring
  pour_ready_tilt: 1.2    # over the target before and after, short of pouring
  pour_clearance: 0.03    # the source's lowest point stays this far above the target's rim
  stir_strokes: 2         # strokes to the inner floor
  stir_above_floor: 0.004 # a stroke stops this close to the floor perception measured
  hover: 0.05             # a free end waits this far above a rim before it goes in
  insert_depth: 0.03      # an inserted end goes at least this far below the rim, on to the floor where the arm clears the rim
  hole_entry: 0.004       # over a hole (a target with no opening: a workpiece's countersunk hole) the end is let go this far below the top (negative: above),
                          # inside the countersink, so that it cannot tip over on the way in
  fasten_turn: 0.6        # radians the wrist turns a tool on a screw head (1.5 met the forearm with the palm from many stands)
  step_attempts: 3        # runs of a step whose motion failed (IK, planning, collision) before it put anything down

domains:
  kitchen:
    open-region: {primitive: open_region, region: 0}
    close-region: {primitive: close_region, region: 0}
    pour: {primitive: pour, object: 0, target: 2}            # (pour ?s ?x ?v ?ls ?lv)
    stir: {primitive: stir, object: 0, target: 1}            # (stir ?u ?v ?lu ?lv)
    insert-utensil: {primitive: insert, object: 0, target: 1}
    take-out: {primitive: place, object: 0, region: 2}       # (take-out ?v ?from ?to)
    serve: {primitive: place, object: 0, region: 3}          # (serve ?v ?p ?from ?place)
  living_room:
    navigate: {primitive: navigate, region: 1}               # (navigate ?from ?to)
    pick: {primitive: pick, object: 0}
    place-on-support: {primitive: place, object: 0, target: 1, toward: [seat], within: 0.95}  # where each person reaches
  workshop:
    navigate: {primitive: navigate, region: 1}
    open-region: {primitive: open_region, region: 0}
    close-region: {primitive: close_region, region: 0}
    pick: {primitive: pick, object: 0}
    place: {primitive: place, object: 0, region: 1}
    insert-screw: {primitive: insert, object: 0, target: 1}  # (insert-screw ?s ?w ?l)
    fasten: {primitive: fasten, object: 0, target: 1}        # (fasten ?t ?s ?w ?l)
    return-tool: {primitive: place, object: 0, region: 1}    # (return-tool ?t ?l ?w)
