# How BuildSymbolicProblem turns a grounded workshop task into a problem of
# workshop.pddl. The workbench is both an observed object (with its support
# evidence) and a region; it becomes one PDDL object of type surface.
domain: workshop.pddl
object_types:                 # detector label -> PDDL type
  screwdriver: tool
  power driver: tool
  screw: screw
  workpiece: workpiece
  workbench: surface
  hammer: other
region_types:                 # region kind -> PDDL type
  surface: surface
  drawer: storage
  cabinet: storage
  floor: location
openable_kinds: [drawer, cabinet]
location_predicate: at        # (at object region) for where each object was seen
open_predicate: open          # inspected or never-closed regions are open
openable_predicate: openable
constants:
  home: location              # where the robot starts
initial_facts:
  - (robot-at home)
  - (hand-empty)
  - (worktop workbench)       # where a screw is inserted and fastened (the region's id)
