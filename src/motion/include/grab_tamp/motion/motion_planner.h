#pragma once
// Collision-free motion with OMPL: the arm in joint space (the planner named
// by planning.planner, RRTConnect by default), validity from the FCL
// collision world at the configured resolution, then shortcutting and
// smoothing; the base in (x, y, yaw), within the yaw joint's range, with
// the arm held as it is.
#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "grab_tamp/motion/collision_world.h"

namespace grab_tamp::motion {

enum class PlanStatus { Solved, StartInCollision, GoalInCollision, Timeout };
const char* toString(PlanStatus status);

struct JointPath {
  PlanStatus status = PlanStatus::Timeout;
  std::vector<Eigen::VectorXd> waypoints;  // start first, goal last
  double planning_seconds = 0;
  std::string detail;  // the colliding pair for a start or goal in collision
};

struct BasePath {
  PlanStatus status = PlanStatus::Timeout;
  std::vector<BasePose> waypoints;
  double planning_seconds = 0;
  std::string detail;
};

// Bounds of the base's workspace (x, y) in the world.
struct BaseBounds {
  double min_x = -3, max_x = 3, min_y = -3, max_y = 3;
};

class MotionPlanner {
 public:
  MotionPlanner(KinematicModel& kinematics, CollisionWorld& collisions, PlanningSettings settings);

  // From `start` to `goal` with the base where the mirror has it. The
  // solution is checked every planning.path_check_step; one that clips an
  // obstacle between the planner's checks is replanned at a finer resolution.
  JointPath planArm(const Eigen::VectorXd& start, const Eigen::VectorXd& goal);
  // From the mirror's base pose to `goal`, the arm as the mirror has it;
  // checked densely and refined as planArm's solutions are.
  BasePath planBase(const BasePose& goal, const BaseBounds& bounds);
  // Whether the straight joint-space segments between the waypoints are
  // free, checked every path_check_step.
  bool denselyFree(const std::vector<Eigen::VectorXd>& path);

 private:
  JointPath planArmOnce(const Eigen::VectorXd& start, const Eigen::VectorXd& goal, const PlanningSettings& settings);
  BasePath planBaseOnce(const BasePose& start, const BasePose& goal, const BaseBounds& bounds, const PlanningSettings& settings);
  // Plans with planOnce, replanning at a finer resolution while the solution fails denselyFree.
  template <typename Path, typename PlanOnce, typename Free>
  Path refined(PlanOnce planOnce, Free denselyFree);
  bool segmentsFree(const std::vector<Eigen::VectorXd>& path, const std::function<bool(const Eigen::VectorXd&)>& inCollision) const;

  KinematicModel& kinematics_;
  CollisionWorld& collisions_;
  PlanningSettings settings_;
};

}  // namespace grab_tamp::motion
