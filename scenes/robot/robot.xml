<!-- A mobile manipulator with the Google Robot's structure, from primitive
     geoms: a holonomic base (x, y, yaw), a torso, a 7-DoF arm, a parallel-jaw
     gripper and a pan/tilt head with an RGB-D camera. Included in <worldbody>;
     its actuators are in robot_actuators.xml. Units: metres, kilograms, radians:
     the including model needs <compiler angle="radian" autolimits="true"/>.
     Robot geoms (contype 2, conaffinity 1) collide with the world, not with each other. -->
<mujocoinclude>
  <body name="base" pos="0 0 0">
    <joint name="base_x" type="slide" axis="1 0 0" damping="200" range="-5 5"/>
    <joint name="base_y" type="slide" axis="0 1 0" damping="200" range="-5 5"/>
    <joint name="base_yaw" type="hinge" axis="0 0 1" damping="100" range="-3.1416 3.1416"/>
    <geom contype="2" conaffinity="1" name="base_body" type="box" size="0.25 0.22 0.12" pos="0 0 0.14" mass="60" rgba="0.85 0.85 0.88 1"/>
    <geom contype="0" conaffinity="0" name="wheel_fl" type="cylinder" size="0.05 0.02" pos="0.18 0.2 0.05" euler="1.5708 0 0" mass="1" rgba="0.1 0.1 0.1 1"/>
    <geom contype="0" conaffinity="0" name="wheel_fr" type="cylinder" size="0.05 0.02" pos="0.18 -0.2 0.05" euler="1.5708 0 0" mass="1" rgba="0.1 0.1 0.1 1"/>
    <geom contype="0" conaffinity="0" name="wheel_bl" type="cylinder" size="0.05 0.02" pos="-0.18 0.2 0.05" euler="1.5708 0 0" mass="1" rgba="0.1 0.1 0.1 1"/>
    <geom contype="0" conaffinity="0" name="wheel_br" type="cylinder" size="0.05 0.02" pos="-0.18 -0.2 0.05" euler="1.5708 0 0" mass="1" rgba="0.1 0.1 0.1 1"/>
    <body name="torso" pos="0 0 0.26">
      <!-- The column ends 0.2 m under the camera, and a thin neck carries the head: the camera, tilted
           fully down to look into a bin, sees past the column's top edge. -->
      <geom contype="2" conaffinity="1" name="torso_column" type="cylinder" size="0.09 0.35" pos="0 0 0.35" mass="15" rgba="0.85 0.85 0.88 1"/>
      <body name="head" pos="0 0 0.86">
        <joint name="head_pan" type="hinge" axis="0 0 1" damping="2" range="-1.57 1.57"/>
        <geom contype="2" conaffinity="1" name="head_neck" type="cylinder" size="0.025 0.105" pos="0 0 -0.055" mass="0.5" rgba="0.2 0.2 0.2 1"/>
        <body name="head_tilt_link" pos="0 0 0.1">
          <joint name="head_tilt" type="hinge" axis="0 1 0" damping="2" range="-0.8 1.2"/>
          <geom contype="2" conaffinity="1" name="head_shell" type="box" size="0.06 0.1 0.05" mass="1.2" rgba="0.85 0.85 0.88 1"/>
          <camera name="head_camera" pos="0.07 0 0" xyaxes="0 -1 0 0 0 1" fovy="58"/>
        </body>
      </body>
      <body name="shoulder" pos="0.1 0 0.62">
        <joint name="arm_1" type="hinge" axis="0 0 1" damping="3" range="-2.9 2.9"/>
        <geom contype="2" conaffinity="1" name="shoulder_link" type="cylinder" size="0.055 0.05" mass="2.5" rgba="0.3 0.3 0.32 1"/>
        <body name="upper_arm" pos="0 0 0.06">
          <joint name="arm_2" type="hinge" axis="0 1 0" damping="3" range="-1.9 1.9"/>
          <geom contype="2" conaffinity="1" name="upper_arm_link" type="capsule" fromto="0 0 0 0.32 0 0" size="0.045" mass="2" rgba="0.85 0.85 0.88 1"/>
          <body name="upper_arm_roll" pos="0.32 0 0">
            <joint name="arm_3" type="hinge" axis="1 0 0" damping="2" range="-2.9 2.9"/>
            <geom contype="2" conaffinity="1" name="elbow_link" type="cylinder" size="0.042 0.04" euler="0 1.5708 0" mass="1" rgba="0.3 0.3 0.32 1"/>
            <body name="forearm" pos="0.02 0 0">
              <joint name="arm_4" type="hinge" axis="0 1 0" damping="2" range="-2.6 2.6"/>
              <geom contype="2" conaffinity="1" name="forearm_link" type="capsule" fromto="0 0 0 0.26 0 0" size="0.038" mass="1.5" rgba="0.85 0.85 0.88 1"/>
              <body name="wrist_roll" pos="0.3 0 0">
                <joint name="arm_5" type="hinge" axis="1 0 0" damping="1" range="-2.9 2.9"/>
                <geom contype="2" conaffinity="1" name="wrist_roll_link" type="cylinder" size="0.035 0.03" euler="0 1.5708 0" mass="0.6" rgba="0.3 0.3 0.32 1"/>
                <body name="wrist_pitch" pos="0.03 0 0">
                  <joint name="arm_6" type="hinge" axis="0 1 0" damping="1" range="-2.0 2.0"/>
                  <geom contype="2" conaffinity="1" name="wrist_pitch_link" type="capsule" fromto="0 0 0 0.06 0 0" size="0.032" mass="0.5" rgba="0.85 0.85 0.88 1"/>
                  <body name="wrist_yaw" pos="0.06 0 0">
                    <joint name="arm_7" type="hinge" axis="1 0 0" damping="1" range="-2.9 2.9"/>
                    <geom contype="2" conaffinity="1" name="gripper_palm" type="box" size="0.02 0.05 0.025" pos="0.02 0 0" mass="0.4" rgba="0.2 0.2 0.2 1"/>
                    <site name="grasp_site" pos="0.1 0 0" size="0.005"/>
                    <body name="finger_left" pos="0.045 0 0">
                      <joint name="finger_left" type="slide" axis="0 1 0" damping="5" range="0 0.055"/>
                      <geom contype="2" conaffinity="1" name="finger_left_pad" type="box" size="0.035 0.006 0.012" pos="0.035 0.006 0" mass="0.05"
                            friction="1.5 0.02 0.001" rgba="0.15 0.15 0.15 1"/>
                    </body>
                    <body name="finger_right" pos="0.045 0 0">
                      <joint name="finger_right" type="slide" axis="0 -1 0" damping="5" range="0 0.055"/>
                      <geom contype="2" conaffinity="1" name="finger_right_pad" type="box" size="0.035 0.006 0.012" pos="0.035 -0.006 0" mass="0.05"
                            friction="1.5 0.02 0.001" rgba="0.15 0.15 0.15 1"/>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </body>
</mujocoinclude>
