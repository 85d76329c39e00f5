# grab_tamp_core: the functional-grounding core. Pure C++17, no ROS headers.
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)

add_library(grab_tamp_core
  src/document.cpp
  src/evidence.cpp
  src/failure_reason.cpp
  src/grounding.cpp
  src/grounding_pipeline.cpp
  src/input_error.cpp
  src/observed_graph.cpp
  src/predicates.cpp
  src/region_volume.cpp
  src/role_instances.cpp
  src/selection.cpp
  src/task_spec.cpp
  src/text.cpp
  src/verification.cpp
)
target_include_directories(grab_tamp_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(grab_tamp_core PUBLIC nlohmann_json::nlohmann_json PRIVATE yaml-cpp)
set_target_properties(grab_tamp_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
