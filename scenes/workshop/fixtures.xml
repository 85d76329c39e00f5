<!-- Workshop fixtures, included in <worldbody>: the workbench (its top is
     where the workpiece is fastened and tools are left), a chest with the
     left drawer and one with the right drawer, the tool cabinet (a hinged
     door) on the bench's right end, and the three fixed scene cameras. Each
     region has a site "region_<id>" at the centre of its floor. Articulations
     are springs towards their reference; opening moves the reference. -->
<mujocoinclude>
  <geom name="floor" type="plane" size="6 6 0.1" rgba="0.6 0.6 0.58 1"/>
  <light name="ceiling" pos="0.6 0 3" dir="0 0 -1" diffuse="0.7 0.7 0.7" directional="true"/>
  <light name="fill" pos="-1 0 2.5" dir="0.6 0 -0.8" diffuse="0.3 0.3 0.3" directional="true"/>
  <camera name="front" pos="-0.3 0 1.95" xyaxes="0 -1 0 0.6 0 0.8" fovy="75"/>
  <camera name="left" pos="0.5 2.0 1.8" xyaxes="-1 0 0 0 -0.6 0.8" fovy="65"/>
  <camera name="right" pos="0.5 -2.0 1.8" xyaxes="1 0 0 0 0.6 0.8" fovy="65"/>

  <!-- The workbench: top at z = 0.9. -->
  <geom name="workbench_top" type="box" size="0.35 0.8 0.025" pos="1.2 0 0.875" rgba="0.7 0.55 0.35 1"/>
  <geom name="workbench_leg_1" type="box" size="0.03 0.03 0.425" pos="0.9 -0.75 0.425" rgba="0.35 0.35 0.38 1"/>
  <geom name="workbench_leg_2" type="box" size="0.03 0.03 0.425" pos="0.9 0.75 0.425" rgba="0.35 0.35 0.38 1"/>
  <geom name="workbench_leg_3" type="box" size="0.03 0.03 0.425" pos="1.5 -0.75 0.425" rgba="0.35 0.35 0.38 1"/>
  <geom name="workbench_leg_4" type="box" size="0.03 0.03 0.425" pos="1.5 0.75 0.425" rgba="0.35 0.35 0.38 1"/>
  <site name="region_workbench" pos="1.1 0 0.9" size="0.01"/>

  <!-- left_drawer: a chest of one drawer that slides out towards the robot (-x). -->
  <geom name="left_drawer_chest" type="box" size="0.3 0.28 0.36" pos="1.2 1.15 0.36" rgba="0.45 0.47 0.5 1" contype="0" conaffinity="0"/>
  <geom name="left_drawer_chest_top" type="box" size="0.31 0.29 0.015" pos="1.2 1.15 0.735" rgba="0.4 0.42 0.45 1"/>
  <body name="left_drawer" pos="0.89 1.15 0.6">
    <joint name="left_drawer_slide" type="slide" axis="-1 0 0" range="0 0.4" damping="30" stiffness="300"/>
    <geom name="left_drawer_front" type="box" size="0.012 0.26 0.1" rgba="0.5 0.52 0.56 1"/>
    <geom name="left_drawer_handle" type="capsule" fromto="-0.03 -0.08 0.04 -0.03 0.08 0.04" size="0.008" rgba="0.2 0.2 0.2 1"/>
    <geom name="left_drawer_bottom" type="box" size="0.24 0.22 0.008" pos="0.26 0 -0.085" rgba="0.48 0.5 0.53 1"/>
    <geom name="left_drawer_back" type="box" size="0.008 0.22 0.06" pos="0.5 0 -0.03" rgba="0.48 0.5 0.53 1"/>
    <geom name="left_drawer_side_l" type="box" size="0.24 0.008 0.06" pos="0.26 0.22 -0.03" rgba="0.48 0.5 0.53 1"/>
    <geom name="left_drawer_side_r" type="box" size="0.24 0.008 0.06" pos="0.26 -0.22 -0.03" rgba="0.48 0.5 0.53 1"/>
    <site name="region_left_drawer" pos="0.26 0 -0.077" size="0.01"/>
  </body>
  <!-- right_drawer: a chest of one drawer that slides out towards the robot (-x). -->
  <geom name="right_drawer_chest" type="box" size="0.3 0.28 0.36" pos="1.2 -1.15 0.36" rgba="0.45 0.47 0.5 1" contype="0" conaffinity="0"/>
  <geom name="right_drawer_chest_top" type="box" size="0.31 0.29 0.015" pos="1.2 -1.15 0.735" rgba="0.4 0.42 0.45 1"/>
  <body name="right_drawer" pos="0.89 -1.15 0.6">
    <joint name="right_drawer_slide" type="slide" axis="-1 0 0" range="0 0.4" damping="30" stiffness="300"/>
    <geom name="right_drawer_front" type="box" size="0.012 0.26 0.1" rgba="0.5 0.52 0.56 1"/>
    <geom name="right_drawer_handle" type="capsule" fromto="-0.03 -0.08 0.04 -0.03 0.08 0.04" size="0.008" rgba="0.2 0.2 0.2 1"/>
    <geom name="right_drawer_bottom" type="box" size="0.24 0.22 0.008" pos="0.26 0 -0.085" rgba="0.48 0.5 0.53 1"/>
    <geom name="right_drawer_back" type="box" size="0.008 0.22 0.06" pos="0.5 0 -0.03" rgba="0.48 0.5 0.53 1"/>
    <geom name="right_drawer_side_l" type="box" size="0.24 0.008 0.06" pos="0.26 0.22 -0.03" rgba="0.48 0.5 0.53 1"/>
    <geom name="right_drawer_side_r" type="box" size="0.24 0.008 0.06" pos="0.26 -0.22 -0.03" rgba="0.48 0.5 0.53 1"/>
    <site name="region_right_drawer" pos="0.26 0 -0.077" size="0.01"/>
  </body>

  <!-- The tool cabinet, standing on the bench's right end beside the work:
       low enough for the arm to reach in (its shoulder is at 0.94 m), and
       seen into through its open door by the front camera. Its door hinges
       on the right edge and swings out towards the robot. -->
  <geom name="tool_cabinet_bottom" type="box" size="0.16 0.2 0.01" pos="1.25 -0.58 0.91" rgba="0.55 0.2 0.18 1"/>
  <geom name="tool_cabinet_top" type="box" size="0.16 0.2 0.01" pos="1.25 -0.58 1.23" rgba="0.55 0.2 0.18 1"/>
  <geom name="tool_cabinet_back" type="box" size="0.01 0.2 0.15" pos="1.41 -0.58 1.07" rgba="0.55 0.2 0.18 1"/>
  <geom name="tool_cabinet_side_l" type="box" size="0.16 0.01 0.15" pos="1.25 -0.38 1.07" rgba="0.55 0.2 0.18 1"/>
  <geom name="tool_cabinet_side_r" type="box" size="0.16 0.01 0.15" pos="1.25 -0.78 1.07" rgba="0.55 0.2 0.18 1"/>
  <site name="region_tool_cabinet" pos="1.25 -0.58 0.92" size="0.01"/>
  <body name="tool_cabinet_door" pos="1.08 -0.78 1.07">
    <joint name="tool_cabinet_hinge" type="hinge" axis="0 0 1" range="0 1.75" damping="5" stiffness="30"/>
    <geom name="tool_cabinet_door_panel" type="box" size="0.01 0.2 0.16" pos="0 0.2 0" rgba="0.6 0.22 0.2 1"/>
    <geom name="tool_cabinet_knob" type="sphere" size="0.015" pos="-0.025 0.36 0" rgba="0.3 0.3 0.3 1"/>
  </body>
</mujocoinclude>
