# grab_tamp_sim: the MuJoCo world. Pure C++17, no ROS headers. Renders
# headless through EGL (Mesa's surfaceless platform): the one GL platform
# library it links.
find_library(MUJOCO_LIBRARY mujoco REQUIRED)
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS EGL)

add_library(grab_tamp_sim
  src/mujoco_model.cpp
  src/offscreen_renderer.cpp
  src/scene.cpp
  src/sim_world.cpp
  src/process_model.cpp
  src/goal_checker.cpp
)
target_include_directories(grab_tamp_sim PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>
  ${MUJOCO_INCLUDE_DIR})
target_link_libraries(grab_tamp_sim PUBLIC grab_tamp_core ${MUJOCO_LIBRARY} PRIVATE OpenGL::EGL)
set_target_properties(grab_tamp_sim PROPERTIES POSITION_INDEPENDENT_CODE ON)
