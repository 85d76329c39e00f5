#include "grab_tamp/motion/manipulator.h"

#include <cmath>

namespace grab_tamp::motion {
namespace {

constexpr double kStraightStep = 0.01;  // metres between IK steps of a straight hand motion
constexpr double kLift = 0.12;          // how high a picked object is lifted
constexpr double kTimeStep = 0.02;      // seconds between trajectory points
constexpr double kCloseEnough = 1e-3;   // a standing pose this near needs no drive
constexpr int kStandingSamples = 80;
constexpr double kSqueeze = 0.004;     // fingers close this much under the measured width
constexpr double kNear = 0.02;          // slack around a perceived box that still counts as the object
// Standing poses: this far behind the hand's first pose (m), this far to
// either side, headings spread by this much (rad).
constexpr double kStandMin = 0.3, kStandMax = 0.7, kStandLateral = 0.25, kStandTurn = 0.3;

double headingOf(const Eigen::Vector3d& direction) { return std::atan2(direction.y(), direction.x()); }

Outcome failed(Failure failure, std::string detail) { return {failure, std::move(detail)}; }

}  // namespace

const char* toString(Failure failure) {
  switch (failure) {
    case Failure::None: return "none";
    case Failure::IkFailure: return "IK failure";
    case Failure::PlanningTimeout: return "planning timeout";
    case Failure::Collision: return "collision";
    case Failure::GraspLost: return "grasp lost";
    case Failure::PreconditionNotMet: return "precondition not met in the world";
  }
  return "?";
}

Manipulator::Manipulator(const mjModel* model, MotionSettings settings, Controller& controller, unsigned seed)
    : settings_(std::move(settings)), controller_(controller),
      kinematics_(std::make_unique<KinematicModel>(model, settings_.robot)), rng_(seed) {
  sync();
  collisions_ = std::make_unique<CollisionWorld>(*kinematics_, settings_.planning.collision_margin);
  planner_ = std::make_unique<MotionPlanner>(*kinematics_, *collisions_, settings_.planning);
  sync();
}

void Manipulator::sync() {
  const std::vector<double> state = controller_.worldState();
  kinematics_->setWorldState(state.data());
  if (collisions_) collisions_->refreshWorld();
}

std::optional<BasePose> Manipulator::standingPose(const std::vector<Eigen::Isometry3d>& poses, double heading) {
  sync();
  const BasePose kept = kinematics_->base();
  const Eigen::Vector3d point = poses.front().translation();
  std::uniform_real_distribution<double> distance(kStandMin, kStandMax), lateral(-kStandLateral, kStandLateral);
  std::normal_distribution<double> turn(0.0, kStandTurn);
  std::optional<BasePose> found;
  for (int sample = 0; sample < kStandingSamples && !found; ++sample) {
    const double a = heading + turn(rng_), d = distance(rng_), side = lateral(rng_);
    const BasePose base{point.x() - d * std::cos(a) - side * std::sin(a), point.y() - d * std::sin(a) + side * std::cos(a),
                        a + turn(rng_)};
    kinematics_->setBase(base);
    if (collisions_->armInCollision(kinematics_->restPosture())) continue;
    bool reachable = true;
    for (const auto& pose : poses) {
      const auto q = kinematics_->solveIk(pose, kinematics_->restPosture(), settings_.ik, rng_);
      reachable = reachable && q && !collisions_->armInCollision(*q);
      if (!reachable) break;
    }
    if (reachable) found = base;
  }
  kinematics_->setBase(kept);
  return found;
}

Outcome Manipulator::driveBase(const BasePose& goal) {
  sync();
  const BasePose start = kinematics_->base();
  if (std::hypot(goal.x - start.x, goal.y - start.y) + std::abs(goal.yaw - start.yaw) < kCloseEnough) return {};
  const Outcome tucked = moveArmTo(kinematics_->restPosture());
  if (!tucked) return tucked;
  const BasePath path = planner_->planBase(goal, BaseBounds{});
  if (path.status != PlanStatus::Solved)
    return failed(path.status == PlanStatus::Timeout ? Failure::PlanningTimeout : Failure::Collision,
                  std::string("base: ") + toString(path.status) + " " + path.detail);
  std::vector<Eigen::VectorXd> waypoints;
  for (const auto& pose : path.waypoints) waypoints.push_back(Eigen::Vector3d(pose.x, pose.y, pose.yaw));
  controller_.followBase(settings_.robot.base_joints, timeParameterize(waypoints, settings_.limits.base_velocity,
                                                                       settings_.limits.base_acceleration, kTimeStep));
  return {};
}

Outcome Manipulator::moveArmTo(const Eigen::VectorXd& goal) {
  sync();
  const Eigen::VectorXd start = kinematics_->arm();
  if ((goal - start).cwiseAbs().maxCoeff() < kCloseEnough) return {};
  const JointPath path = planner_->planArm(start, goal);
  if (path.status != PlanStatus::Solved)
    return failed(path.status == PlanStatus::Timeout ? Failure::PlanningTimeout : Failure::Collision,
                  std::string("arm: ") + toString(path.status) + " " + path.detail);
  controller_.followArm(settings_.robot.arm_joints, timeParameterize(path.waypoints, settings_.limits.max_velocity,
                                                                     settings_.limits.max_acceleration, kTimeStep));
  return {};
}

Outcome Manipulator::moveArmToPose(const Eigen::Isometry3d& hand) {
  sync();
  const auto q = kinematics_->solveIk(hand, kinematics_->arm(), settings_.ik, rng_);
  if (!q) return failed(Failure::IkFailure, "no arm configuration reaches the hand pose");
  return moveArmTo(*q);
}

Outcome Manipulator::moveHandStraight(const Eigen::Isometry3d& to) {
  sync();
  std::vector<Eigen::VectorXd> waypoints{kinematics_->arm()};
  const Eigen::Isometry3d from = kinematics_->handPose(waypoints.back());
  const double length = (to.translation() - from.translation()).norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(length / kStraightStep)));
  for (int k = 1; k <= steps; ++k) {
    Eigen::Isometry3d target = to;
    target.translation() = from.translation() + (to.translation() - from.translation()) * (static_cast<double>(k) / steps);
    const auto q = kinematics_->solveIk(target, waypoints.back(), settings_.ik, rng_);
    if (!q) return failed(Failure::IkFailure, "a straight hand motion leaves the arm's reach");
    waypoints.push_back(*q);
  }
  controller_.followArm(settings_.robot.arm_joints, timeParameterize(waypoints, settings_.limits.max_velocity / 2,
                                                                     settings_.limits.max_acceleration / 2, kTimeStep));
  return {};
}

