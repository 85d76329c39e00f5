<launch>
  <!-- One GRAB-TAMP trial, headless: every node, the coordinator running
       Algorithm 1 once, the trial record in OUTPUT/trial.json and, by
       default, a rosbag of it. roslaunch exits with the coordinator. -->
  <arg name="domain" default="kitchen" doc="kitchen, living_room or workshop"/>
  <arg name="variant" default="k01_counter_and_d1" doc="a file stem in scenes/DOMAIN/variants/, or a variant file's path (.yaml)"/>
  <arg name="seed" default="0" doc="scene jitter, depth and detection noise, motion sampling"/>
  <arg name="goal_text" default="Prepare and serve a coffee and a soup for each of two people." doc="the language goal"/>
  <arg name="fm_backend" default="offline" doc="offline (authored specs) or openai"/>
  <arg name="fm_specs_dir" default="specs" doc="offline backend: the folder of DOMAIN.yaml specs (relative to config/)"/>
  <arg name="fm_endpoint" default="http://127.0.0.1:8000/v1" doc="openai backend: its chat-completions endpoint"/>
  <arg name="fm_model" default="Qwen/Qwen3.5-9B" doc="openai backend: the model asked"/>
  <arg name="detector" default="sim" doc="sim or yolo_world"/>
  <arg name="verification_level" default="binary" doc="semantic, unary or binary"/>
  <arg name="inspection_order" default="fm" doc="fm (the FM's pi_R) or fixed (the domain's region order)"/>
  <arg name="until" default="execute" doc="execute (the whole trial) or plan (stop once the plan is made: outcome PLANNED)"/>
  <arg name="reobserve" default="true" doc="take closer looks with the head camera at what the grounding left unknown (REOBSERVE)"/>
  <arg name="look_before_grasp" default="true" doc="look at each object with the head camera before the hand first reaches for it, and at a compact tool in the hand"/>
  <arg name="output_dir" default="/tmp/grab_tamp_trial" doc="trial.json, FM exchanges, PDDL and the bag go here"/>
  <arg name="real_time_factor" default="0" doc="sim seconds per wall second; 0 runs as fast as possible"/>
  <arg name="pause_when_idle" default="true" doc="the world steps only while the robot moves, not while nodes think: a variant and seed give the same trial"/>
  <arg name="record" default="true" doc="record a rosbag of the trial"/>
  <arg name="record_images" default="true" doc="also record the cameras' RGB previews, image_rate per second of sim time"/>
  <arg name="image_rate" default="1.0" doc="recorded RGB images (and rviz's) per second of sim time, per camera"/>
  <arg name="image_scale" default="0.5" doc="their size, times the camera's (image_rate:=5 image_scale:=1: every frame perception could see, at full size)"/>
  <arg if="$(arg record_images)" name="recorded_images" value="/camera/front/rgb/preview /camera/left/rgb/preview /camera/right/rgb/preview"/>
  <arg unless="$(arg record_images)" name="recorded_images" value=""/>
  <arg name="rviz" default="false" doc="watch the trial in rviz (config/rviz/grab_tamp.rviz)"/>
  <arg name="nodes_required" default="false" doc="true: roslaunch stops when any node dies; false: the coordinator ends the trial as ERROR, naming the node that died and its last log line"/>
  <arg name="call_timeout" default="60.0" doc="wall seconds any service call may take"/>
  <arg name="replan_budget" default="2" doc="plans made again, each without a step that failed for its geometry (no stand, IK or path), from where the steps done left the world"/>
  <arg name="exit_with_coordinator" default="true" doc="false: the other nodes stay up after the trial (rostest)"/>

  <include file="$(find grab_tamp)/launch/sim_bridge.launch">
    <arg name="required" value="$(arg nodes_required)"/>
    <arg name="domain" value="$(arg domain)"/>
    <arg name="variant" value="$(arg variant)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="pause_when_idle" value="$(arg pause_when_idle)"/>
    <arg name="preview_rate" value="$(arg image_rate)"/>
    <arg name="preview_scale" value="$(arg image_scale)"/>
  </include>
  <include file="$(find grab_tamp)/launch/perception.launch">
    <arg name="domain" value="$(arg domain)"/>
    <arg name="detector" value="$(arg detector)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="required" value="$(arg nodes_required)"/>
  </include>
  <include file="$(find grab_tamp)/launch/fm_spec.launch">
    <arg name="required" value="$(arg nodes_required)"/>
    <arg name="fm_backend" value="$(arg fm_backend)"/>
    <arg name="fm_specs_dir" value="$(arg fm_specs_dir)"/>
    <arg name="fm_endpoint" value="$(arg fm_endpoint)"/>
    <arg name="fm_model" value="$(arg fm_model)"/>
  </include>
  <include file="$(find grab_tamp)/launch/grounding.launch">
    <arg name="required" value="$(arg nodes_required)"/>
    <arg name="verification_level" value="$(arg verification_level)"/>
  </include>
  <include file="$(find grab_tamp)/launch/planner.launch">
    <arg name="required" value="$(arg nodes_required)"/>
  </include>
  <include if="$(eval arg('until') == 'execute' or arg('reobserve'))" file="$(find grab_tamp)/launch/motion.launch">
    <arg name="required" value="$(arg nodes_required)"/>
    <arg name="domain" value="$(arg domain)"/>
    <arg name="variant" value="$(arg variant)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="look_before_grasp" value="$(arg look_before_grasp)"/>
  </include>

  <node pkg="grab_tamp" type="coordinator_node" name="coordinator" output="screen" required="$(arg exit_with_coordinator)">
    <param name="domain" value="$(arg domain)"/>
    <param name="goal_text" value="$(arg goal_text)"/>
    <param name="verification_level" value="$(arg verification_level)"/>
    <param name="inspection_order" value="$(arg inspection_order)"/>
    <param name="until" value="$(arg until)"/>
    <param name="reobserve" value="$(arg reobserve)"/>
    <rosparam command="load" file="$(find grab_tamp)/config/look.yaml" ns="look"/>
    <param name="output_dir" value="$(arg output_dir)"/>
    <param name="call_timeout" value="$(arg call_timeout)"/>
    <param name="replan_budget" value="$(arg replan_budget)"/>
    <param if="$(arg record)" name="await_subscribers" value="1"/>  <!-- the recorder -->
  </node>

  <group if="$(arg record)">
    <node pkg="rosbag" type="record" name="trial_recorder"
          args="--lz4 -O $(arg output_dir)/trial.bag /coordinator/state /coordinator/result /coordinator/plan /coordinator/markers
                /grounding/result /grounding/markers /observed_graph/graph /observed_graph/markers /sim_bridge/robot_markers
                /tf /tf_static /joint_states /clock $(arg recorded_images)"/>
  </group>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find grab_tamp)/config/rviz/grab_tamp.rviz"/>
</launch>
