# Kitchen variant k09_short_stirrer: the stirrer is too short, and the only long utensils are the two spoons the bowls need
domain: kitchen
description: the stirrer is too short, and the only long utensils are the two spoons the bowls need
feasible: false
infeasible:
  kind: conflict
  reason: a spoon could stir, but both spoons are needed as eating utensils and must be distinct from the stirrer
  expect:  # what the trial must end in, and what its reason must name
    outcome: GROUNDING_FAILURE
    names: [stirrer, eating_utensil]
jitter:
  position: 0.01
  yaw: 0.15
objects:
- id: cup_a
  category: cup
  shape: vessel
  region: countertop
  at: [-0.1, -0.7]
  yaw: 0.0
  size:
    radius: 0.04
    height: 0.1
    depth: 0.09
  rgba: [0.9, 0.9, 0.95, 1]
- id: mug_b
  category: mug
  shape: vessel
  region: countertop
  at: [-0.1, -0.45]
  yaw: 0.0
  size:
    radius: 0.045
    height: 0.095
    depth: 0.085
  rgba: [0.2, 0.4, 0.8, 1]
- id: bowl_small
  category: bowl
  shape: vessel
  region: countertop
  at: [-0.1, -0.2]
  yaw: 0.0
  size:
    radius: 0.065
    height: 0.06
    depth: 0.05
  rgba: [0.95, 0.95, 0.9, 1]
- id: bowl_wide
  category: bowl
  shape: vessel
  region: countertop
  at: [-0.1, 0.05]
  yaw: 0.0
  size:
    radius: 0.09
    height: 0.07
    depth: 0.06
  rgba: [0.8, 0.3, 0.2, 1]
- id: coffee_jar_1
  category: coffee jar
  contains: [coffee]
  shape: vessel
  region: countertop
  at: [-0.1, 0.3]
  yaw: 0.0
  size:
    radius: 0.05
    height: 0.15
    depth: 0.13
  rgba: [0.35, 0.2, 0.1, 1]
- id: pitcher_1
  category: pitcher
  contains: [water]
  shape: vessel
  region: countertop
  at: [-0.1, 0.55]
  yaw: 0.0
  size:
    radius: 0.07
    height: 0.2
    depth: 0.18
  rgba: [0.7, 0.85, 0.95, 1]
- id: soup_pot_1
  category: pot
  contains: [soup]
  shape: vessel
  region: countertop
  at: [0.1, -0.6]
  yaw: 0.0
  size:
    radius: 0.11
    height: 0.16
    depth: 0.14
  rgba: [0.4, 0.4, 0.42, 1]
- id: spoon_narrow
  category: spoon
  shape: stick
  region: D1
  at: [-0.12, 0.0]
  yaw: 1.5708
  size:
    length: 0.16
    width: 0.02
    thickness: 0.01
  rgba: [0.75, 0.75, 0.78, 1]
- id: spoon_serving
  category: spoon
  shape: stick
  region: D1
  at: [-0.05, 0.0]
  yaw: 1.5708
  size:
    length: 0.22
    width: 0.04
    thickness: 0.012
  rgba: [0.7, 0.7, 0.72, 1]
- id: stirrer_short
  category: stirrer
  shape: stick
  region: D1
  at: [0.02, 0.0]
  yaw: 1.5708
  size:
    length: 0.11
    width: 0.008
    thickness: 0.004
  rgba: [0.85, 0.6, 0.4, 1]
goals:
- at: place_1
  holds:
    category: [cup, mug]
    contains: [coffee, water]
    stirred: true
- at: place_2
  holds:
    category: [cup, mug]
    contains: [coffee, water]
    stirred: true
- at: place_1
  holds:
    category: [bowl]
    contains: [soup]
    utensil_that_fits: true
- at: place_2
  holds:
    category: [bowl]
    contains: [soup]
    utensil_that_fits: true
