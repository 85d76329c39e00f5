<launch>
  <!-- Perception and the observed graph for one domain (the sim_bridge
       provides the cameras, tf and, for the sim detector, segmentation). -->
  <arg name="domain" default="kitchen" doc="kitchen, living_room or workshop: its regions"/>
  <arg name="detector" default="sim" doc="sim (segmentation with noise) or yolo_world (ONNX via OpenCV DNN)"/>
  <arg name="yolo_model" default="" doc="yolo_world: the .onnx made by scripts/yolo_world_for_opencv.py"/>
  <arg name="yolo_classes" default="" doc="yolo_world: its class list, one per line"/>
  <arg name="seed" default="0" doc="detection noise of the sim detector"/>
  <arg name="image_timeout" default="5.0" doc="wall seconds to wait for fresh images"/>
  <arg name="required" default="true" doc="false: roslaunch keeps running when these nodes die (a trial's coordinator reports it)"/>
  <node pkg="grab_tamp" type="perception_node" name="perception" output="screen" required="$(arg required)">
    <rosparam command="load" file="$(find grab_tamp)/config/perception.yaml" ns="perception"/>
    <param name="perception/yolo_world/model" value="$(arg yolo_model)"/>
    <param name="perception/yolo_world/classes" value="$(arg yolo_classes)"/>
    <param name="detector" value="$(arg detector)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="image_timeout" value="$(arg image_timeout)"/>
  </node>
  <node pkg="grab_tamp" type="observed_graph_node" name="observed_graph" output="screen" required="$(arg required)">
    <rosparam command="load" file="$(find grab_tamp)/config/perception.yaml" ns="perception"/>
    <param name="scenes_dir" value="$(find grab_tamp)/scenes"/>
    <param name="domain" value="$(arg domain)"/>
  </node>
</launch>
