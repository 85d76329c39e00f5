# Benchmarks (build Release): scripts/bench/run-benchmarks.sh
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(bench_grounding bench_grounding.cpp)
  target_link_libraries(bench_grounding PRIVATE grab_tamp_core benchmark::benchmark)
  target_compile_definitions(bench_grounding PRIVATE GRAB_TAMP_CONFIG_DIR="${GRAB_TAMP_CONFIG_DIR}")
  add_executable(bench_planner bench_planner.cpp)
  target_link_libraries(bench_planner PRIVATE grab_tamp_planning benchmark::benchmark)
  target_compile_definitions(bench_planner PRIVATE GRAB_TAMP_CONFIG_DIR="${GRAB_TAMP_CONFIG_DIR}"
                             GRAB_TAMP_TEST_PDDL_DIR="${PROJECT_SOURCE_DIR}/test/planning/pddl")
  add_executable(bench_sim bench_sim.cpp)
  target_link_libraries(bench_sim PRIVATE grab_tamp_sim benchmark::benchmark)
  target_compile_definitions(bench_sim PRIVATE GRAB_TAMP_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
endif()
# Perception accuracy and speed: a plain program printing Markdown tables.
add_executable(bench_perception bench_perception.cpp)
target_link_libraries(bench_perception PRIVATE grab_tamp_perception grab_tamp_sim)
target_include_directories(bench_perception PRIVATE ${PROJECT_SOURCE_DIR}/test)
target_compile_definitions(bench_perception PRIVATE GRAB_TAMP_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes"
                           GRAB_TAMP_CONFIG_DIR="${GRAB_TAMP_CONFIG_DIR}")
# Arm planning: time and success over random reachable targets.
add_executable(bench_motion bench_motion.cpp)
target_link_libraries(bench_motion PRIVATE grab_tamp_motion grab_tamp_sim)
target_compile_definitions(bench_motion PRIVATE GRAB_TAMP_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes"
                           GRAB_TAMP_CONFIG_DIR="${GRAB_TAMP_CONFIG_DIR}")
if(NOT benchmark_FOUND)
  message(STATUS "Google Benchmark not found: benchmarks are not built (scripts/setup-debian.sh installs it)")
endif()
# A whole plan of any variant in simulation: every step's motions, the real-time factor.
add_executable(bench_plan bench_plan.cpp)
target_link_libraries(bench_plan PRIVATE grab_tamp_motion grab_tamp_perception grab_tamp_planning grab_tamp_sim)
target_include_directories(bench_plan PRIVATE ${PROJECT_SOURCE_DIR}/test)
target_compile_definitions(bench_plan PRIVATE GRAB_TAMP_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes"
                           GRAB_TAMP_CONFIG_DIR="${GRAB_TAMP_CONFIG_DIR}")
