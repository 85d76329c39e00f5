// The plan validator re-simulates a plan on the lifted domain and names the
// first step that fails; PlanningFailureReason explains unsolvable problems.
#include <gtest/gtest.h>

#include "classic_problems.h"
#include "planning_support.h"

namespace grab_tamp::test {
namespace {

class Sussman : public ::testing::Test {
 protected:
  Domain domain = loadDomain(pddlPath("blocksworld-domain"));
  Problem problem = loadProblem(pddlPath("blocksworld-sussman"), domain);
};

TEST_F(Sussman, AcceptsTheOptimalPlan) {
  const auto plan = parsePlan(
      "(unstack c a)\n(put-down c)\n(pick-up b)\n(stack b c)\n(pick-up a)\n(stack a b)\n; cost = 6 (unit cost)\n", "plan");
  const PlanValidation validation = validatePlan(domain, problem, plan);
  EXPECT_TRUE(validation.valid) << validation.message;
  EXPECT_EQ(validation.failed_step, -1);
}

TEST_F(Sussman, NamesTheFirstStepWhosePreconditionFails) {
  const auto plan = parsePlan("(pick-up b)\n(pick-up a)\n", "plan");
  const PlanValidation validation = validatePlan(domain, problem, plan);
  EXPECT_FALSE(validation.valid);
  EXPECT_EQ(validation.failed_step, 1);
  EXPECT_EQ(validation.message, "step 2 (pick-up a): its precondition (clear a) does not hold");
}

TEST_F(Sussman, ChecksEveryPreconditionOfAStep) {
  // stack's preconditions are (holding ?x) (clear ?y) (not (= ?x ?y)); picking b up un-clears it.
  EXPECT_EQ(validatePlan(domain, problem, parsePlan("(pick-up b) (stack b b)", "plan")).message,
            "step 2 (stack b b): its precondition (clear b) does not hold");
  EXPECT_EQ(validatePlan(domain, problem, parsePlan("(unstack c a) (put-down c) (unstack a a)", "plan")).message,
            "step 3 (unstack a a): its precondition (on a a) does not hold");
}

TEST(PlanValidation, ChecksNegativeAndEqualityPreconditions) {
  const Domain domain = parseDomain(R"(
    (define (domain door) (:requirements :strips :negative-preconditions :equality)
      (:predicates (locked) (at ?x))
      (:action lock :parameters () :precondition () :effect (locked))
      (:action walk :parameters (?from ?to) :precondition (and (at ?from) (not (locked)) (not (= ?from ?to)))
                    :effect (and (at ?to) (not (at ?from))))))",
                                    "door.pddl");
  const Problem problem = parseProblem("(define (problem p) (:domain door) (:objects hall yard) (:init (at hall)) (:goal (at yard)))",
                                       "p", domain);
  EXPECT_TRUE(validatePlan(domain, problem, parsePlan("(walk hall yard)", "plan")).valid);
  EXPECT_EQ(validatePlan(domain, problem, parsePlan("(walk hall hall)", "plan")).message,
            "step 1 (walk hall hall): its precondition (not (= hall hall)) does not hold");
  EXPECT_EQ(validatePlan(domain, problem, parsePlan("(lock) (walk hall yard)", "plan")).message,
            "step 2 (walk hall yard): its precondition (not (locked)) does not hold");
}

TEST_F(Sussman, ReportsUnknownActionsObjectsArityAndUnreachedGoals) {
  EXPECT_EQ(validatePlan(domain, problem, parsePlan("(fly c)", "plan")).message,
            "step 1 (fly c): there is no action 'fly' in domain blocksworld");
  EXPECT_EQ(validatePlan(domain, problem, parsePlan("(pick-up d)", "plan")).message,
            "step 1 (pick-up d): there is no object 'd'");
  EXPECT_EQ(validatePlan(domain, problem, parsePlan("(stack a)", "plan")).message,
            "step 1 (stack a): action 'stack' takes 2 arguments, not 1");
  EXPECT_EQ(validatePlan(domain, problem, parsePlan("(unstack c a) (put-down c)", "plan")).message,
            "after the last step the goal (on a b), (on b c) does not hold");
}

TEST(PlanFormat, PrintsIpcStepsAndTheCost) {
  EXPECT_EQ(formatPlan({{"pick-up", {"a"}}, {"stack", {"a", "b"}}}), "(pick-up a)\n(stack a b)\n; cost = 2 (unit cost)\n");
  EXPECT_NE(inputErrorOf([] { parsePlan("(pick-up a)\n((nested))", "plan.txt"); }).find("plan.txt:2:1: expected a step"),
            std::string::npos);
}

TEST(PlanningFailure, TracesAnUnreachableGoalToTheMissingFact) {
  const Domain domain = loadDomain(pddlPath("logistics-domain"));
  const Problem problem = loadProblem(pddlPath("logistics-no-truck"), domain);
  const PlanOutcome outcome = solve(domain, problem, settingsFor(SearchAlgorithm::AStar, "lmcut"));
  ASSERT_EQ(outcome.status, SearchStatus::Unsolvable);
  const PlanningFailureReason& reason = *outcome.reason;
  EXPECT_EQ(reason.kind, PlanningFailureKind::GoalUnreachable);
  ASSERT_EQ(reason.unreachable.size(), 1U);
  EXPECT_EQ(reason.unreachable[0].goal, "(at parcel post2)");
  // Only truck1 could unload there, and it cannot drive into city 2.
  EXPECT_EQ(reason.unreachable[0].missing_facts, (std::vector<std::string>{"(in-city post2 city1)"}));
  EXPECT_NE(reason.text.find("1 of 1 goal atoms cannot be reached"), std::string::npos) << reason.text;
  EXPECT_NE(reason.text.find("(unload parcel truck1 post2) would make it true, but needs (at truck1 post2)"), std::string::npos)
      << reason.text;
  EXPECT_EQ(outcome.stats.expanded, 0U);  // decided by the grounder, before any search
}

TEST(PlanningFailure, NamesGoalsThatCannotHoldTogether) {
  const Domain domain = loadDomain(pddlPath("blocksworld-domain"));
  const PlanOutcome outcome =
      solve(domain, loadProblem(pddlPath("blocksworld-cycle"), domain), settingsFor(SearchAlgorithm::AStar, "lmcut"));
  ASSERT_EQ(outcome.status, SearchStatus::Unsolvable);
  EXPECT_EQ(outcome.reason->kind, PlanningFailureKind::GoalsConflict);
  EXPECT_TRUE(outcome.reason->unachievable_alone.empty());
  EXPECT_NE(outcome.reason->text.find("Each goal atom can be reached on its own; they cannot all hold together."),
            std::string::npos)
      << outcome.reason->text;
}

// One battery charges either lamp: each lamp alone works, the pair does not,
// and "both lit" (which needs both) is unreachable even alone.
TEST(PlanningFailure, NamesAGoalThatDeletesMakeUnreachableEvenAlone) {
  const Domain domain = parseDomain(R"(
    (define (domain lamps) (:requirements :strips)
      (:predicates (charged) (lit-a) (lit-b) (both-lit))
      (:action light-a :precondition (charged) :effect (and (lit-a) (not (charged))))
      (:action light-b :precondition (charged) :effect (and (lit-b) (not (charged))))
      (:action admire :precondition (and (lit-a) (lit-b)) :effect (both-lit))))",
                                    "lamps.pddl");
  const Problem problem =
      parseProblem("(define (problem p) (:domain lamps) (:init (charged)) (:goal (and (lit-a) (both-lit))))", "p", domain);
  const PlanOutcome outcome = solve(domain, problem, settingsFor(SearchAlgorithm::AStar, "lmcut"));
  ASSERT_EQ(outcome.status, SearchStatus::Unsolvable);
  EXPECT_EQ(outcome.reason->kind, PlanningFailureKind::GoalsConflict);
  EXPECT_EQ(outcome.reason->unachievable_alone, (std::vector<std::string>{"(both-lit)"}));
}

