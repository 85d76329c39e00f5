# Test fixture (test/ros/trial_replan.test): k01, but cup_a stands in wall
# cabinet C1, out of the arm's reach, and another cup, cup_d, lies in drawer
# D2. The grounding takes cup_a (C1 is inspected first, D2 last); its take-out
# finds no stand, so the coordinator grounds again without it, inspects D2,
# and serves cup_d instead.
domain: kitchen
description: cup_a out of reach in C1, cup_d in D2
feasible: true
jitter:
  position: 0.01
  yaw: 0.15
objects:
- id: cup_a
  category: cup
  shape: vessel
  region: C1
  at: [0.0, 0.0]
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
- id: stirrer_1
  category: stirrer
  shape: stick
  region: D1
  at: [0.02, 0.0]
  yaw: 1.5708
  size:
    length: 0.2
    width: 0.008
    thickness: 0.004
  rgba: [0.85, 0.7, 0.5, 1]
- id: cup_d
  category: cup
  shape: vessel
  region: D2
  at: [0.0, 0.0]
  yaw: 0.0
  size:
    radius: 0.04
    height: 0.1
    depth: 0.09
  rgba: [0.95, 0.85, 0.3, 1]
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
