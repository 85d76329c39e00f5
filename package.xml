<?xml version="1.0"?>
<package format="3">
  <name>grab_tamp</name>
  <version>0.1.0</version>
  <description>
    GRAB-TAMP: task and motion planning under incomplete scene knowledge by
    functional grounding of roles to observed objects (search, ground, plan).
  </description>
  <maintainer email="grab-tamp@example.org">GRAB-TAMP developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <build_depend>message_generation</build_depend>
  <build_export_depend>message_runtime</build_export_depend>
  <exec_depend>message_runtime</exec_depend>

  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>trajectory_msgs</depend>
  <depend>actionlib</depend>
  <depend>actionlib_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_eigen</depend>
  <depend>rosgraph_msgs</depend>
  <depend>libmujoco-dev</depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>nlohmann-json-dev</depend>
  <depend>libcurl</depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>rviz</exec_depend>
  <depend>opencv</depend>

  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>imagemagick</test_depend>

  <export>
    <build_type>catkin</build_type>
  </export>
</package>
