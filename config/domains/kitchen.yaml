# How BuildSymbolicProblem turns a grounded kitchen task into a problem of
# kitchen.pddl: which PDDL type each observed label and region kind has, the
# fixed places of the scene, and what an object of a label brings with it.
domain: kitchen.pddl
object_types:                 # detector label -> PDDL type
  cup: cup
  mug: cup
  bowl: bowl
  spoon: utensil
  stirrer: utensil
  coffee jar: source
  pitcher: source
  pot: source
region_types:                 # region kind -> PDDL type
  surface: surface
  drawer: storage
  cabinet: storage
  bin: storage
openable_kinds: [drawer, cabinet, bin]
location_predicate: at        # (at object region) for where each object was seen
open_predicate: open          # inspected or never-closed regions are open
openable_predicate: openable
constants:                    # names of the spec and the scene that are not observed objects
  coffee: substance
  water: substance
  milk: substance             # no object of the scenes provides it
  soup: substance
  person_1: person
  person_2: person
  place_1: surface            # the two places laid at the table
  place_2: surface
initial_facts:
  - (open place_1)
  - (open place_2)
  - (place-of person_1 place_1)
  - (place-of person_2 place_2)
  - (worktop countertop)      # where the arm works over a dish: the counter (its region id) and the table's places
  - (worktop place_1)
  - (worktop place_2)
label_facts:                  # ?object is the object with that label
  coffee jar: ["(provides ?object coffee)"]
  pitcher: ["(provides ?object water)"]
  pot: ["(provides ?object soup)"]
