#include "grab_tamp/motion/motion_planner.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "grab_tamp/motion/motion_error.h"

namespace grab_tamp::motion {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

ob::PlannerPtr makePlanner(const std::string& name, const ob::SpaceInformationPtr& space) {
  if (name == "RRTConnect") return std::make_shared<og::RRTConnect>(space);
  if (name == "RRT") return std::make_shared<og::RRT>(space);
  if (name == "PRM") return std::make_shared<og::PRM>(space);
  if (name == "KPIECE1") return std::make_shared<og::KPIECE1>(space);
  if (name == "BKPIECE1") return std::make_shared<og::BKPIECE1>(space);
  if (name == "LBKPIECE1") return std::make_shared<og::LBKPIECE1>(space);
  throw MotionError("unknown planner '" + name + "'");
}

constexpr int kRefinements = 3;  // replans at ever finer resolution when a solution clips an obstacle

std::string contactText(CollisionWorld& collisions) {
  const auto [a, b] = collisions.firstContact();
  return a + " touches " + b;
}

// Solves a SimpleSetup whose start and goal are set; fills the status.
template <typename Path>
bool solve(og::SimpleSetup& setup, const PlanningSettings& settings, Path& result) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  setup.setPlanner(makePlanner(settings.planner, setup.getSpaceInformation()));
  setup.getSpaceInformation()->setStateValidityCheckingResolution(settings.resolution);
  const ob::StateValidityCheckerPtr checker = setup.getStateValidityChecker();
  long checks = 0;
  setup.setStateValidityChecker([&checks, checker](const ob::State* state) {
    ++checks;
    return checker->isValid(state);
  });
  ob::PlannerTerminationCondition done = ob::timedPlannerTerminationCondition(settings.timeout);
  if (settings.max_checks > 0)
    done = ob::plannerOrTerminationCondition(done, ob::PlannerTerminationCondition([&checks, &settings] {
                                               return checks >= settings.max_checks;
                                             }));
  const auto started = std::chrono::steady_clock::now();
  const ob::PlannerStatus status = setup.solve(done);
  if (status == ob::PlannerStatus::EXACT_SOLUTION && settings.simplify) setup.simplifySolution();
  result.planning_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  result.status = status == ob::PlannerStatus::EXACT_SOLUTION ? PlanStatus::Solved : PlanStatus::Timeout;
  return result.status == PlanStatus::Solved;
}

}  // namespace

const char* toString(PlanStatus status) {
  switch (status) {
    case PlanStatus::Solved: return "solved";
    case PlanStatus::StartInCollision: return "start in collision";
    case PlanStatus::GoalInCollision: return "goal in collision";
    case PlanStatus::Timeout: return "planning timeout";
  }
  return "?";
}

MotionPlanner::MotionPlanner(KinematicModel& kinematics, CollisionWorld& collisions, PlanningSettings settings)
    : kinematics_(kinematics), collisions_(collisions), settings_(std::move(settings)) {}

bool MotionPlanner::denselyFree(const std::vector<Eigen::VectorXd>& path) {
  return segmentsFree(path, [this](const Eigen::VectorXd& arm) { return collisions_.armInCollision(arm); });
}

bool MotionPlanner::segmentsFree(const std::vector<Eigen::VectorXd>& path,
                                 const std::function<bool(const Eigen::VectorXd&)>& inCollision) const {
  for (size_t i = 1; i < path.size(); ++i) {
    const Eigen::VectorXd delta = path[i] - path[i - 1];
    const int steps = std::max(1, static_cast<int>(std::ceil(delta.cwiseAbs().maxCoeff() / settings_.path_check_step)));
    for (int k = 1; k < steps; ++k)
      if (inCollision(path[i - 1] + delta * (static_cast<double>(k) / steps))) return false;
  }
  return true;
}

template <typename Path, typename PlanOnce, typename Free>
Path MotionPlanner::refined(PlanOnce planOnce, Free denselyFree) {
  PlanningSettings settings = settings_;
  Path result;
  double seconds = 0;
  for (int attempt = 0; attempt <= kRefinements; ++attempt, settings.resolution /= 2) {
    result = planOnce(settings);
    seconds += result.planning_seconds;
    if (result.status != PlanStatus::Solved || denselyFree(result.waypoints)) break;
    result.status = PlanStatus::Timeout;
    result.detail = "every solution clipped an obstacle between its checked states";
  }
  result.planning_seconds = seconds;
  return result;
}

JointPath MotionPlanner::planArm(const Eigen::VectorXd& start, const Eigen::VectorXd& goal) {
  return refined<JointPath>([&](const PlanningSettings& settings) { return planArmOnce(start, goal, settings); },
                            [this](const std::vector<Eigen::VectorXd>& path) { return denselyFree(path); });
}

