// Every search/heuristic pair on classic problems with known optimal plan
// lengths: A* with an admissible heuristic finds an optimal plan, GBFS a
// valid one, and all of them prove the unsolvable problems unsolvable.
#include <gtest/gtest.h>

#include <chrono>

#include "classic_problems.h"
#include "grab_tamp/planning/grounder.h"
#include "planning_support.h"

namespace grab_tamp::test {
namespace {

struct ClassicProblem {
  std::string domain, problem;  // file names in test/planning/pddl, or generated text
  std::string generated;
  int optimal = -1;             // -1: unsolvable
};

std::vector<ClassicProblem> classicProblems() {
  return {{"gripper-domain", "gripper-4", "", 11},
          {"gripper-domain", "gripper-6", gripperProblem(6), 17},
          {"blocksworld-domain", "blocksworld-sussman", "", 6},
          {"blocksworld-domain", "blocksworld-reverse-4", "", 8},
          {"blocksworld-domain", "reverse-5", reverseTowerProblem(5), 10},
          {"logistics-domain", "logistics-2cities", "", 10},
          {"blocksworld-domain", "blocksworld-cycle", "", -1},
          {"logistics-domain", "logistics-no-truck", "", -1}};
}

struct Configuration {
  SearchAlgorithm algorithm;
  std::string heuristic;
  Pruning pruning;
};

std::string configurationName(const ::testing::TestParamInfo<Configuration>& info) {
  return std::string(toString(info.param.algorithm)) + "_" + info.param.heuristic + "_" + toString(info.param.pruning);
}

class EverySearch : public ::testing::TestWithParam<Configuration> {};

TEST_P(EverySearch, SolvesClassicProblemsOptimallyOrProvesThemUnsolvable) {
  const Configuration& configuration = GetParam();
  const bool optimal = configuration.algorithm == SearchAlgorithm::AStar;
  for (const auto& classic : classicProblems()) {
    SCOPED_TRACE(classic.problem);
    const Domain domain = loadDomain(pddlPath(classic.domain));
    const Problem problem = classic.generated.empty() ? loadProblem(pddlPath(classic.problem), domain)
                                                      : parseProblem(classic.generated, classic.problem, domain);
    const PlanOutcome outcome =
        solve(domain, problem, settingsFor(configuration.algorithm, configuration.heuristic, configuration.pruning));
    if (classic.optimal < 0) {
      EXPECT_EQ(outcome.status, SearchStatus::Unsolvable);
      ASSERT_TRUE(outcome.reason.has_value());
      EXPECT_FALSE(outcome.reason->text.empty());
      continue;
    }
    ASSERT_EQ(outcome.status, SearchStatus::Solved);
    EXPECT_TRUE(validatePlan(domain, problem, outcome.plan).valid);
    if (optimal) {
      EXPECT_EQ(static_cast<int>(outcome.plan.size()), classic.optimal);
    } else {
      EXPECT_GE(static_cast<int>(outcome.plan.size()), classic.optimal);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Planner, EverySearch,
    ::testing::Values(Configuration{SearchAlgorithm::AStar, "blind", Pruning::StubbornSets},
                      Configuration{SearchAlgorithm::AStar, "blind", Pruning::None},
                      Configuration{SearchAlgorithm::AStar, "hmax", Pruning::StubbornSets},
                      Configuration{SearchAlgorithm::AStar, "lmcut", Pruning::StubbornSets},
                      Configuration{SearchAlgorithm::AStar, "lmcut", Pruning::None},
                      Configuration{SearchAlgorithm::GreedyBestFirst, "ff", Pruning::StubbornSets},
                      Configuration{SearchAlgorithm::GreedyBestFirst, "ff", Pruning::None},
                      Configuration{SearchAlgorithm::GreedyBestFirst, "blind", Pruning::StubbornSets}),
    configurationName);

// h(s) <= h*(s) for the admissible heuristics in every state along an
// optimal plan, and hmax <= lmcut (LM-cut dominates h_max).
TEST(Heuristics, AdmissibleAlongOptimalPlansAndLmCutDominatesHmax) {
  for (const auto& [domain_file, problem_text] :
       std::vector<std::pair<std::string, std::string>>{{"gripper-domain", gripperProblem(4)},
                                                        {"blocksworld-domain", reverseTowerProblem(4)}}) {
    const Domain domain = loadDomain(pddlPath(domain_file));
    const Problem problem = parseProblem(problem_text, "generated", domain);
    const Task task = groundTask(domain, problem);
    auto hmax = makeHeuristic("hmax", task);
    auto lmcut = makeHeuristic("lmcut", task);
    auto blind = makeHeuristic("blind", task);
    const SearchResult result = runSearch(task, SearchAlgorithm::AStar, *lmcut, {});
    ASSERT_EQ(result.status, SearchStatus::Solved);
    std::vector<Word> state = packState(task.init, task.numFacts());
    std::vector<Word> next(state.size());
    for (size_t step = 0; step <= result.plan.size(); ++step) {
      const int remaining = static_cast<int>(result.plan.size() - step);
      const int h_max = hmax->evaluate(state.data()), h_lmcut = lmcut->evaluate(state.data());
      EXPECT_LE(h_max, h_lmcut) << "step " << step;
      EXPECT_LE(h_lmcut, remaining) << "step " << step;
      EXPECT_LE(blind->evaluate(state.data()), remaining);
      if (step == result.plan.size()) break;
      applyOperator(task.operators[result.plan[step]], state.data(), next.data(), static_cast<int>(state.size()));
      state.swap(next);
    }
  }
}

TEST(Heuristics, LmCutIsExactOnIndependentGoals) {
  const Domain domain = loadDomain(pddlPath("gripper-domain"));
  const Task task = groundTask(domain, loadProblem(pddlPath("gripper-4"), domain));
  const std::vector<Word> init = packState(task.init, task.numFacts());
  EXPECT_EQ(makeHeuristic("lmcut", task)->evaluate(init.data()), 9);  // 4 picks, 4 drops, a move
  EXPECT_EQ(makeHeuristic("hmax", task)->evaluate(init.data()), 2);   // pick or move, then drop
  EXPECT_EQ(makeHeuristic("ff", task)->evaluate(init.data()), 9);
}

TEST(Heuristics, UnknownNameIsRejected) {
  const Domain domain = loadDomain(pddlPath("gripper-domain"));
  const Task task = groundTask(domain, loadProblem(pddlPath("gripper-4"), domain));
  EXPECT_THROW(makeHeuristic("hadd", task), std::invalid_argument);
}

TEST(Search, StopsAtTheExpansionLimit) {
  const Domain domain = loadDomain(pddlPath("gripper-domain"));
  const Problem problem = parseProblem(gripperProblem(10), "gripper-10", domain);
  PlannerSettings settings = settingsFor(SearchAlgorithm::AStar, "blind");
  settings.limits.max_expansions = 50;
  const PlanOutcome outcome = solve(domain, problem, settings);
  EXPECT_EQ(outcome.status, SearchStatus::LimitReached);
  EXPECT_EQ(outcome.stats.expanded, 50U);
  ASSERT_TRUE(outcome.reason.has_value());
  EXPECT_EQ(outcome.reason->kind, PlanningFailureKind::LimitReached);
  EXPECT_NE(outcome.reason->text.find("expansions limit after 50 expansions"), std::string::npos) << outcome.reason->text;
}

TEST(Search, StubbornSetsPruneIndependentSubgoalsWithoutLosingOptimality) {
  const Domain domain = loadDomain(pddlPath("logistics-domain"));
  const Problem problem = loadProblem(pddlPath("logistics-2cities"), domain);
  const PlanOutcome pruned = solve(domain, problem, settingsFor(SearchAlgorithm::AStar, "blind", Pruning::StubbornSets));
  const PlanOutcome full = solve(domain, problem, settingsFor(SearchAlgorithm::AStar, "blind", Pruning::None));
  EXPECT_EQ(pruned.plan.size(), full.plan.size());
  EXPECT_GT(pruned.stats.pruned, 0U);
  EXPECT_LT(pruned.stats.generated, full.stats.generated);
}

TEST(Search, AStarWithAnInadmissibleHeuristicIsRefused) {
  PlannerSettings settings = settingsFor(SearchAlgorithm::AStar, "ff");
  EXPECT_NE(settings.problem().find("ff is not admissible"), std::string::npos);
  const Domain domain = loadDomain(pddlPath("gripper-domain"));
  EXPECT_THROW(solve(domain, loadProblem(pddlPath("gripper-4"), domain), settings), std::invalid_argument);
}

TEST(Grounder, FoldsStaticPredicatesAndKeepsOnlyReachableOperators) {
  const Domain domain = loadDomain(pddlPath("logistics-domain"));
  const Task task = groundTask(domain, loadProblem(pddlPath("logistics-2cities"), domain));
  for (const auto& fact : task.facts) EXPECT_EQ(fact.find("in-city"), std::string::npos) << fact;  // static
  for (const auto& op : task.operators) {
    // Trucks never leave their city, so no drive crosses one.
    const bool crosses = op.name.rfind("(drive truck1", 0) == 0 && op.name.find("2") != std::string::npos;
    EXPECT_FALSE(crosses) << op.name;
  }
  // 2 trucks x 2 x 2 drives + 2 flights + loads and unloads of the one parcel.
  EXPECT_LT(task.operators.size(), 40U);
}

TEST(Grounder, CompilesNegativePreconditionsIntoComplementFacts) {
  const Domain domain = loadDomain(pddlPath("blocksworld-domain"));
  const Task task = groundTask(domain, loadProblem(pddlPath("blocksworld-sussman"), domain));
  const auto complement = std::find(task.facts.begin(), task.facts.end(), "(not (holding a))");
  ASSERT_NE(complement, task.facts.end());
  const FactId fact = static_cast<FactId>(complement - task.facts.begin());
  EXPECT_TRUE(std::count(task.init.begin(), task.init.end(), fact));  // a is not held initially
  const auto pick = std::find_if(task.operators.begin(), task.operators.end(),
                                 [](const Operator& op) { return op.name == "(pick-up a)"; });
  ASSERT_NE(pick, task.operators.end());
  EXPECT_TRUE(std::count(pick->del.begin(), pick->del.end(), fact)) << "picking a up deletes it";
}

// An action of nine parameters over ten objects has 10^9 bindings: the
// time limit ends the grounding, which no search limit would reach.
TEST(Grounder, TheTimeLimitEndsAGroundingThatWouldNotEnd) {
  const Domain domain = parseDomain(R"((define (domain wide) (:requirements :strips :typing) (:types thing)
    (:predicates (marked ?a - thing ?b - thing ?c - thing))
    (:action mark :parameters (?a ?b ?c ?d ?e ?f ?g ?h ?i - thing) :precondition (and) :effect (marked ?a ?b ?c))))",
                                    "wide.pddl");
  const Problem problem = parseProblem(R"((define (problem p) (:domain wide) (:objects t0 t1 t2 t3 t4 t5 t6 t7 t8 t9 - thing)
    (:init) (:goal (marked t0 t1 t2))))",
                                       "p.pddl", domain);
  PlannerSettings settings = settingsFor(SearchAlgorithm::AStar, "lmcut");
  settings.limits.time_limit = 0.5;
  const auto start = std::chrono::steady_clock::now();
  const PlanOutcome outcome = solve(domain, problem, settings);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
  EXPECT_EQ(outcome.status, SearchStatus::LimitReached);
  ASSERT_TRUE(outcome.reason);
  EXPECT_NE(outcome.reason->text.find("time limit reached while grounding"), std::string::npos) << outcome.reason->text;
}

}  // namespace
}  // namespace grab_tamp::test
