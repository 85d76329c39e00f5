<launch>
  <!-- The FM-spec client alone. The openai backend reads its API key from the
       environment variable named in config/fm.yaml (openai.api_key_env). -->
  <arg name="fm_backend" default="offline" doc="offline (authored specs) or openai (an OpenAI-compatible server)"/>
  <arg name="fm_endpoint" default="http://127.0.0.1:8000/v1" doc="chat-completions endpoint of the openai backend"/>
  <arg name="fm_model" default="Qwen/Qwen3.5-9B" doc="model name of the openai backend"/>
  <arg name="fm_specs_dir" default="specs" doc="offline backend: the folder of DOMAIN.yaml specs (relative to config/)"/>
  <arg name="required" default="true" doc="false: roslaunch keeps running when this node dies (a trial's coordinator reports it)"/>
  <node pkg="grab_tamp" type="fm_spec_node" name="fm_spec" output="screen" required="$(arg required)">
    <rosparam command="load" file="$(find grab_tamp)/config/predicates.yaml" ns="predicate_config"/>
    <rosparam command="load" file="$(find grab_tamp)/config/fm.yaml" ns="fm_config"/>
    <param name="fm_config/backend" value="$(arg fm_backend)"/>
    <param name="fm_config/openai/endpoint" value="$(arg fm_endpoint)"/>
    <param name="fm_config/openai/model" value="$(arg fm_model)"/>
    <param name="fm_config/offline/specs_dir" value="$(arg fm_specs_dir)"/>
    <param name="config_dir" value="$(find grab_tamp)/config"/>
  </node>
</launch>
