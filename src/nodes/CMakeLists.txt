# Thin ROS nodes: parameters, topics and services around the core libraries.
add_library(grab_tamp_conversions conversions.cpp grounding_markers.cpp node_pid.cpp)
target_include_directories(grab_tamp_conversions PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${catkin_INCLUDE_DIRS})
target_link_libraries(grab_tamp_conversions PUBLIC grab_tamp_core grab_tamp_planning ${catkin_LIBRARIES})
add_dependencies(grab_tamp_conversions ${PROJECT_NAME}_generate_messages_cpp)

add_executable(grounding_node grounding_node.cpp)
target_link_libraries(grounding_node PRIVATE grab_tamp_conversions)

add_executable(astar_planner_node planner_node.cpp)
target_link_libraries(astar_planner_node PRIVATE grab_tamp_conversions)

add_executable(sim_bridge_node sim_bridge_node.cpp)
target_link_libraries(sim_bridge_node PRIVATE grab_tamp_sim ${catkin_LIBRARIES})
target_include_directories(sim_bridge_node PRIVATE ${catkin_INCLUDE_DIRS})
add_dependencies(sim_bridge_node ${PROJECT_NAME}_generate_messages_cpp)

find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
add_executable(fm_spec_node fm_spec_node.cpp)
target_link_libraries(fm_spec_node PRIVATE grab_tamp_conversions grab_tamp_fm ${OpenCV_LIBS})
target_include_directories(fm_spec_node PRIVATE ${OpenCV_INCLUDE_DIRS})

add_executable(perception_node perception_node.cpp)
target_link_libraries(perception_node PRIVATE grab_tamp_conversions grab_tamp_perception)

add_executable(observed_graph_node observed_graph_node.cpp)
target_link_libraries(observed_graph_node PRIVATE grab_tamp_conversions grab_tamp_perception grab_tamp_sim)

add_executable(motion_executor_node motion_executor_node.cpp)
target_link_libraries(motion_executor_node PRIVATE grab_tamp_conversions grab_tamp_motion grab_tamp_perception grab_tamp_sim)

install(TARGETS grab_tamp_conversions grounding_node astar_planner_node fm_spec_node sim_bridge_node perception_node
                observed_graph_node motion_executor_node
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
