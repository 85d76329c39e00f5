<!-- Position actuators of robot.xml, included in <actuator>. MuJoCo 2.2.2 has
     no position kv: damping lives on the joints. -->
<mujocoinclude>
  <position name="base_x" joint="base_x" kp="4000" ctrlrange="-5 5" forcerange="-800 800"/>
  <position name="base_y" joint="base_y" kp="4000" ctrlrange="-5 5" forcerange="-800 800"/>
  <position name="base_yaw" joint="base_yaw" kp="2000" ctrlrange="-3.1416 3.1416" forcerange="-400 400"/>
  <position name="head_pan" joint="head_pan" kp="20" ctrlrange="-1.57 1.57"/>
  <position name="head_tilt" joint="head_tilt" kp="20" ctrlrange="-0.8 1.2"/>
  <position name="arm_1" joint="arm_1" kp="300" ctrlrange="-2.9 2.9" forcerange="-80 80"/>
  <position name="arm_2" joint="arm_2" kp="300" ctrlrange="-1.9 1.9" forcerange="-80 80"/>
  <position name="arm_3" joint="arm_3" kp="150" ctrlrange="-2.9 2.9" forcerange="-40 40"/>
  <position name="arm_4" joint="arm_4" kp="150" ctrlrange="-2.6 2.6" forcerange="-40 40"/>
  <position name="arm_5" joint="arm_5" kp="50" ctrlrange="-2.9 2.9" forcerange="-15 15"/>
  <position name="arm_6" joint="arm_6" kp="50" ctrlrange="-2.0 2.0" forcerange="-15 15"/>
  <position name="arm_7" joint="arm_7" kp="50" ctrlrange="-2.9 2.9" forcerange="-15 15"/>
  <position name="finger_left" joint="finger_left" kp="300" ctrlrange="0 0.055" forcerange="-40 40"/>
  <position name="finger_right" joint="finger_right" kp="300" ctrlrange="0 0.055" forcerange="-40 40"/>
</mujocoinclude>
