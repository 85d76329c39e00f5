<launch>
  <!-- The grounding service alone, with the configured thresholds. -->
  <arg name="verification_level" default="binary" doc="semantic, unary or binary (the paper's ablation)"/>
  <node pkg="grab_tamp" type="grounding_node" name="grounding" output="screen" required="true">
    <rosparam command="load" file="$(find grab_tamp)/config/predicates.yaml" ns="predicate_config"/>
    <rosparam command="load" file="$(find grab_tamp)/config/grounding.yaml" ns="grounding_config"/>
    <param name="verification_level" value="$(arg verification_level)"/>
  </node>
</launch>
