// Whole plans, perceived, grounded and planned as a trial does, executed in
// MuJoCo to the goals the evaluator checks.
#include <gtest/gtest.h>

#include "motion/plan_runner.h"

namespace grab_tamp::test {
namespace {

struct PlanRun {
  int steps = 0, done = 0;
  std::vector<sim::GoalResult> goals;
  std::string failure;
};

PlanRun runPlan(const std::string& variant, unsigned seed) {
  const std::string domain = domainOf(variant);
  ompl::RNG::setSeed(seed);
  sim::SimWorld world(GRAB_TAMP_SCENES_DIR, domain, variant, seed);
  sim::ProcessModel process(world, sim::ProcessSettings::load(GRAB_TAMP_SCENES_DIR "/process.yaml"));
  const GroundedPlan grounded = groundAndPlan(world, domain, seed);
  PlanRun run;
  run.steps = static_cast<int>(grounded.plan.size());
  run.failure = grounded.failure;
  if (grounded.plan.empty()) return run;
  PlanExecution execution(world, process, grounded, domain, seed);
  run.done = execution.run([&](const planning::PlanStep& step, const motion::Outcome& outcome) {
    if (!outcome) run.failure = planning::toString(step) + ": " + outcome.detail;
  });
  run.goals = execution.goals();
  return run;
}

void expectEveryGoal(const PlanRun& run) {
  EXPECT_EQ(run.failure, "");
  EXPECT_GT(run.steps, 0);
  EXPECT_EQ(run.done, run.steps);
  for (const auto& goal : run.goals) EXPECT_TRUE(goal.satisfied) << goal.detail;
}

// Cups and plates from the sideboard to the table by each seat, where its
// person reaches them beside each other, the remote to the coffee table
// between the seats; the tables are perceived objects, not regions of the map.
TEST(Plans, ALivingRoomPlanSetsEachPersonsTableAndTheRemoteBetweenThem) {
  const PlanRun run = runPlan("l01_sideboard", 1);
  EXPECT_EQ(run.goals.size(), 5u);
  expectEveryGoal(run);
}

// The right table is small: its cup and plate fit only packed from one side.
TEST(Plans, ASmallTableTakesItsCupAndPlateSideBySide) {
  const PlanRun run = runPlan("l04_small_right_table", 1);
  EXPECT_EQ(run.goals.size(), 5u);
  expectEveryGoal(run);
}

}  // namespace
}  // namespace grab_tamp::test
