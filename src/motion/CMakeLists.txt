# grab_tamp_motion: kinematics on the MuJoCo model, an FCL collision world
# mirrored from it, OMPL planning and time parameterization. No ROS headers.
find_package(fcl REQUIRED)
find_package(ompl REQUIRED)
find_package(Eigen3 REQUIRED)

add_library(grab_tamp_motion
  src/collision_world.cpp
  src/arm_chain.cpp
  src/grasp.cpp
  src/held_object.cpp
  src/kinematic_model.cpp
  src/look.cpp
  src/manipulator.cpp
  src/motion_planner.cpp
  src/motion_settings.cpp
  src/primitives.cpp
  src/trajectory.cpp
)
target_include_directories(grab_tamp_motion PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>
  ${MUJOCO_INCLUDE_DIR})
target_include_directories(grab_tamp_motion SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})
target_link_libraries(grab_tamp_motion PUBLIC grab_tamp_core ${MUJOCO_LIBRARY} fcl ${OMPL_LIBRARIES} Eigen3::Eigen)
set_target_properties(grab_tamp_motion PROPERTIES POSITION_INDEPENDENT_CODE ON)
