#include "grab_tamp/motion/held_object.h"

#include <cmath>

namespace grab_tamp::motion {
namespace {

// The heading of `direction` in the x-y plane, taken the way +x points.
double turnOf(Eigen::Vector2d direction) {
  if (direction.x() < 0) direction = -direction;
  return std::atan2(direction.y(), direction.x());
}

}  // namespace

std::optional<SeenInHand> seenInHand(const Eigen::Isometry3d& object_now, const Eigen::Vector3d& held_at,
                                     const core::ObjectEvidence& seen, double max_angle) {
  if (!seen.extents.length) return std::nullopt;
  const Eigen::Isometry3d to_object = object_now.inverse();
  const Eigen::Vector3d centre(seen.position[0], seen.position[1], seen.position[2]);
  const Eigen::Vector3d axis = to_object.linear() * Eigen::Vector3d(std::cos(seen.yaw), std::sin(seen.yaw), 0.0);
  if (std::abs(turnOf(axis.head<2>())) > max_angle) return std::nullopt;
  const double half = seen.extents.length->value / 2;
  const double a = (to_object * (centre + half * axis)).x(), b = (to_object * (centre - half * axis)).x();
  const double middle = 0.5 * (a + b);
  std::optional<Eigen::Vector3d> thin;
  double turn = 0;
  if (seen.thin_end) {
    thin = to_object * (centre + Eigen::Vector3d(seen.thin_end->data()));
    turn = turnOf((*thin - held_at).head<2>());
    if (std::abs(turn) > max_angle) return std::nullopt;
  }
  const Eigen::Matrix3d turned = Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d origin = Eigen::Vector3d(held_at.x(), held_at.y(), 0.0) + turned * Eigen::Vector3d(middle - held_at.x(), 0, 0);
  SeenInHand in_hand;
  in_hand.frame.linear() = turned;
  in_hand.frame.translation() = origin;
  in_hand.length = *seen.extents.length;
  if (thin) in_hand.thin_end = in_hand.frame.inverse() * *thin;
  return in_hand;
}

}  // namespace grab_tamp::motion
