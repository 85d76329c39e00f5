<launch>
  <!-- The MuJoCo world alone: one variant of a domain, rendered headless. -->
  <arg name="domain" default="kitchen" doc="kitchen, living_room or workshop"/>
  <arg name="variant" default="k01_counter_and_d1" doc="a file stem in scenes/DOMAIN/variants/"/>
  <arg name="seed" default="0" doc="pose jitter"/>
  <arg name="publish_rate" default="5.0" doc="camera images per second of sim time"/>
  <arg name="preview_rate" default="1.0" doc="RGB previews (/camera/VIEW/rgb/preview, for rviz and the bag) per second of sim time"/>
  <arg name="preview_scale" default="0.5" doc="a preview's size, times the camera's (1: full size)"/>
  <arg name="image_width" default="0" doc="0: the domain's image size (640x480)"/>
  <arg name="image_height" default="0"/>
  <arg name="real_time_factor" default="1.0" doc="sim seconds per wall second; 0 runs as fast as possible"/>
  <arg name="depth_noise" default="0.001" doc="depth sensor noise, stddev in metres (seeded)"/>
  <arg name="pause_when_idle" default="true" doc="step the world only while a trajectory or the gripper moves the robot (lockstep: the same trial each time); false steps it always"/>
  <param name="/use_sim_time" value="true"/>
  <arg name="required" default="true" doc="false: roslaunch keeps running when this node dies (a trial's coordinator reports it)"/>
  <node pkg="grab_tamp" type="sim_bridge_node" name="sim_bridge" output="screen" required="$(arg required)">
    <param name="scenes_dir" value="$(find grab_tamp)/scenes"/>
    <param name="process_config" value="$(find grab_tamp)/scenes/process.yaml"/>
    <param name="domain" value="$(arg domain)"/>
    <param name="variant" value="$(arg variant)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="publish_rate" value="$(arg publish_rate)"/>
    <param name="preview_rate" value="$(arg preview_rate)"/>
    <param name="preview_scale" value="$(arg preview_scale)"/>
    <param name="image_width" value="$(arg image_width)"/>
    <param name="image_height" value="$(arg image_height)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="depth_noise" value="$(arg depth_noise)"/>
    <param name="pause_when_idle" value="$(arg pause_when_idle)"/>
  </node>
</launch>
