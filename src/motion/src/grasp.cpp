#include "grab_tamp/motion/grasp.h"

#include <cmath>

namespace grab_tamp::motion {
namespace {

Eigen::Isometry3d handPose(const Eigen::Vector3d& position, const Eigen::Vector3d& approach, const Eigen::Vector3d& closing) {
  Eigen::Matrix3d rotation;
  rotation.col(0) = approach.normalized();
  rotation.col(1) = closing.normalized();
  rotation.col(2) = rotation.col(0).cross(rotation.col(1));
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = rotation;
  pose.translation() = position;
  return pose;
}

Grasp withPregrasp(const Eigen::Isometry3d& hand, double width, double approach) {
  Grasp grasp{hand, hand, width};
  grasp.pregrasp.translation() -= approach * hand.linear().col(0);
  return grasp;
}

}  // namespace

std::vector<Grasp> graspsFor(const core::ObjectEvidence& object, const Eigen::Vector2d& from, const GraspSettings& s) {
  std::vector<Grasp> grasps;
  if (!object.extents.length || !object.extents.width || !object.extents.height) return grasps;
  const double length = object.extents.length->value, width = object.extents.width->value;
  const double height = object.extents.height->value;
  const Eigen::Vector3d centre(object.position[0], object.position[1], object.position[2]);
  const double bottom = centre.z() - height / 2;
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  // Side grasps: approach horizontally from the robot's side; an upright
  // round or square body is spanned by its width.
  Eigen::Vector3d towards(centre.x() - from.x(), centre.y() - from.y(), 0.0);
  if (towards.norm() > 1e-6 && width <= s.max_width && length <= s.max_width) {
    towards.normalize();
    const Eigen::Vector3d at(centre.x(), centre.y(), bottom + s.side_height * height);
    grasps.push_back(withPregrasp(handPose(at, towards, up.cross(towards)), width, s.approach));
  }
  // Top grasps: straight down, fingers closing across the narrow axis.
  if (width <= s.max_width) {
    const Eigen::Vector3d across(-std::sin(object.yaw), std::cos(object.yaw), 0.0);
    const Eigen::Vector3d at(centre.x(), centre.y(), bottom + height - std::min(s.top_depth, height / 2));
    grasps.push_back(withPregrasp(handPose(at, -up, across), width, s.approach));
  }
  return grasps;
}

}  // namespace grab_tamp::motion
