<launch>
  <!-- Replays a trial's bag (trial.launch records OUTPUT/trial.bag) into rviz
       with the trial's config: the robot, G_O^k, G_F and phi*, the state and
       the plan, and the cameras' RGB previews, on the bag's sim clock. -->
  <arg name="bag" doc="the trial.bag to play"/>
  <arg name="rate" default="1.0" doc="playback speed, times the recorded sim time"/>
  <arg name="rviz" default="true" doc="false: play only (another rviz or a test listens)"/>
  <arg name="rviz_config" default="$(find grab_tamp)/config/rviz/grab_tamp.rviz"/>
  <arg name="delay" default="5.0" doc="wall seconds between advertising and playing, for rviz to subscribe"/>
  <arg name="start_paused" default="false" doc="true: wait for /trial_player/pause_playback (data: false)"/>
  <arg if="$(arg start_paused)" name="pause_option" value="--pause"/>
  <arg unless="$(arg start_paused)" name="pause_option" value=""/>
  <param name="/use_sim_time" value="true"/>
  <!-- The bag carries /clock. -->
  <node pkg="rosbag" type="play" name="trial_player"
        args="--rate $(arg rate) --delay $(arg delay) $(arg pause_option) $(arg bag)"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(arg rviz_config)"/>
</launch>