// Nothing says where the box is: picking needs it somewhere, and the only way
// to put it somewhere is to hold it first.
TEST(PlanningFailure, AnAchieverThatLeadsBackIntoTheChainIsNotFollowed) {
  const Domain domain = parseDomain(R"(
    (define (domain boxes) (:requirements :strips :typing) (:types place box)
      (:predicates (at ?b - box ?p - place) (holding ?b - box) (delivered ?b - box))
      (:action pick :parameters (?b - box ?p - place) :precondition (at ?b ?p) :effect (and (holding ?b) (not (at ?b ?p))))
      (:action put :parameters (?b - box ?p - place) :precondition (holding ?b) :effect (and (at ?b ?p) (not (holding ?b))))
      (:action deliver :parameters (?b - box) :precondition (holding ?b) :effect (delivered ?b))))",
                                    "boxes.pddl");
  const Problem problem =
      parseProblem("(define (problem p) (:domain boxes) (:objects dock - place crate - box) (:init) (:goal (delivered crate)))",
                   "p", domain);
  const PlanOutcome outcome = solve(domain, problem, settingsFor(SearchAlgorithm::AStar, "lmcut"));
  ASSERT_EQ(outcome.status, SearchStatus::Unsolvable);
  EXPECT_EQ(outcome.reason->unreachable[0].missing_facts, (std::vector<std::string>{"(at crate dock)"}));
  EXPECT_NE(outcome.reason->text.find("(at crate dock) is not in the initial state and every action that could make it "
                                      "true depends on it"),
            std::string::npos)
      << outcome.reason->text;
}

