# The search-ground-plan coordinator: Algorithm 1 over the nodes' services and actions.
add_executable(coordinator_node coordinator_node.cpp)
target_include_directories(coordinator_node PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(coordinator_node PRIVATE grab_tamp_conversions ${catkin_LIBRARIES})
add_dependencies(coordinator_node ${PROJECT_NAME}_generate_messages_cpp)
install(TARGETS coordinator_node RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
