<launch>
  <!-- The motion executor: plans in, motions on the sim bridge's actions out. -->
  <arg name="domain" default="kitchen" doc="kitchen, living_room or workshop"/>
  <arg name="variant" default="k01_counter_and_d1" doc="the sim bridge's variant: its model is the collision world's"/>
  <arg name="seed" default="0" doc="the motions' sampling"/>
  <arg name="action_timeout" default="120.0" doc="wall seconds a single motion may take"/>
  <arg name="look_before_grasp" default="true" doc="look at an object with the head camera before the hand first reaches for it (needs perception and the observed graph)"/>
  <arg name="look_distance" default="0.55" doc="metres, horizontally, from the object to the head camera for that look"/>
  <arg name="required" default="true" doc="false: roslaunch keeps running when this node dies (a trial's coordinator reports it)"/>
  <node pkg="grab_tamp" type="motion_executor_node" name="motion_executor" output="screen" required="$(arg required)">
    <param name="scenes_dir" value="$(find grab_tamp)/scenes"/>
    <param name="domain" value="$(arg domain)"/>
    <param name="variant" value="$(arg variant)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="motion_config" value="$(find grab_tamp)/config/motion.yaml"/>
    <param name="primitives_config" value="$(find grab_tamp)/config/primitives.yaml"/>
    <param name="action_timeout" value="$(arg action_timeout)"/>
    <param name="look_before_grasp" value="$(arg look_before_grasp)"/>
    <param name="look_distance" value="$(arg look_distance)"/>
    <rosparam command="load" file="$(find grab_tamp)/config/perception.yaml" ns="perception"/>
  </node>
</launch>
