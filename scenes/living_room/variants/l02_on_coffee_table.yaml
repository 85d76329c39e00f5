# Living Room variant l02_on_coffee_table: everything starts on the shared coffee table
domain: living_room
description: everything starts on the shared coffee table
feasible: true
jitter:
  position: 0.01
  yaw: 0.1
objects:
- id: seat_left
  category: seat
  shape: seat
  region: seat_area_left
  at: [0, 0]
  yaw: 0.0
  size:
    length: 0.7
    width: 0.7
    height: 0.45
  rgba: [0.3, 0.35, 0.5, 1]
- id: seat_right
  category: seat
  shape: seat
  region: seat_area_right
  at: [0, 0]
  yaw: 0.0
  size:
    length: 0.7
    width: 0.7
    height: 0.45
  rgba: [0.3, 0.35, 0.5, 1]
- id: left_side_table
  category: side table
  shape: table
  region: left_table_area
  at: [0, 0]
  yaw: 0.0
  size:
    length: 0.5
    width: 0.5
    height: 0.55
  rgba: [0.55, 0.4, 0.28, 1]
- id: right_side_table
  category: side table
  shape: table
  region: right_table_area
  at: [0, 0]
  yaw: 0.0
  size:
    length: 0.5
    width: 0.5
    height: 0.55
  rgba: [0.55, 0.4, 0.28, 1]
- id: coffee_table
  category: coffee table
  shape: table
  region: coffee_table_area
  at: [0, 0]
  yaw: 1.5708
  size:
    length: 1.0
    width: 0.6
    height: 0.45
  rgba: [0.55, 0.4, 0.28, 1]
- id: cup_1
  category: cup
  shape: vessel
  'on': coffee_table
  at: [-0.15, -0.35]
  yaw: 0.0
  size:
    radius: 0.04
    height: 0.1
    depth: 0.09
  rgba: [0.9, 0.9, 0.95, 1]
- id: cup_2
  category: cup
  shape: vessel
  'on': coffee_table
  at: [-0.15, 0.35]
  yaw: 0.0
  size:
    radius: 0.04
    height: 0.1
    depth: 0.09
  rgba: [0.9, 0.9, 0.95, 1]
- id: plate_1
  category: plate
  shape: vessel
  'on': coffee_table
  at: [0.12, -0.22]
  yaw: 0.0
  size:
    radius: 0.1
    height: 0.035
    depth: 0.025
    wall: 0.008
  rgba: [0.95, 0.95, 0.92, 1]
- id: plate_2
  category: plate
  shape: vessel
  'on': coffee_table
  at: [0.12, 0.22]
  yaw: 0.0
  size:
    radius: 0.1
    height: 0.035
    depth: 0.025
    wall: 0.008
  rgba: [0.95, 0.95, 0.92, 1]
- id: remote_1
  category: remote
  shape: block
  'on': coffee_table
  at: [-0.18, 0.0]
  yaw: 1.5708
  size:
    length: 0.18
    width: 0.05
    height: 0.02
  rgba: [0.1, 0.1, 0.12, 1]
goals:
- near_seat: seat_left
  holds:
    category: [cup, mug]
- near_seat: seat_left
  holds:
    category: [plate, snack bowl]
- near_seat: seat_right
  holds:
    category: [cup, mug]
- near_seat: seat_right
  holds:
    category: [plate, snack bowl]
- reachable_from: [seat_left, seat_right]
  holds:
    category: [remote]
