#include "grab_tamp/motion/look.h"

#include <algorithm>
#include <cmath>

#include "grab_tamp/motion/motion_error.h"

namespace grab_tamp::motion {
namespace {

constexpr int kAimIterations = 6;  // fixed-point steps: the camera sits off the joints' axes
constexpr double kTimeStep = 0.02;  // s between the head trajectory's samples
constexpr int kWidenings = 10;      // stands tried, each kWidening farther than the last: up to 2.4 times the distance asked
constexpr double kWidening = 1.1;

int qposOf(const mjModel* model, const std::string& joint, double range[2]) {
  const int id = mj_name2id(model, mjOBJ_JOINT, joint.c_str());
  if (id < 0) throw MotionError("look.head_joints: the model has no joint '" + joint + "'");
  range[0] = model->jnt_range[2 * id];
  range[1] = model->jnt_range[2 * id + 1];
  return model->jnt_qposadr[id];
}

// Azimuth and elevation of a direction in the world frame.
std::pair<double, double> bearing(const Eigen::Vector3d& direction) {
  return {std::atan2(direction.y(), direction.x()), std::atan2(direction.z(), direction.head<2>().norm())};
}

bool within(double value, const double range[2]) { return range[0] <= value && value <= range[1]; }

}  // namespace

HeadAim::HeadAim(const mjModel* model, const MotionSettings& settings)
    : kinematics_(model, settings.robot), settings_(settings.look) {
  pan_qpos_ = qposOf(model, settings_.head_joints.at(0), pan_range_);
  tilt_qpos_ = qposOf(model, settings_.head_joints.at(1), tilt_range_);
  camera_ = mj_name2id(model, mjOBJ_CAMERA, settings_.camera.c_str());
  if (camera_ < 0) throw MotionError("look.camera: the model has no camera '" + settings_.camera + "'");
  for (const int group : settings_.occluder_groups) occluders_[group] = 1;
}

void HeadAim::setWorldState(const std::vector<double>& qpos) {
  if (static_cast<int>(qpos.size()) != kinematics_.model()->nq)
    throw MotionError("the world's state has " + std::to_string(qpos.size()) + " coordinates, the model " +
                      std::to_string(kinematics_.model()->nq));
  kinematics_.setWorldState(qpos.data());
}

HeadAngles HeadAim::anglesIn(const std::vector<double>& qpos) const { return {qpos.at(pan_qpos_), qpos.at(tilt_qpos_)}; }

bool HeadAim::sees(const BasePose& base, const HeadAngles& angles, const Eigen::Vector3d& target) {
  const Eigen::Vector3d from = cameraPose(base, angles).translation(), along = target - from;
  const double distance = along.norm();
  const Eigen::Vector3d direction = along / distance;
  int geom = -1;
  const mjtNum hit = mj_ray(kinematics_.model(), kinematics_.data(), from.data(), direction.data(), occluders_, 1, -1, &geom);
  return hit < 0 || hit >= distance - settings_.sight_margin;
}

// A MuJoCo camera looks along its -z.
Eigen::Isometry3d HeadAim::cameraPose(const BasePose& base, const HeadAngles& angles) {
  kinematics_.setBase(base);
  mjData* data = kinematics_.data();
  data->qpos[pan_qpos_] = angles.pan;
  data->qpos[tilt_qpos_] = angles.tilt;
  mj_kinematics(kinematics_.model(), data);
  mj_camlight(kinematics_.model(), data);
  return poseFromMujoco(data->cam_xpos + 3 * camera_, data->cam_xmat + 9 * camera_);
}

// Pan turns the camera's azimuth and tilt lowers its elevation, one for
// one: each step corrects both by what is left.
std::optional<HeadAngles> HeadAim::at(const BasePose& base, const Eigen::Vector3d& target) {
  HeadAngles angles;
  for (int i = 0; i < kAimIterations; ++i) {
    const Eigen::Isometry3d camera = cameraPose(base, angles);
    const auto [want_azimuth, want_elevation] = bearing(target - camera.translation());
    const auto [azimuth, elevation] = bearing(-camera.linear().col(2));
    angles.pan = std::remainder(angles.pan + want_azimuth - azimuth, 2 * M_PI);
    angles.tilt -= want_elevation - elevation;
  }
  if (!within(angles.pan, pan_range_) || !within(angles.tilt, tilt_range_)) return std::nullopt;
  return angles;
}

Looker::Looker(const mjModel* model, const MotionSettings& settings, Manipulator& manipulator, Controller& controller)
    : settings_(settings.look), manipulator_(manipulator), controller_(controller),
      kinematics_(model, settings.robot), aim_(model, settings) {}

std::vector<std::pair<BasePose, HeadAngles>> Looker::stands(const Eigen::Vector3d& target, double distance, const BasePose& from,
                                                            const std::vector<double>& around) {
  std::vector<double> headings;
  const double towards_robot = std::atan2(from.y - target.y(), from.x - target.x());
  const double step = 2 * M_PI / settings_.headings;
  for (int k = 0; k < settings_.headings; ++k)
    headings.push_back(towards_robot + (k % 2 ? 1 : -1) * ((k + 1) / 2) * step);  // 0, +1, -1, +2, ... steps from the robot's side
  std::vector<std::pair<BasePose, HeadAngles>> asked, others;
  const auto collect = [&](const std::vector<double>& directions, std::vector<std::pair<BasePose, HeadAngles>>& into) {
    for (const double direction : directions)
      for (const double side : {1.0, -1.0})
        if (auto stand = standAround(target, distance, direction, side)) into.push_back(*stand);
  };
  collect(around, asked);
  collect(headings, others);
  // Of the headings all round, the nearest stands first (the image resolves
  // more), the robot's side first among those as near.
  const auto reach = [&](const std::pair<BasePose, HeadAngles>& stand) {
    return std::hypot(stand.first.x - target.x(), stand.first.y - target.y());
  };
  std::stable_sort(others.begin(), others.end(), [&](const auto& a, const auto& b) { return reach(a) < reach(b) - 1e-6; });
  asked.insert(asked.end(), others.begin(), others.end());
  return asked;
}

// The nearest stand `distance` or farther (in steps of kWidening) from the
// target in direction `around`, the head turned to `side`, where the base
// stands free and from which the head aims at the target within max_tilt and
// sees it: a low target needs a stand far enough for the tilt, one inside a
// bin a stand near enough to see over its wall, one in a cabinet a stand
// clear of its open door.
std::optional<std::pair<BasePose, HeadAngles>> Looker::standAround(const Eigen::Vector3d& target, double distance, double around,
                                                                   double side) {
  const double facing = around + M_PI;  // from the stand towards the target
  for (int widening = 0; widening < kWidenings; ++widening, distance *= kWidening) {
    const BasePose stand{target.x() + distance * std::cos(around), target.y() + distance * std::sin(around),
                         std::remainder(facing - side * settings_.side_pan, 2 * M_PI)};
    const auto head = aim_.at(stand, target);
    if (head && head->tilt <= settings_.max_tilt && aim_.sees(stand, *head, target) && manipulator_.standsFree(stand))
      return std::make_pair(stand, *head);
  }
  return std::nullopt;
}

BasePose Looker::mirrorTheWorld() {
  const std::vector<double> state = controller_.worldState();
  kinematics_.setWorldState(state.data());
  aim_.setWorldState(state);
  return kinematics_.base();
}

LookOutcome Looker::look(const Eigen::Vector3d& target, double distance, const std::vector<double>& around) {
  const BasePose from = mirrorTheWorld();
  LookOutcome result;
  result.outcome = {Failure::Collision,
                    "look: no free stand " + std::to_string(distance) + " m from the point aims the head at it with a clear line of sight"};
  int attempts = 0;
  for (const auto& [stand, head] : stands(target, distance, from, around)) {
    if (attempts++ == settings_.attempts) break;
    result.outcome = manipulator_.driveBase(stand);
    if (!result.outcome) {
      if (!result.outcome.anotherPoseMayDo()) return result;
      continue;
    }
    const std::vector<double> now = controller_.worldState();
    kinematics_.setWorldState(now.data());
    const BasePose reached = kinematics_.base();
    result.stand = reached;
    result.base_moved = std::hypot(reached.x - from.x, reached.y - from.y) > 0.01 || std::abs(reached.yaw - from.yaw) > 0.01;
    const auto aimed = aim_.at(reached, target);  // from where the base stopped
    if (!aimed) {
      result.outcome = {Failure::IkFailure, "look: the head cannot aim at the point from where the base stopped"};
      continue;
    }
    result.head = *aimed;
    turnHead(*aimed);
    return result;
  }
  return result;
}

LookOutcome Looker::aimFromHere(const Eigen::Vector3d& target, bool through_the_hand) {
  LookOutcome result;
  result.stand = mirrorTheWorld();
  const auto aimed = aim_.at(result.stand, target);
  if (!aimed) {
    result.outcome = {Failure::IkFailure, "look: the head cannot aim at the point from where the base stands"};
    return result;
  }
  if (!through_the_hand && (aimed->tilt > settings_.max_tilt || !aim_.sees(result.stand, *aimed, target))) {
    result.outcome = {Failure::Collision, "look: from where the base stands, something is in the way of the point"};
    return result;
  }
  result.head = *aimed;
  turnHead(*aimed);
  return result;
}

void Looker::faceAhead() { turnHead(HeadAngles{}); }

void Looker::turnHead(const HeadAngles& angles) {
  const HeadAngles now = aim_.anglesIn(controller_.worldState());
  Eigen::VectorXd start(2), goal(2);
  start << now.pan, now.tilt;
  goal << angles.pan, angles.tilt;
  controller_.followHead(settings_.head_joints,
                         timeParameterize({start, goal}, settings_.head_velocity, settings_.head_acceleration, kTimeStep));
}

}  // namespace grab_tamp::motion
