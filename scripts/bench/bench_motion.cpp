// Arm motion planning in the Kitchen (build Release; scripts/bench/run-benchmarks.sh).
// 100 random reachable targets over the counter: a hand position in the
// space above the counter's objects with a random heading, kept only when
// IK finds a collision-free configuration for it. Each is planned from the
// rest posture with the configured planner; when that times out, another
// IK configuration of the same pose, as the Manipulator does. Prints planning time (median,
// 95th percentile) and the success rate, plus one validity check's cost.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <vector>

#include <ompl/util/RandomNumbers.h>

#include "grab_tamp/motion/motion_planner.h"
#include "grab_tamp/sim/sim_world.h"

namespace {

using namespace grab_tamp;

constexpr int kTargets = 100;
constexpr int kGoalAttempts = 3;  // arm configurations per target, as Manipulator::moveArmToPose tries

double quantile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  return values.empty() ? NAN : values[std::min(values.size() - 1, static_cast<size_t>(q * (values.size() - 1) + 0.5))];
}

}  // namespace

int main() {
  ompl::RNG::setSeed(2026);  // the planners' sampling, for figures that repeat
  const auto settings = motion::MotionSettings::load(GRAB_TAMP_CONFIG_DIR "/motion.yaml");
  sim::SimWorld world(GRAB_TAMP_SCENES_DIR, "kitchen", "k01_counter_and_d1", 1);
  motion::KinematicModel kinematics(world.model(), settings.robot);
  kinematics.setWorldState(world.data()->qpos);
  kinematics.setBase({0.45, -0.3, 0.0});
  motion::CollisionWorld collisions(kinematics, settings.planning.collision_margin);
  collisions.refreshWorld();
  motion::MotionPlanner planner(kinematics, collisions, settings.planning);
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> x(0.85, 1.1), y(-0.6, 0.0), z(1.0, 1.3), heading(-1.5, 1.5);
  std::vector<double> planning_ms, ik_ms;
  int solved = 0, sampled = 0;
  while (static_cast<int>(planning_ms.size()) < kTargets) {
    ++sampled;
    Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
    target.translation() = Eigen::Vector3d(x(rng), y(rng), z(rng));
    target.linear() = Eigen::AngleAxisd(heading(rng), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const auto ik_start = std::chrono::steady_clock::now();
    const auto goal = kinematics.solveIk(target, kinematics.restPosture(), settings.ik, rng);
    ik_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - ik_start).count());
    if (!goal || collisions.armInCollision(*goal)) continue;
    // As the Manipulator does: when the planner times out, another configuration of the same pose.
    motion::JointPath path = planner.planArm(kinematics.restPosture(), *goal);
    double seconds = path.planning_seconds;
    for (int attempt = 1; attempt < kGoalAttempts && path.status == motion::PlanStatus::Timeout; ++attempt) {
      const auto other = kinematics.solveIk(target, kinematics.randomArm(rng), settings.ik, rng);
      if (!other || collisions.armInCollision(*other)) continue;
      path = planner.planArm(kinematics.restPosture(), *other);
      seconds += path.planning_seconds;
    }
    planning_ms.push_back(1000 * seconds);
    if (path.status == motion::PlanStatus::Solved) ++solved;
    else std::fprintf(stderr, "target %zu: %s %s\n", planning_ms.size(), motion::toString(path.status), path.detail.c_str());
  }
  const auto check_start = std::chrono::steady_clock::now();
  constexpr int kChecks = 10000;
  for (int i = 0; i < kChecks; ++i) collisions.armInCollision(kinematics.restPosture());
  const double check_us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - check_start).count() / kChecks;
  std::printf("\nArm planning in the Kitchen (k01, base at the counter), planner %s, at most %ld checks or %.1f s, seed 2026\n\n",
              settings.planning.planner.c_str(), settings.planning.max_checks, settings.planning.timeout);
  std::printf("| measure | value |\n|---|---|\n");
  std::printf("| targets (reachable: IK found a free configuration) | %d of %d sampled |\n", kTargets, sampled);
  std::printf("| success | %d / %d (%.0f%%) |\n", solved, kTargets, 100.0 * solved / kTargets);
  std::printf("| planning time, median | %.1f ms |\n| planning time, p95 | %.1f ms |\n", quantile(planning_ms, 0.5),
              quantile(planning_ms, 0.95));
  std::printf("| IK, median (all samples) | %.2f ms |\n| one validity check | %.1f us |\n", quantile(ik_ms, 0.5), check_us);
  return solved == kTargets ? 0 : 1;
}
