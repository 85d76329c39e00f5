# GoogleTest suites of the pure libraries, run without a ROS master.
catkin_add_gtest(test_core
  core/test_grounding.cpp
  core/test_grounding_property.cpp
  core/test_observed_graph.cpp
  core/test_predicates.cpp
  core/test_task_spec.cpp)
target_link_libraries(test_core grab_tamp_core ${GTEST_MAIN_LIBRARIES})
target_include_directories(test_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(test_core PRIVATE
  GRAB_TAMP_CONFIG_DIR="${GRAB_TAMP_CONFIG_DIR}"
  GRAB_TAMP_GROUND_CLI="$<TARGET_FILE:grab_tamp_ground>")
add_dependencies(test_core grab_tamp_ground)

# The input readers on mutated copies of the project's files (libFuzzer: scripts/fuzz.sh).
catkin_add_gtest(test_mutations fuzz/test_mutations.cpp)
target_link_libraries(test_mutations grab_tamp_planning grab_tamp_sim ${GTEST_MAIN_LIBRARIES})
target_include_directories(test_mutations PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(test_mutations PRIVATE
  GRAB_TAMP_CONFIG_DIR="${GRAB_TAMP_CONFIG_DIR}"
  GRAB_TAMP_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes"
  GRAB_TAMP_PDDL_DIR="${CMAKE_CURRENT_SOURCE_DIR}/planning/pddl")

# rostest: real master, real nodes.
catkin_add_gtest(test_coordinator coordinator/test_closer_look.cpp)
target_link_libraries(test_coordinator grab_tamp_coordinator ${GTEST_MAIN_LIBRARIES})

find_package(rostest REQUIRED)
add_rostest_gtest(test_grounding_node ros/grounding_node.test ros/test_grounding_node.cpp)
target_link_libraries(test_grounding_node grab_tamp_conversions ${GTEST_LIBRARIES})
target_compile_definitions(test_grounding_node PRIVATE GRAB_TAMP_CONFIG_DIR="${GRAB_TAMP_CONFIG_DIR}")
add_dependencies(test_grounding_node grounding_node)

# The planner: PDDL, search, validation, failure reasons, the task domains and the CLIs.
catkin_add_gtest(test_planning
  planning/test_pddl.cpp
  planning/test_plan_cli.cpp
  planning/test_plan_validation.cpp
  planning/test_search.cpp
  planning/test_task_domains.cpp)
target_link_libraries(test_planning grab_tamp_planning ${GTEST_MAIN_LIBRARIES})
target_include_directories(test_planning PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(test_planning PRIVATE
  GRAB_TAMP_CONFIG_DIR="${GRAB_TAMP_CONFIG_DIR}"
  GRAB_TAMP_TEST_PDDL_DIR="${CMAKE_CURRENT_SOURCE_DIR}/planning/pddl"
  GRAB_TAMP_PLAN_CLI="$<TARGET_FILE:grab_tamp_plan>"
  GRAB_TAMP_BUILD_PROBLEM_CLI="$<TARGET_FILE:grab_tamp_build_problem>"
  GRAB_TAMP_GROUND_CLI="$<TARGET_FILE:grab_tamp_ground>")
add_dependencies(test_planning grab_tamp_plan grab_tamp_build_problem grab_tamp_ground)

add_rostest_gtest(test_planner_node ros/planner_node.test ros/test_planner_node.cpp)
target_link_libraries(test_planner_node grab_tamp_conversions ${GTEST_LIBRARIES})
target_compile_definitions(test_planner_node PRIVATE GRAB_TAMP_CONFIG_DIR="${GRAB_TAMP_CONFIG_DIR}")
add_dependencies(test_planner_node astar_planner_node)

# The FM client against a local HTTP server on loopback.
catkin_add_gtest(test_fm fm/test_fm.cpp)
target_link_libraries(test_fm grab_tamp_fm ${GTEST_MAIN_LIBRARIES})
target_include_directories(test_fm PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(test_fm PRIVATE GRAB_TAMP_CONFIG_DIR="${GRAB_TAMP_CONFIG_DIR}")

add_rostest_gtest(test_fm_spec_node ros/fm_spec_node.test ros/test_fm_spec_node.cpp)
target_link_libraries(test_fm_spec_node grab_tamp_conversions ${GTEST_LIBRARIES})
target_include_directories(test_fm_spec_node PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(test_fm_spec_node PRIVATE GRAB_TAMP_CONFIG_DIR="${GRAB_TAMP_CONFIG_DIR}")
add_dependencies(test_fm_spec_node fm_spec_node)

# The MuJoCo layer, rendering headless through EGL.
catkin_add_gtest(test_sim sim/test_sim.cpp sim/test_scenes.cpp sim/test_process_model.cpp)
target_link_libraries(test_sim grab_tamp_sim grab_tamp_core ${GTEST_MAIN_LIBRARIES})
target_include_directories(test_sim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(test_sim PRIVATE
  GRAB_TAMP_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes"
  GRAB_TAMP_CONFIG_DIR="${GRAB_TAMP_CONFIG_DIR}")

add_rostest_gtest(test_sim_bridge_node ros/sim_bridge_node.test ros/test_sim_bridge_node.cpp)
target_link_libraries(test_sim_bridge_node ${catkin_LIBRARIES} ${GTEST_LIBRARIES})
target_include_directories(test_sim_bridge_node PRIVATE ${catkin_INCLUDE_DIRS})
add_dependencies(test_sim_bridge_node sim_bridge_node ${PROJECT_NAME}_generate_messages_cpp)

# The same rendering tests through the OSMesa fallback: the renderer built
# with the other GL platform (a library links exactly one).
find_library(OSMESA_LIBRARY OSMesa)
if(OSMESA_LIBRARY)
  set(SIM_SOURCES ${PROJECT_SOURCE_DIR}/src/sim/src)
  catkin_add_gtest(test_render_osmesa sim/test_sim.cpp
    ${SIM_SOURCES}/gl_context_osmesa.cpp ${SIM_SOURCES}/mujoco_model.cpp ${SIM_SOURCES}/offscreen_renderer.cpp
    ${SIM_SOURCES}/robot_links.cpp)
  target_include_directories(test_render_osmesa PRIVATE ${PROJECT_SOURCE_DIR}/src/sim/include ${MUJOCO_INCLUDE_DIR})
  target_link_libraries(test_render_osmesa grab_tamp_core ${MUJOCO_LIBRARY} ${OSMESA_LIBRARY} ${GTEST_MAIN_LIBRARIES})
  target_compile_definitions(test_render_osmesa PRIVATE GRAB_TAMP_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
endif()

# Perception: geometry on synthetic clouds, association, the detectors and the ONNX path.
# The tiny YOLO-World-shaped models are generated, and rewritten by the shipped script, at build time.
set(TINY_YOLO_DIR ${CMAKE_CURRENT_BINARY_DIR}/tiny_yolo_world)
set(MAKE_TINY_YOLO ${CMAKE_CURRENT_SOURCE_DIR}/perception/make_tiny_yolo_world.py)
set(REWRITE_EINSUM ${PROJECT_SOURCE_DIR}/scripts/yolo_world_for_opencv.py)
add_custom_command(
  OUTPUT ${TINY_YOLO_DIR}/tiny_yolo_world.onnx ${TINY_YOLO_DIR}/tiny_yolo_world_opencv.onnx
         ${TINY_YOLO_DIR}/tiny_yolo_world_computed_opencv.onnx ${TINY_YOLO_DIR}/classes.txt
  COMMAND ${CMAKE_COMMAND} -E make_directory ${TINY_YOLO_DIR}
  COMMAND /usr/bin/python3 ${MAKE_TINY_YOLO} ${TINY_YOLO_DIR}/tiny_yolo_world.onnx ${TINY_YOLO_DIR}/classes.txt
  COMMAND /usr/bin/python3 ${MAKE_TINY_YOLO} --computed-embeddings ${TINY_YOLO_DIR}/tiny_yolo_world_computed.onnx
          ${TINY_YOLO_DIR}/classes.txt
  COMMAND /usr/bin/python3 ${REWRITE_EINSUM} ${TINY_YOLO_DIR}/tiny_yolo_world.onnx ${TINY_YOLO_DIR}/tiny_yolo_world_opencv.onnx
  COMMAND /usr/bin/python3 ${REWRITE_EINSUM} ${TINY_YOLO_DIR}/tiny_yolo_world_computed.onnx
          ${TINY_YOLO_DIR}/tiny_yolo_world_computed_opencv.onnx
  DEPENDS ${MAKE_TINY_YOLO} ${REWRITE_EINSUM}
  COMMENT "Generating the tiny YOLO-World test models")
add_custom_target(tiny_yolo_world_models DEPENDS ${TINY_YOLO_DIR}/tiny_yolo_world_opencv.onnx)

catkin_add_gtest(test_perception perception/test_geometry.cpp perception/test_yolo_world.cpp)
target_link_libraries(test_perception grab_tamp_perception ${GTEST_MAIN_LIBRARIES})
target_include_directories(test_perception PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(test_perception PRIVATE GRAB_TAMP_CONFIG_DIR="${GRAB_TAMP_CONFIG_DIR}"
                           GRAB_TAMP_TINY_YOLO_DIR="${TINY_YOLO_DIR}")
add_dependencies(test_perception tiny_yolo_world_models)

add_rostest_gtest(test_perception_nodes ros/perception_nodes.test ros/test_perception_nodes.cpp)
target_link_libraries(test_perception_nodes ${catkin_LIBRARIES} ${GTEST_LIBRARIES})
target_include_directories(test_perception_nodes PRIVATE ${catkin_INCLUDE_DIRS})
add_dependencies(test_perception_nodes sim_bridge_node perception_node observed_graph_node ${PROJECT_NAME}_generate_messages_cpp)

add_rostest_gtest(test_motion_executor_node ros/motion_executor.test ros/test_motion_executor_node.cpp)
target_link_libraries(test_motion_executor_node ${catkin_LIBRARIES} ${GTEST_LIBRARIES})
target_include_directories(test_motion_executor_node PRIVATE ${catkin_INCLUDE_DIRS})
add_dependencies(test_motion_executor_node sim_bridge_node perception_node observed_graph_node motion_executor_node
                 ${PROJECT_NAME}_generate_messages_cpp)

# Whole trials: every node, the coordinator's result and trial.json.
add_rostest_gtest(test_trial ros/trial_infeasible.test ros/test_trial.cpp)
# The feasible Kitchen trial twice (Python): both succeed, and the records agree (lockstep).
add_rostest(ros/trial_repeat.test DEPENDENCIES test_trial)
add_rostest(ros/trial_replan.test DEPENDENCIES test_trial)
add_rostest(ros/trial_domains.test DEPENDENCIES test_trial)
add_rostest(ros/trial_planning_failure.test DEPENDENCIES test_trial)
add_rostest(ros/trial_seats.test DEPENDENCIES test_trial)
add_rostest(ros/trial_perception_killed.test DEPENDENCIES test_trial)
add_rostest(ros/trial_startup_death.test DEPENDENCIES test_trial)
# The recorded bag and its replay into rviz under xvfb-run (Python: rosbag, screenshots).
add_rostest(ros/trial_record.test DEPENDENCIES test_trial)
# How scripts/sweep_plan.py judges a record against its variant file (Python, hand-made records).
add_rostest(ros/sweep_judge.test)
add_rostest(ros/reobserve.test)
# Every infeasible variant on disk, seed 0, refused for the cause its file states (scripts/sweep_plan.py).
add_rostest(ros/variant_outcomes.test DEPENDENCIES test_trial)
target_link_libraries(test_trial grab_tamp_conversions ${catkin_LIBRARIES} ${GTEST_LIBRARIES})
target_include_directories(test_trial PRIVATE ${catkin_INCLUDE_DIRS})
add_dependencies(test_trial coordinator_node sim_bridge_node perception_node observed_graph_node fm_spec_node grounding_node
                 astar_planner_node motion_executor_node ${PROJECT_NAME}_generate_messages_cpp)

# Motion on the real Kitchen model: kinematics, FCL, OMPL, timing.
catkin_add_gtest(test_motion motion/test_motion.cpp)
target_link_libraries(test_motion grab_tamp_motion grab_tamp_sim ${GTEST_MAIN_LIBRARIES})
target_compile_definitions(test_motion PRIVATE GRAB_TAMP_CONFIG_DIR="${GRAB_TAMP_CONFIG_DIR}"
                           GRAB_TAMP_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")

# Perception on the rendered scenes: what the fine-grained recognition reads.
catkin_add_gtest(test_scene_recognition perception/test_scene_recognition.cpp)
target_link_libraries(test_scene_recognition grab_tamp_perception grab_tamp_sim ${GTEST_MAIN_LIBRARIES})
target_include_directories(test_scene_recognition PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(test_scene_recognition PRIVATE GRAB_TAMP_CONFIG_DIR="${GRAB_TAMP_CONFIG_DIR}"
                           GRAB_TAMP_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")

# Manipulation, the action primitives, the closer look and whole plans in the simulated scenes, on perceived objects.
foreach(name manipulation primitives look plans)
  catkin_add_gtest(test_${name} motion/test_${name}.cpp)
  target_link_libraries(test_${name} grab_tamp_motion grab_tamp_perception grab_tamp_planning grab_tamp_sim ${GTEST_MAIN_LIBRARIES})
  target_include_directories(test_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(test_${name} PRIVATE GRAB_TAMP_CONFIG_DIR="${GRAB_TAMP_CONFIG_DIR}"
                             GRAB_TAMP_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
endforeach()