JointPath MotionPlanner::planArmOnce(const Eigen::VectorXd& start, const Eigen::VectorXd& goal,
                                     const PlanningSettings& settings) {
  JointPath result;
  const int n = kinematics_.armDofs();
  if (collisions_.armInCollision(start)) {
    result.status = PlanStatus::StartInCollision;
    result.detail = contactText(collisions_);
    return result;
  }
  if (collisions_.armInCollision(goal)) {
    result.status = PlanStatus::GoalInCollision;
    result.detail = contactText(collisions_);
    return result;
  }
  auto space = std::make_shared<ob::RealVectorStateSpace>(n);
  ob::RealVectorBounds bounds(n);
  for (int i = 0; i < n; ++i) {
    bounds.setLow(i, kinematics_.lowerLimits()[i]);
    bounds.setHigh(i, kinematics_.upperLimits()[i]);
  }
  space->setBounds(bounds);
  og::SimpleSetup setup(space);
  setup.setStateValidityChecker([this, n](const ob::State* state) {
    const auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
    return !collisions_.armInCollision(Eigen::Map<const Eigen::VectorXd>(values, n));
  });
  ob::ScopedState<ob::RealVectorStateSpace> from(space), to(space);
  for (int i = 0; i < n; ++i) {
    from[i] = start[i];
    to[i] = goal[i];
  }
  setup.setStartAndGoalStates(from, to);
  if (!solve(setup, settings, result)) return result;
  for (const auto* state : setup.getSolutionPath().getStates()) {
    const auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
    result.waypoints.emplace_back(Eigen::Map<const Eigen::VectorXd>(values, n));
  }
  return result;
}

BasePath MotionPlanner::planBase(const BasePose& goal, const BaseBounds& limits) {
  const BasePose start = kinematics_.base();
  BasePose to = goal;
  to.yaw = std::remainder(goal.yaw, 2 * M_PI);  // the yaw joint's range
  const auto baseInCollision = [this](const Eigen::VectorXd& pose) {
    kinematics_.setBase({pose[0], pose[1], pose[2]});
    return collisions_.inCollision();
  };
  const auto asVectors = [](const std::vector<BasePose>& poses) {
    std::vector<Eigen::VectorXd> vectors;
    for (const auto& pose : poses) vectors.push_back(Eigen::Vector3d(pose.x, pose.y, pose.yaw));
    return vectors;
  };
  BasePath result = refined<BasePath>(
      [&](const PlanningSettings& settings) { return planBaseOnce(start, to, limits, settings); },
      [&](const std::vector<BasePose>& path) { return segmentsFree(asVectors(path), baseInCollision); });
  kinematics_.setBase(start);
  return result;
}

// In (x, y, yaw) with the yaw joint's limits, not in SE(2): the base turns
// as the planner checked it, never the other way round through the limit.
BasePath MotionPlanner::planBaseOnce(const BasePose& start, const BasePose& goal, const BaseBounds& limits,
                                     const PlanningSettings& settings) {
  BasePath result;
  auto check = [&](const BasePose& pose) {
    kinematics_.setBase(pose);
    return !collisions_.inCollision();
  };
  if (!check(goal)) {
    result.status = PlanStatus::GoalInCollision;
    result.detail = contactText(collisions_);
    return result;
  }
  if (!check(start)) {
    result.status = PlanStatus::StartInCollision;
    result.detail = contactText(collisions_);
    return result;
  }
  auto space = std::make_shared<ob::RealVectorStateSpace>(3);
  ob::RealVectorBounds bounds(3);
  bounds.setLow(0, limits.min_x);
  bounds.setHigh(0, limits.max_x);
  bounds.setLow(1, limits.min_y);
  bounds.setHigh(1, limits.max_y);
  bounds.setLow(2, -M_PI);
  bounds.setHigh(2, M_PI);
  space->setBounds(bounds);
  og::SimpleSetup setup(space);
  const auto poseOf = [](const ob::State* state) {
    const auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
    return BasePose{values[0], values[1], values[2]};
  };
  setup.setStateValidityChecker([&](const ob::State* state) { return check(poseOf(state)); });
  ob::ScopedState<ob::RealVectorStateSpace> from(space), to(space);
  from[0] = start.x, from[1] = start.y, from[2] = std::clamp(start.yaw, -M_PI, M_PI);
  to[0] = goal.x, to[1] = goal.y, to[2] = goal.yaw;
  setup.setStartAndGoalStates(from, to);
  if (!solve(setup, settings, result)) return result;
  for (const auto* state : setup.getSolutionPath().getStates()) result.waypoints.push_back(poseOf(state));
  return result;
}

}  // namespace grab_tamp::motion
