# grab_tamp_sim: the MuJoCo world. Pure C++17, no ROS headers. Renders
# headless with Mesa through exactly one GL platform library:
# GRAB_TAMP_GL_PLATFORM=EGL (surfaceless, the default) or OSMESA.
find_library(MUJOCO_LIBRARY mujoco REQUIRED)
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
set(GRAB_TAMP_GL_PLATFORM EGL CACHE STRING "GL platform for headless rendering: EGL or OSMESA")
set_property(CACHE GRAB_TAMP_GL_PLATFORM PROPERTY STRINGS EGL OSMESA)
if(GRAB_TAMP_GL_PLATFORM STREQUAL "EGL")
  find_package(OpenGL REQUIRED COMPONENTS EGL)
  set(GL_CONTEXT_SOURCE src/gl_context_egl.cpp)
  set(GL_PLATFORM_LIBRARY OpenGL::EGL)
elseif(GRAB_TAMP_GL_PLATFORM STREQUAL "OSMESA")
  find_library(OSMESA_LIBRARY OSMesa REQUIRED)
  set(GL_CONTEXT_SOURCE src/gl_context_osmesa.cpp)
  set(GL_PLATFORM_LIBRARY ${OSMESA_LIBRARY})
else()
  message(FATAL_ERROR "GRAB_TAMP_GL_PLATFORM must be EGL or OSMESA, not '${GRAB_TAMP_GL_PLATFORM}'")
endif()

add_library(grab_tamp_sim
  ${GL_CONTEXT_SOURCE}
  src/mujoco_model.cpp
  src/offscreen_renderer.cpp
  src/scene.cpp
  src/sim_world.cpp
  src/joint_trajectory.cpp
  src/process_model.cpp
  src/goal_checker.cpp
  src/robot_links.cpp
)
target_include_directories(grab_tamp_sim PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>
  ${MUJOCO_INCLUDE_DIR})
target_link_libraries(grab_tamp_sim PUBLIC grab_tamp_core ${MUJOCO_LIBRARY} PRIVATE ${GL_PLATFORM_LIBRARY})
set_target_properties(grab_tamp_sim PROPERTIES POSITION_INDEPENDENT_CODE ON)
