# libFuzzer targets for the input readers (fuzz_readers.h), one per reader,
# built with clang apart from the catkin build, the libraries they read with
# instrumented too, under AddressSanitizer and UndefinedBehaviorSanitizer.
# scripts/fuzz.sh configures, builds and runs them.
cmake_minimum_required(VERSION 3.16)
project(grab_tamp_fuzz C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "libFuzzer needs clang (CMAKE_CXX_COMPILER=clang++), not ${CMAKE_CXX_COMPILER_ID}")
endif()

set(sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined)
add_compile_options(-fsanitize=fuzzer-no-link ${sanitizers} -g -O1)
add_link_options(${sanitizers})

get_filename_component(repo "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
add_subdirectory("${repo}/src/core" core)
add_subdirectory("${repo}/src/planning" planning)
add_subdirectory("${repo}/src/sim" sim)

foreach(reader TaskSpec ObservedGraph Variant PddlDomain PddlProblem)
  add_executable(fuzz${reader} fuzz_target.cpp)
  target_compile_definitions(fuzz${reader} PRIVATE GRAB_TAMP_FUZZ_READER=read${reader}
    GRAB_TAMP_CONFIG_DIR="${repo}/config" GRAB_TAMP_SCENES_DIR="${repo}/scenes" GRAB_TAMP_PDDL_DIR="${repo}/test/planning/pddl")
  target_link_options(fuzz${reader} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz${reader} grab_tamp_planning grab_tamp_sim)
endforeach()