Outcome Manipulator::pick(const core::ObjectEvidence& object) {
  if (!held_.empty()) return failed(Failure::PreconditionNotMet, "the hand already holds " + held_);
  if (!object.extents.length || !object.extents.height)
    return failed(Failure::PreconditionNotMet, "the extents of " + object.id + " are unknown: no grasp can be chosen");
  sync();
  const BasePose base = kinematics_->base();
  const Eigen::Vector3d half(object.extents.length->value / 2 + kNear, object.extents.length->value / 2 + kNear,
                             object.extents.height->value / 2 + kNear);
  collisions_->ignoreObjectsIn(Eigen::Vector3d(object.position[0], object.position[1], object.position[2]), half);
  for (const Grasp& grasp : graspsFor(object, Eigen::Vector2d(base.x, base.y), grasps_)) {
    Eigen::Isometry3d lifted = grasp.hand;
    lifted.translation().z() += kLift;
    const Eigen::Vector3d approach = grasp.hand.translation() - Eigen::Vector3d(base.x, base.y, 0.0);
    const auto stand = standingPose({grasp.pregrasp, grasp.hand, lifted}, headingOf(approach));
    if (!stand) continue;
    if (Outcome driven = driveBase(*stand); !driven) return driven;
    controller_.open(grasps_.open_width);
    if (Outcome reached = moveArmToPose(grasp.pregrasp); !reached) return reached;
    if (Outcome in = moveHandStraight(grasp.hand); !in) return in;
    held_ = controller_.close(std::max(0.0, grasp.width - kSqueeze));
    if (held_.empty()) return failed(Failure::GraspLost, "the fingers closed on nothing at " + object.id);
    sync();
    collisions_->attach(held_);
    held_height_ = grasp.hand.translation().z() - (object.position[2] - object.extents.height->value / 2);
    grasp_hand_ = grasp.hand;
    return moveHandStraight(lifted);
  }
  return failed(Failure::IkFailure, "no standing pose reaches a grasp of " + object.id);
}

Outcome Manipulator::place(const Eigen::Vector3d& bottom) {
  if (held_.empty()) return failed(Failure::PreconditionNotMet, "the hand holds nothing to place");
  Eigen::Isometry3d release = grasp_hand_;
  release.translation() = bottom + Eigen::Vector3d(0, 0, held_height_ + 0.005);
  Eigen::Isometry3d above = release;
  above.translation().z() += kLift;
  // The hand keeps the grasp's orientation, so the robot stands behind its approach.
  const auto stand = standingPose({above, release}, headingOf(release.linear().col(0)));
  if (!stand) return failed(Failure::IkFailure, "no standing pose reaches the place");
  if (Outcome driven = driveBase(*stand); !driven) return driven;
  if (Outcome reached = moveArmToPose(above); !reached) return reached;
  if (Outcome down = moveHandStraight(release); !down) return down;
  controller_.open(grasps_.open_width);
  collisions_->detach();
  held_.clear();
  Eigen::Isometry3d back = release;
  back.translation() -= grasps_.approach * release.linear().col(0);
  return moveHandStraight(back);
}

}  // namespace grab_tamp::motion
