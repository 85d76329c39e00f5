# How BuildSymbolicProblem turns a grounded living-room task into a problem
# of living_room.pddl. Tables are both observed objects (with their support
# evidence) and regions; they become one PDDL object of type support.
domain: living_room.pddl
object_types:                 # detector label -> PDDL type
  cup: item
  mug: item
  plate: item
  snack bowl: item
  tray: item
  remote: item
  side table: support
  coffee table: support
  seat: seat
region_types:                 # region kind -> PDDL type
  surface: support
  floor: location
location_predicate: on        # (on object region) for where each object was seen
constants:
  home: location              # where the robot starts
initial_facts:
  - (robot-at home)
  - (hand-empty)
