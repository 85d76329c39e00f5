<!-- Kitchen fixtures, included in <worldbody>: the counter with its top, two
     drawers D1-D2 (slide joints) under it, two wall cabinets C1-C2 (hinged
     doors) above it, a bin B1 beside it, the two places at the table, and
     the three fixed scene cameras. The robot stands at the origin facing +x.
     Each region has a site "region_<id>" at the centre of the floor objects
     are placed on. Closed drawers sit inside the counter and closed doors
     cover the cabinets, so what is in them cannot be seen. Each articulation
     is a spring towards its reference (closed); opening a region moves the
     reference to the open position. The bin's lid collides with the robot
     only (contype 4, conaffinity 2), not with the bin it rests on. -->
<mujocoinclude>
  <geom name="floor" type="plane" size="6 6 0.1" rgba="0.78 0.76 0.72 1"/>
  <light name="ceiling" pos="0.6 0 3" dir="0 0 -1" diffuse="0.7 0.7 0.7" directional="true"/>
  <light name="fill" pos="-1 0 2.5" dir="0.6 0 -0.8" diffuse="0.3 0.3 0.3" directional="true"/>
  <camera name="front" pos="-0.3 0 1.95" xyaxes="0 -1 0 0.6 0 0.8" fovy="75"/>
  <camera name="left" pos="0.5 1.7 1.8" xyaxes="-1 0 0 0 -0.6 0.8" fovy="60"/>
  <camera name="right" pos="0.5 -1.7 1.8" xyaxes="1 0 0 0 0.6 0.8" fovy="70"/>  <!-- wide enough to hold the bin B1 -->

  <!-- The counter: a body 0.88 m high with its top at z = 0.9; drawers open towards the robot (-x). -->
  <geom name="counter_block" type="box" size="0.3 1.0 0.39" pos="1.2 0 0.49" rgba="0.55 0.42 0.3 1" contype="0" conaffinity="0"/>
  <geom name="countertop" type="box" size="0.32 1.02 0.02" pos="1.2 0 0.9" rgba="0.9 0.9 0.87 1"/>
  <site name="region_countertop" pos="1.1 0 0.92" size="0.01"/>

  <body name="D1" pos="0.89 -0.5 0.7">
    <joint name="D1_slide" type="slide" axis="-1 0 0" range="0 0.4" damping="30" stiffness="300"/>
    <geom name="D1_front" type="box" size="0.012 0.26 0.1" rgba="0.62 0.48 0.34 1"/>
    <geom name="D1_handle" type="capsule" fromto="-0.03 -0.08 0.04 -0.03 0.08 0.04" size="0.008" rgba="0.3 0.3 0.3 1"/>
    <geom name="D1_bottom" type="box" size="0.24 0.22 0.008" pos="0.26 0 -0.085" rgba="0.6 0.47 0.33 1"/>
    <geom name="D1_back" type="box" size="0.008 0.22 0.06" pos="0.5 0 -0.03" rgba="0.6 0.47 0.33 1"/>
    <geom name="D1_side_l" type="box" size="0.24 0.008 0.06" pos="0.26 0.22 -0.03" rgba="0.6 0.47 0.33 1"/>
    <geom name="D1_side_r" type="box" size="0.24 0.008 0.06" pos="0.26 -0.22 -0.03" rgba="0.6 0.47 0.33 1"/>
    <site name="region_D1" pos="0.26 0 -0.077" size="0.01"/>
  </body>
  <body name="D2" pos="0.89 0.5 0.7">
    <joint name="D2_slide" type="slide" axis="-1 0 0" range="0 0.4" damping="30" stiffness="300"/>
    <geom name="D2_front" type="box" size="0.012 0.26 0.1" rgba="0.62 0.48 0.34 1"/>
    <geom name="D2_handle" type="capsule" fromto="-0.03 -0.08 0.04 -0.03 0.08 0.04" size="0.008" rgba="0.3 0.3 0.3 1"/>
    <geom name="D2_bottom" type="box" size="0.24 0.22 0.008" pos="0.26 0 -0.085" rgba="0.6 0.47 0.33 1"/>
    <geom name="D2_back" type="box" size="0.008 0.22 0.06" pos="0.5 0 -0.03" rgba="0.6 0.47 0.33 1"/>
    <geom name="D2_side_l" type="box" size="0.24 0.008 0.06" pos="0.26 0.22 -0.03" rgba="0.6 0.47 0.33 1"/>
    <geom name="D2_side_r" type="box" size="0.24 0.008 0.06" pos="0.26 -0.22 -0.03" rgba="0.6 0.47 0.33 1"/>
    <site name="region_D2" pos="0.26 0 -0.077" size="0.01"/>
  </body>

  <!-- Wall cabinets above the counter; each door hinges on its outer edge and opens towards the robot. -->
  <geom name="C1_box_bottom" type="box" size="0.18 0.3 0.01" pos="1.32 -0.5 1.4" rgba="0.85 0.83 0.8 1"/>
  <geom name="C1_box_top" type="box" size="0.18 0.3 0.01" pos="1.32 -0.5 1.8" rgba="0.85 0.83 0.8 1"/>
  <geom name="C1_box_back" type="box" size="0.01 0.3 0.2" pos="1.5 -0.5 1.6" rgba="0.85 0.83 0.8 1"/>
  <geom name="C1_box_side_l" type="box" size="0.18 0.01 0.2" pos="1.32 -0.2 1.6" rgba="0.85 0.83 0.8 1"/>
  <geom name="C1_box_side_r" type="box" size="0.18 0.01 0.2" pos="1.32 -0.8 1.6" rgba="0.85 0.83 0.8 1"/>
  <site name="region_C1" pos="1.32 -0.5 1.41" size="0.01"/>
  <body name="C1_door" pos="1.13 -0.8 1.6">
    <joint name="C1_hinge" type="hinge" axis="0 0 1" range="0 1.75" damping="5" stiffness="30"/>
    <geom name="C1_door_panel" type="box" size="0.01 0.3 0.205" pos="0 0.3 0" rgba="0.8 0.78 0.74 1"/>
    <geom name="C1_door_knob" type="sphere" size="0.015" pos="-0.025 0.55 0" rgba="0.3 0.3 0.3 1"/>
  </body>
  <geom name="C2_box_bottom" type="box" size="0.18 0.3 0.01" pos="1.32 0.5 1.4" rgba="0.85 0.83 0.8 1"/>
  <geom name="C2_box_top" type="box" size="0.18 0.3 0.01" pos="1.32 0.5 1.8" rgba="0.85 0.83 0.8 1"/>
  <geom name="C2_box_back" type="box" size="0.01 0.3 0.2" pos="1.5 0.5 1.6" rgba="0.85 0.83 0.8 1"/>
  <geom name="C2_box_side_l" type="box" size="0.18 0.01 0.2" pos="1.32 0.8 1.6" rgba="0.85 0.83 0.8 1"/>
  <geom name="C2_box_side_r" type="box" size="0.18 0.01 0.2" pos="1.32 0.2 1.6" rgba="0.85 0.83 0.8 1"/>
  <site name="region_C2" pos="1.32 0.5 1.41" size="0.01"/>
  <body name="C2_door" pos="1.13 0.8 1.6">
    <joint name="C2_hinge" type="hinge" axis="0 0 -1" range="0 1.75" damping="5" stiffness="30"/>
    <geom name="C2_door_panel" type="box" size="0.01 0.3 0.205" pos="0 -0.3 0" rgba="0.8 0.78 0.74 1"/>
    <geom name="C2_door_knob" type="sphere" size="0.015" pos="-0.025 -0.55 0" rgba="0.3 0.3 0.3 1"/>
  </body>

  <!-- The bin beside the counter, on a stand that brings its floor to 0.4 m: the arm (shoulder 0.94 m
       up, 0.8 m long) reaches down to it, and the head looks into it once its lid swings up. -->
  <geom name="B1_stand" type="box" size="0.15 0.15 0.19" pos="0.75 -0.95 0.19" rgba="0.25 0.3 0.28 1"/>
  <geom name="B1_floor" type="box" size="0.16 0.16 0.01" pos="0.75 -0.95 0.39" rgba="0.3 0.4 0.35 1"/>
  <geom name="B1_wall_n" type="box" size="0.16 0.01 0.13" pos="0.75 -0.8 0.51" rgba="0.3 0.4 0.35 1"/>
  <geom name="B1_wall_s" type="box" size="0.16 0.01 0.13" pos="0.75 -1.1 0.51" rgba="0.3 0.4 0.35 1"/>
  <geom name="B1_wall_e" type="box" size="0.01 0.16 0.13" pos="0.9 -0.95 0.51" rgba="0.3 0.4 0.35 1"/>
  <geom name="B1_wall_w" type="box" size="0.01 0.16 0.13" pos="0.6 -0.95 0.51" rgba="0.3 0.4 0.35 1"/>
  <site name="region_B1" pos="0.75 -0.95 0.4" size="0.01"/>
  <body name="B1_lid" pos="0.91 -0.95 0.65">
    <joint name="B1_hinge" type="hinge" axis="0 1 0" range="0 1.9" damping="3" stiffness="200"/>
    <geom name="B1_lid_panel" type="box" size="0.165 0.17 0.01" pos="-0.165 0 0" rgba="0.25 0.35 0.3 1" contype="4" conaffinity="2"/>
  </body>

  <!-- The table with the two places where dishes are served. -->
  <geom name="table_top" type="box" size="0.4 0.6 0.02" pos="-0.2 1.6 0.74" rgba="0.7 0.55 0.4 1"/>
  <geom name="table_leg" type="cylinder" size="0.05 0.36" pos="-0.2 1.6 0.36" rgba="0.4 0.3 0.2 1"/>
  <site name="region_place_1" pos="-0.2 1.3 0.76" size="0.01"/>
  <site name="region_place_2" pos="-0.2 1.9 0.76" size="0.01"/>
</mujocoinclude>
