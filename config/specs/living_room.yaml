# Living Room task of the paper's Table I, in the schema an FM must return
# (config/task_spec.schema.json).
goal_text: >-
  Prepare the living room for two people to enjoy refreshments while watching
  television. Provide each person with their own refreshment setting nearby,
  and place the entertainment control where it is accessible to both people.

roles:
  - id: drink_cup
    categories: [cup, mug]
    cardinality: 2
    unary: [OPEN_CAVITY]
  - id: snack_plate
    categories: [plate, snack bowl]
    cardinality: 2
  - id: seat
    categories: [seat]
    cardinality: 2
  - id: personal_table
    categories: [side table]
    cardinality: 2
    unary: [PLANAR_SUPPORT]
  - id: shared_table
    categories: [coffee table]
    unary: [PLANAR_SUPPORT]
  - id: remote
    categories: [remote]

relations:
  # Each person's own table is next to their seat; the shared one next to both.
  - {role_a: personal_table, role_b: seat, predicate: NEAR_SEAT, pairing: per_instance}
  - {role_a: shared_table, role_b: seat, predicate: NEAR_SEAT, pairing: all_instances}
  - {role_a: remote, role_b: shared_table, predicate: FITS_ON}

constraints:
  # A cup and a plate together on each personal table.
  - {kind: set_level, roles: [personal_table, drink_cup, snack_plate], predicate: FITS_SET_ON}

goals:
  - {predicate: on, args: [drink_cup, personal_table]}
  - {predicate: on, args: [snack_plate, personal_table]}
  - {predicate: on, args: [remote, shared_table]}

vocabulary: [cup, mug, plate, snack bowl, tray, remote, side table, coffee table, seat]
region_order: []
