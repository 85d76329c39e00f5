# grab_tamp_coordinator: what Algorithm 1 decides beyond the nodes' answers
# (the closer look's target). Pure C++17, no ROS headers.
add_library(grab_tamp_coordinator src/closer_look.cpp)
target_include_directories(grab_tamp_coordinator PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(grab_tamp_coordinator PUBLIC grab_tamp_core)
set_target_properties(grab_tamp_coordinator PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The search-ground-plan coordinator: Algorithm 1 over the nodes' services and actions.
add_executable(coordinator_node coordinator_node.cpp)
target_include_directories(coordinator_node PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(coordinator_node PRIVATE grab_tamp_coordinator grab_tamp_conversions ${catkin_LIBRARIES})
add_dependencies(coordinator_node ${PROJECT_NAME}_generate_messages_cpp)
install(TARGETS coordinator_node RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
