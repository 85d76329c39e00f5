cmake_minimum_required(VERSION 3.16)
project(grab_tamp CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)

set(GRAB_TAMP_CONFIG_DIR "${PROJECT_SOURCE_DIR}/config")

find_package(catkin REQUIRED COMPONENTS
  roscpp message_generation std_msgs std_srvs geometry_msgs sensor_msgs visualization_msgs
  trajectory_msgs actionlib actionlib_msgs tf2_ros tf2_eigen rosgraph_msgs)

add_message_files(DIRECTORY msg)
add_service_files(DIRECTORY srv)
add_action_files(DIRECTORY action)
generate_messages(DEPENDENCIES std_msgs geometry_msgs sensor_msgs trajectory_msgs actionlib_msgs)

catkin_package(
  INCLUDE_DIRS src/core/include src/planning/include src/fm/include src/sim/include src/perception/include src/motion/include src/coordinator/include
  LIBRARIES grab_tamp_core grab_tamp_planning grab_tamp_fm grab_tamp_sim grab_tamp_perception grab_tamp_motion grab_tamp_coordinator
  CATKIN_DEPENDS message_runtime roscpp std_msgs geometry_msgs sensor_msgs visualization_msgs
                 trajectory_msgs actionlib actionlib_msgs tf2_ros tf2_eigen rosgraph_msgs)

# One library per folder of src/ (DESIGN.md section 2); nodes stay thin.
add_subdirectory(src/core)
add_subdirectory(src/planning)
add_subdirectory(src/fm)
add_subdirectory(src/sim)
add_subdirectory(src/perception)
add_subdirectory(src/motion)
add_subdirectory(src/cli)
add_subdirectory(src/nodes)
add_subdirectory(src/coordinator)

if(CATKIN_ENABLE_TESTING)
  add_subdirectory(test)
endif()

add_subdirectory(scripts/bench)

install(TARGETS grab_tamp_core grab_tamp_planning grab_tamp_fm grab_tamp_sim grab_tamp_perception grab_tamp_motion grab_tamp_ground grab_tamp_plan grab_tamp_build_problem
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY src/core/include/ src/planning/include/ src/fm/include/ src/sim/include/ src/perception/include/ src/motion/include/ DESTINATION ${CATKIN_GLOBAL_INCLUDE_DESTINATION})
install(DIRECTORY config launch scenes DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
