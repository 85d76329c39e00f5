# grab_tamp_planning: PDDL, grounding, heuristic search, plan validation and
# the symbolic problem builder. Pure C++17, no ROS headers.
add_library(grab_tamp_planning
  src/grounder.cpp
  src/heuristics.cpp
  src/lm_cut.cpp
  src/pddl.cpp
  src/plan.cpp
  src/planner.cpp
  src/planning_failure.cpp
  src/problem_builder.cpp
  src/relaxed_task.cpp
  src/search.cpp
  src/sexpr.cpp
  src/state.cpp
  src/stubborn_sets.cpp
  src/successor_generator.cpp
)
target_include_directories(grab_tamp_planning PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(grab_tamp_planning PUBLIC grab_tamp_core)
set_target_properties(grab_tamp_planning PROPERTIES POSITION_INDEPENDENT_CODE ON)