// Replanning after a motion failure: from where the done steps left the
// world, without the action that failed.
class GripperReplan : public ::testing::Test {
 protected:
  Domain domain = loadDomain(pddlPath("gripper-domain"));
  Problem problem = parseProblem(gripperProblem(2), "gripper-2.pddl", domain);
  PlannerSettings settings = settingsFor(SearchAlgorithm::AStar, "lmcut");
};

TEST_F(GripperReplan, PlansFromTheStateTheDoneStepsLeave) {
  const Problem after = progressed(domain, problem, parsePlan("(pick ball1 rooma left) (move rooma roomb)", "done"));
  const PlanOutcome outcome = solve(domain, after, settings);
  ASSERT_EQ(outcome.status, SearchStatus::Solved);
  // ball1 is carried to room b already: drop it, fetch ball2 (move, pick, move, drop).
  EXPECT_EQ(outcome.plan.size(), 5u) << formatPlan(outcome.plan);
  EXPECT_TRUE(validatePlan(domain, after, outcome.plan).valid);
}

TEST_F(GripperReplan, ADoneStepThatDoesNotApplyIsNamed) {
  EXPECT_EQ(inputErrorOf([&] { progressed(domain, problem, parsePlan("(move rooma roomb) (pick ball1 rooma left)", "done")); }),
            "gripper-2.pddl: done step 2 (pick ball1 rooma left): its precondition (at-robby rooma) does not hold");
}

TEST_F(GripperReplan, AvoidsAnExcludedActionAtNoMoreCostWhenAnotherWayExists) {
  const auto excluded = parsePlan("(pick ball1 rooma left)", "excluded");
  const PlanOutcome outcome = solve(domain, problem, settings, excluded);
  ASSERT_EQ(outcome.status, SearchStatus::Solved);
  EXPECT_EQ(outcome.plan.size(), 5u) << formatPlan(outcome.plan);  // the right hand takes ball1
  for (const auto& step : outcome.plan) EXPECT_NE(toString(step), "(pick ball1 rooma left)");
}

TEST_F(GripperReplan, ProvesUnsolvableWhenEveryWayIsExcludedAndSaysSo) {
  const auto excluded = parsePlan("(pick ball1 rooma left) (pick ball1 rooma right)", "excluded");
  const PlanOutcome outcome = solve(domain, problem, settings, excluded);
  EXPECT_EQ(outcome.status, SearchStatus::Unsolvable);
  ASSERT_TRUE(outcome.reason);
  EXPECT_EQ(outcome.reason->text.rfind("No plan avoids the actions that failed in the world: (pick ball1 rooma left) "
                                       "(pick ball1 rooma right).\n", 0), 0u)
      << outcome.reason->text;
}

}  // namespace
}  // namespace grab_tamp::test
