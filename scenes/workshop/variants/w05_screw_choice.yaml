# Workshop variant w05_screw_choice: a screw too thin for the hole and one that fits
domain: workshop
description: a screw too thin for the hole and one that fits
feasible: true
jitter:
  position: 0.008
  yaw: 0.1
objects:
- id: workpiece_1
  category: workpiece
  shape: workpiece
  region: workbench
  at: [0.0, 0.1]
  yaw: 0.0
  size:
    length: 0.1
    width: 0.08
    height: 0.04
    hole: 0.0045
  rgba: [0.75, 0.6, 0.4, 1]
- id: screw_thin_1
  category: screw
  shape: screw
  region: left_drawer
  at: [-0.1, -0.1]
  yaw: 0.0
  size:
    length: 0.03
    shank_radius: 0.0014
    head_radius: 0.0028
    tip_size: 0.002
  tip: phillips
  rgba: [0.7, 0.7, 0.72, 1]
- id: screw_phillips_1
  category: screw
  shape: screw
  region: left_drawer
  at: [-0.1, 0.1]
  yaw: 0.0
  size:
    length: 0.03
    shank_radius: 0.002
    head_radius: 0.004
    tip_size: 0.002
  tip: phillips
  rgba: [0.7, 0.7, 0.72, 1]
- id: driver_phillips_1
  category: screwdriver
  shape: driver
  region: tool_cabinet
  at: [-0.1, 0.0]
  yaw: 0.0
  size:
    length: 0.2
    handle_radius: 0.018
    shaft_radius: 0.003
    tip_size: 0.002
  tip: phillips
  rgba: [0.85, 0.6, 0.1, 1]
goals:
- fastened_at: workpiece_1/hole
  screw_fits_hole: true
  driver_fits_screw: true
- 'on': workbench
  holds:
    category: [screwdriver, power driver]
    used: true
