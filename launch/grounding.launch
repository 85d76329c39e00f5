<launch>
  <!-- The grounding service alone, with the configured thresholds. -->
  <arg name="verification_level" default="binary" doc="semantic, unary or binary (the paper's ablation)"/>
  <arg name="required" default="true" doc="false: roslaunch keeps running when this node dies (a trial's coordinator reports it)"/>
  <node pkg="grab_tamp" type="grounding_node" name="grounding" output="screen" required="$(arg required)">
    <rosparam command="load" file="$(find grab_tamp)/config/predicates.yaml" ns="predicate_config"/>
    <rosparam command="load" file="$(find grab_tamp)/config/grounding.yaml" ns="grounding_config"/>
    <param name="verification_level" value="$(arg verification_level)"/>
  </node>
</launch>
