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
else()
  message(STATUS "Google Benchmark not found: benchmarks are not built (scripts/setup-debian.sh installs it)")
endif()
