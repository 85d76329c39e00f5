# Workshop task of the paper's Table I, in the schema an FM must return
# (config/task_spec.schema.json).
goal_text: >-
  Identify the compatible components required to complete the fastening at the
  marked workbench location, complete the fastening, and leave any reusable
  equipment used for the task safely on the workbench.

roles:
  - id: driver
    categories: [screwdriver, power driver]
    unary: [GRASPABLE]
  - id: screw
    categories: [screw]
    unary: [GRASPABLE]
  - id: fastening_target
    categories: [workpiece]
  - id: workbench
    categories: [workbench]
    unary: [PLANAR_SUPPORT]

relations:
  - {role_a: driver, role_b: screw, predicate: FITS_TOOL_HEAD}
  - {role_a: screw, role_b: fastening_target, predicate: FITS_IN}
  - {role_a: workbench, role_b: fastening_target, predicate: NEAR_WORKPIECE}

goals:
  - {predicate: fastened, args: [screw, fastening_target]}
  - {predicate: returned, args: [driver, workbench]}

vocabulary: [screwdriver, power driver, screw, workpiece, workbench, hammer]
region_order: [left_drawer, right_drawer, tool_cabinet]
