# Benchmarks (build Release): scripts/bench/run_grounding_bench.sh
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(bench_grounding bench_grounding.cpp)
  target_link_libraries(bench_grounding PRIVATE grab_tamp_core benchmark::benchmark)
  target_compile_definitions(bench_grounding PRIVATE GRAB_TAMP_CONFIG_DIR="${GRAB_TAMP_CONFIG_DIR}")
else()
  message(STATUS "Google Benchmark not found: benchmarks are not built (scripts/setup-debian.sh installs it)")
endif()
