#pragma once
// The motions the action primitives are built from: drive the base to a
// standing pose, move the arm collision-free, move the hand in a straight
// line, grasp and release. Motions run on a Controller (the simulator in
// tests, the sim bridge's trajectory actions in the node); the collision
// world is refreshed from the controller's state before each.
#include <memory>
#include <random>
#include <string>

#include "grab_tamp/motion/grasp.h"
#include "grab_tamp/motion/motion_planner.h"
#include "grab_tamp/motion/trajectory.h"

namespace grab_tamp::motion {

enum class Failure { None, IkFailure, PlanningTimeout, Collision, GraspLost, PreconditionNotMet };
const char* toString(Failure failure);

struct Outcome {
  Failure failure = Failure::None;
  std::string detail;
  explicit operator bool() const { return failure == Failure::None; }
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual void followArm(const std::vector<std::string>& joints, const std::vector<TimedPoint>& trajectory) = 0;
  virtual void followBase(const std::vector<std::string>& joints, const std::vector<TimedPoint>& trajectory) = 0;
  // Opens the fingers to `width`, releasing what they hold.
  virtual void open(double width) = 0;
  // Closes the fingers to `width` (a little under the object's, to press
  // it); the object held afterwards, or "".
  virtual std::string close(double width) = 0;
  // The world's state (qpos) the collision world mirrors.
  virtual std::vector<double> worldState() = 0;
};

class Manipulator {
 public:
  Manipulator(const mjModel* model, MotionSettings settings, Controller& controller, unsigned seed);

  // A collision-free base pose from which IK reaches every hand pose of
  // `poses`: sampled behind the first pose along `heading` (the direction
  // the hand approaches in), facing it.
  std::optional<BasePose> standingPose(const std::vector<Eigen::Isometry3d>& poses, double heading);
  Outcome driveBase(const BasePose& goal);
  Outcome moveArmTo(const Eigen::VectorXd& goal);
  Outcome moveArmToPose(const Eigen::Isometry3d& hand);
  // Straight hand motion to `to` through IK steps a centimetre apart.
  Outcome moveHandStraight(const Eigen::Isometry3d& to);
  // Stands where it can, grasps by the first reachable candidate, lifts.
  Outcome pick(const core::ObjectEvidence& object);
  // Lowers the held object so its bottom reaches `bottom`, releases it, retreats.
  Outcome place(const Eigen::Vector3d& bottom);

  const std::string& held() const { return held_; }

 private:
  void sync();

  MotionSettings settings_;
  GraspSettings grasps_;
  Controller& controller_;
  std::unique_ptr<KinematicModel> kinematics_;
  std::unique_ptr<CollisionWorld> collisions_;
  std::unique_ptr<MotionPlanner> planner_;
  std::mt19937 rng_;
  std::string held_;
  double held_height_ = 0;       // from the object's bottom to the hand site
  Eigen::Isometry3d grasp_hand_ = Eigen::Isometry3d::Identity();
};

}  // namespace grab_tamp::motion
