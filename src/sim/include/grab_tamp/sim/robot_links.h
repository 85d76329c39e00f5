#pragma once
// The robot's links as a tf tree and its geometry as shapes in the links'
// frames: what rviz needs to draw the robot without a URDF.
#include <string>
#include <vector>

#include "grab_tamp/sim/mujoco_model.h"
#include "grab_tamp/sim/sim_world.h"

namespace grab_tamp::sim {

// The frame of the robot's root body; its parent is the world.
constexpr const char* kRobotRootFrame = "base_link";

// One body of the robot, posed in its parent's frame ("world" for the root).
struct RobotLink {
  std::string frame, parent;
  Pose in_parent;
};

enum class ShapeType { Box, Cylinder, Sphere, Capsule };

// One geom of the robot in its link's frame. `half_extents` are MuJoCo's
// geom sizes: half sizes of a box; radius and half length of a cylinder or
// capsule (along z); radius of a sphere.
struct LinkShape {
  std::string frame;
  ShapeType type = ShapeType::Box;
  double half_extents[3] = {0, 0, 0};
  Pose in_link;
  float rgba[4] = {1, 1, 1, 1};
};

// The bodies below `root_body` (it included), parents before children.
// Throws SimError when the model has no such body.
std::vector<RobotLink> robotLinks(const mjModel* model, const mjData* data, const std::string& root_body = "base");
// The box, cylinder, sphere and capsule geoms of those bodies.
std::vector<LinkShape> robotShapes(const mjModel* model, const std::string& root_body = "base");

}  // namespace grab_tamp::sim
