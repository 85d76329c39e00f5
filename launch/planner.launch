<launch>
  <!-- The symbolic planner alone: BuildSymbolicProblem + A* on the task domains. -->
  <arg name="search" default="astar" doc="astar (optimal) or gbfs (satisficing)"/>
  <arg name="heuristic" default="lmcut" doc="blind, hmax, lmcut; ff with gbfs"/>
  <arg name="domains_dir" default="$(find grab_tamp)/config/domains" doc="folder of the task domains and their bindings"/>
  <arg name="required" default="true" doc="false: roslaunch keeps running when this node dies (a trial's coordinator reports it)"/>
  <node pkg="grab_tamp" type="astar_planner_node" name="astar_planner" output="screen" required="$(arg required)">
    <rosparam command="load" file="$(find grab_tamp)/config/predicates.yaml" ns="predicate_config"/>
    <rosparam command="load" file="$(find grab_tamp)/config/planner.yaml" ns="planner_config"/>
    <param name="planner_config/search" value="$(arg search)"/>
    <param name="planner_config/heuristic" value="$(arg heuristic)"/>
    <param name="domains_dir" value="$(arg domains_dir)"/>
  </node>
</launch>
