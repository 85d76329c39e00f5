// grab_tamp_plan and grab_tamp_build_problem as a user runs them: plans on
// stdout in IPC format, statistics on stderr, exit codes 0/1/2/3.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>

#include "classic_problems.h"
#include "cli_runner.h"
#include "planning_support.h"

namespace grab_tamp::test {
namespace {

CliRun plan(const std::string& arguments) { return runCli(GRAB_TAMP_PLAN_CLI, arguments); }

std::string classic(const std::string& domain, const std::string& problem) {
  return pddlPath(domain) + " " + pddlPath(problem);
}

TEST(PlanCli, PrintsAnIpcPlanAndItsCostAndStatisticsOnStderr) {
  const CliRun run = plan(classic("blocksworld-domain", "blocksworld-sussman"));
  ASSERT_EQ(run.exit_code, 0) << run.all();
  EXPECT_EQ(run.out.substr(0, 14), "(unstack c a)\n");
  EXPECT_NE(run.out.find("\n; cost = 6 (unit cost)\n"), std::string::npos) << run.out;
  EXPECT_NE(run.err.find("search: astar + lmcut, pruning stubborn_sets, solved"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("expanded "), std::string::npos);
  EXPECT_NE(run.err.find("search time "), std::string::npos);
}

TEST(PlanCli, ThePrintedPlanValidates) {
  const CliRun run = plan(classic("logistics-domain", "logistics-2cities") + " --search gbfs");
  ASSERT_EQ(run.exit_code, 0) << run.all();
  const std::string plan_file = ::testing::TempDir() + "logistics.plan";
  std::ofstream(plan_file) << run.out;
  const CliRun check = plan(classic("logistics-domain", "logistics-2cities") + " --validate " + plan_file);
  EXPECT_EQ(check.exit_code, 0) << check.all();
  EXPECT_EQ(check.out, "valid plan\n");
  std::ofstream(plan_file) << "(fly plane airport2 airport1)\n";
  const CliRun bad = plan(classic("logistics-domain", "logistics-2cities") + " --validate " + plan_file);
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_EQ(bad.out, "invalid plan: step 1 (fly plane airport2 airport1): its precondition (at plane airport2) does not hold\n");
}

TEST(PlanCli, UnsolvableExitsWithOneAndExplainsWhyInComments) {
  const CliRun run = plan(classic("logistics-domain", "logistics-no-truck"));
  EXPECT_EQ(run.exit_code, 1) << run.all();
  EXPECT_EQ(run.out.substr(0, 17), "; No plan exists:");
  EXPECT_NE(run.out.find("; Missing: (in-city post2 city1)"), std::string::npos) << run.out;
}

TEST(PlanCli, LimitReachedExitsWithThree) {
  const std::string problem = ::testing::TempDir() + "gripper-12.pddl";
  std::ofstream(problem) << gripperProblem(12);
  const CliRun run = plan(pddlPath("gripper-domain") + " " + problem + " --heuristic blind --max-expansions 100");
  EXPECT_EQ(run.exit_code, 3) << run.all();
  EXPECT_NE(run.out.find("stopped at its expansions limit after 100 expansions"), std::string::npos) << run.out;
}

// 200 balls: each state has hundreds of successors, each an LM-cut
// evaluation over 1,600 operators. The limit is checked at every one.
TEST(PlanCli, ATimeLimitBindsWithinASecondOnATaskTooLargeToSolve) {
  const std::string problem = ::testing::TempDir() + "gripper-200.pddl";
  std::ofstream(problem) << gripperProblem(200);
  const auto start = std::chrono::steady_clock::now();
  const CliRun run = plan(pddlPath("gripper-domain") + " " + problem + " --time-limit 1");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(run.exit_code, 3) << run.all();
  EXPECT_NE(run.out.find("stopped at its time limit"), std::string::npos) << run.out;
  EXPECT_LT(seconds, 5.0) << "a 1 s limit did not bind";
}

TEST(PlanCli, BadInputExitsWithTwoAndSaysWhy) {
  CliRun run = plan(pddlPath("gripper-domain"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("expected DOMAIN and PROBLEM"), std::string::npos) << run.err;
  run = plan(classic("gripper-domain", "gripper-4") + " --heuristic ff");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("ff is not admissible"), std::string::npos) << run.err;
  run = plan(classic("gripper-domain", "gripper-4") + " --search dfs");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("unknown search 'dfs'"), std::string::npos) << run.err;
  run = plan(classic("gripper-domain", "gripper-4") + " --time-limit soon");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("--time-limit: expected a finite number >= 0, got 'soon'"), std::string::npos) << run.err;
  for (const char* endless : {"nan", "inf"}) {
    run = plan(classic("gripper-domain", "gripper-4") + " --time-limit " + endless);
    EXPECT_EQ(run.exit_code, 2) << endless;
    EXPECT_NE(run.err.find("--time-limit: expected a finite number >= 0, got '" + std::string(endless) + "'"), std::string::npos) << run.err;
  }
  const std::string broken = ::testing::TempDir() + "broken.pddl";
  std::ofstream(broken) << "(define (problem p) (:domain gripper) (:objects r - room) (:init (at-robby r)) (:goal (at-robby q)))";
  run = plan(pddlPath("gripper-domain") + " " + broken);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find(broken + ":1:87: undefined object q in the goal: (at-robby q)"), std::string::npos) << run.err;
}

TEST(BuildProblemCli, WritesAProblemThatThePlannerSolves) {
  const std::string config = GRAB_TAMP_CONFIG_DIR;
  const std::string spec = config + "/specs/workshop.yaml", graph = config + "/examples/workshop_after_cabinet.json";
  const CliRun grounding = runCli(GRAB_TAMP_GROUND_CLI, "--spec " + spec + " --graph " + graph);
  ASSERT_EQ(grounding.exit_code, 0) << grounding.all();
  const std::string grounding_file = ::testing::TempDir() + "workshop_grounding.json";
  const std::string problem = ::testing::TempDir() + "workshop_problem.pddl";
  std::ofstream(grounding_file) << grounding.out;
  const CliRun build = runCli(GRAB_TAMP_BUILD_PROBLEM_CLI, "--binding " + config + "/domains/workshop.yaml --spec " + spec +
                                                               " --graph " + graph + " --grounding " + grounding_file +
                                                               " --name workshop-example --output " + problem);
  ASSERT_EQ(build.exit_code, 0) << build.all();
  const CliRun run = plan(config + "/domains/workshop.pddl " + problem);
  ASSERT_EQ(run.exit_code, 0) << run.all();
  EXPECT_NE(run.out.find("(fasten driver_phillips_2 screw_phillips_4 workpiece_1 workbench)"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("; cost = 9 (unit cost)"), std::string::npos) << run.out;
}

TEST(BuildProblemCli, AnInsufficientGroundingIsBadInput) {
  const std::string not_sufficient = ::testing::TempDir() + "not_sufficient.json";
  std::ofstream(not_sufficient) << R"({"sufficient": false, "grounding": null})";
  const std::string config = GRAB_TAMP_CONFIG_DIR;
  const CliRun run = runCli(GRAB_TAMP_BUILD_PROBLEM_CLI, "--binding " + config + "/domains/kitchen.yaml --spec " + config +
                                                             "/specs/kitchen.yaml --graph " + config +
                                                             "/examples/kitchen_initial.json --grounding " + not_sufficient);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("grounding: expected a map from role instance to object (is the task sufficient?)"), std::string::npos)
      << run.err;
}

}  // namespace
}  // namespace grab_tamp::test
