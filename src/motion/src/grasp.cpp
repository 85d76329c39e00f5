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

// A rim is come down on straight from above, however the hand leans: along
// a leaning approach, the inner finger would cross the wall's top on its way
// in, and on a narrow vessel it does so barely above it.
Grasp withPregraspAbove(const Eigen::Isometry3d& hand, double width, double approach) {
  Grasp grasp{hand, hand, width};
  grasp.pregrasp.translation().z() += approach;
  return grasp;
}

const std::vector<double> kPitches{0.8, 0.5, 1.1, 0.0};  // radians from straight down a top grasp leans towards its far side
constexpr double kMaxInwardPitch = 0.5;
constexpr double kElongated = 3.0;     // length over width beyond which an object is held near an end
constexpr double kMinWall = 0.004;     // rims thinner than this are pinched as if this thick
constexpr int kRimGrasps = 6;          // around the rim, nearest first

// A hand coming down, leaning by `pitch` towards `lean` (horizontal), its
// fingers closing along `closing` made square to the approach.
Eigen::Isometry3d downwardHand(const Eigen::Vector3d& at, const Eigen::Vector3d& lean, const Eigen::Vector3d& closing,
                               double pitch) {
  const Eigen::Vector3d approach = std::cos(pitch) * -Eigen::Vector3d::UnitZ() + std::sin(pitch) * lean;
  return handPose(at, approach, closing - closing.dot(approach) * approach);
}

// Where along an object a top grasp holds it (`offset` along `lean`), which
// way along it the hand leans from straight down, and by how much.
struct Hold {
  double offset;
  Eigen::Vector3d lean;
  std::vector<double> pitches;
};

// Leaning towards the free end, the hand comes from above once that end
// points down (into a vessel, onto a screw head), not with the wrist below
// the hand. An elongated object is held near the robot's end first, leaning
// away from the robot. One whose thicker end is known is held there, its
// thin end free (a screw's shank, a driver's tip): first straight down,
// the pads along it at the support, on a thin shank as on a head, the hand
// upright and level once the thin end points down; then leaning towards the
// thin end. A short one is held no nearer its end than a quarter of its length.
std::vector<Hold> holdsOf(const core::ObjectEvidence& object, const Eigen::Vector2d& from, const GraspSettings& s) {
  Eigen::Vector3d along(std::cos(object.yaw), std::sin(object.yaw), 0.0);
  const Eigen::Vector3d away(object.position[0] - from.x(), object.position[1] - from.y(), 0.0);
  if (along.dot(away) < 0) along = -along;
  if (!isElongated(object)) return {{0.0, along, kPitches}};
  const double length = object.extents.length->value;
  const double reach = length / 2 - std::min(s.end_margin, length / 4);
  if (!object.thin_end) return {{-reach, along, kPitches}, {reach, along, kPitches}, {0.0, along, kPitches}};
  const Eigen::Vector3d thick = along.dot(Eigen::Vector3d(object.thin_end->data())) > 0 ? Eigen::Vector3d(-along) : along;
  return {{reach, thick, {0.0}}, {-reach, -thick, {0.5, 0.8, 1.1}}, {0.0, -thick, kPitches}};
}

// The fingers close across the lean of an elongated object's hold, and
// across a compact object's yaw from whichever side the robot comes: turned
// half round with that side, the hand leaves the wrist where the arm reaches
// a compact object's place worse.
Eigen::Vector3d closingAxis(const core::ObjectEvidence& object, const Hold& hold) {
  if (isElongated(object)) return {-hold.lean.y(), hold.lean.x(), 0.0};
  return {-std::sin(object.yaw), std::cos(object.yaw), 0.0};
}

void addTopGrasps(const core::ObjectEvidence& object, const Eigen::Vector2d& from, double bottom, const GraspSettings& s,
                  std::vector<Grasp>& grasps) {
  const double width = object.extents.width->value, height = object.extents.height->value;
  for (const Hold& hold : holdsOf(object, from, s))
    for (double pitch : hold.pitches) {
      // The pads' lowest corner is finger_tip along the approach and half a pad
      // across it from the site: on a flat object it goes down to the support
      // (a millimetre into it, where perception put it), so that the pads close
      // on the object's whole thickness and it cannot slip under them.
      const double lowest = s.finger_tip * std::cos(pitch) + s.pad_half_height * std::sin(pitch);
      const double z = std::max(bottom + height - std::min(s.top_depth, height / 2), bottom + lowest - 0.001);
      const Eigen::Vector3d at(object.position[0], object.position[1], z);
      grasps.push_back(withPregrasp(downwardHand(at + hold.offset * hold.lean, hold.lean, closingAxis(object, hold), pitch), width, s.approach));
    }
}

void addRimGrasps(const core::ObjectEvidence& object, const Eigen::Vector2d& from, double bottom, const GraspSettings& s,
                  std::vector<Grasp>& grasps) {
  const double outer = object.extents.length->value / 2, inner = object.cavity.opening->value / 2;
  const double wall = std::max(kMinWall, outer - inner);
  const Eigen::Vector3d centre(object.position[0], object.position[1], 0.0);
  const double nearest = std::atan2(from.y() - centre.y(), from.x() - centre.x());
  const double top = bottom + object.extents.height->value;
  for (int k = 0; k < kRimGrasps; ++k) {
    const double angle = nearest + (k % 2 ? 1 : -1) * ((k + 1) / 2) * (M_PI / kRimGrasps);
    const Eigen::Vector3d radial(std::cos(angle), std::sin(angle), 0.0);
    const Eigen::Vector3d at = centre + (inner + wall / 2) * radial + Eigen::Vector3d(0, 0, top - s.top_depth);
    // Leaning along the rim keeps the fingers closing straight across the
    // wall; leaning inwards tilts them, tolerable only a little.
    const Eigen::Vector3d along_rim(-radial.y(), radial.x(), 0.0);
    for (double pitch : kPitches)
      for (const Eigen::Vector3d& lean : {along_rim, Eigen::Vector3d(-along_rim), Eigen::Vector3d(-radial)}) {
        if (pitch == 0.0 && lean != along_rim) continue;  // straight down, every lean is the same hand
        if (lean.dot(radial) > -0.5 || pitch <= kMaxInwardPitch)
          grasps.push_back(withPregraspAbove(downwardHand(at, lean, radial, pitch), wall, s.approach));
      }
  }
}

}  // namespace

bool isElongated(const core::ObjectEvidence& object) {
  return object.extents.length && object.extents.width && object.extents.length->value > kElongated * object.extents.width->value;
}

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
  if (width <= s.max_width) addTopGrasps(object, from, bottom, s, grasps);
  else if (object.cavity.opening && object.cavity.opening->value < length) addRimGrasps(object, from, bottom, s, grasps);
  return grasps;
}

}  // namespace grab_tamp::motion
