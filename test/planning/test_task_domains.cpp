// The three task domains of Table I on problems that BuildSymbolicProblem
// makes from real groundings of the example graphs.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <set>

#include "core/test_support.h"
#include "grab_tamp/planning/problem_builder.h"
#include "planning_support.h"

namespace grab_tamp::test {
namespace {

std::string configPath(const std::string& relative) { return std::string(GRAB_TAMP_CONFIG_DIR) + "/" + relative; }

struct TaskDomain {
  std::string name, graph;
  size_t optimal;  // plan length for the example graph
};

// One grounded task domain: spec, graph, binding and domain, loaded once.
struct GroundedTask {
  explicit GroundedTask(const TaskDomain& task)
      : spec(loadTaskSpec(configPath("specs/" + task.name + ".yaml"), configuredPredicates())),
        graph(loadObservedGraph(configPath("examples/" + task.graph + ".json"))),
        binding(DomainBinding::load(configPath("domains/" + task.name + ".yaml"))),
        domain(loadDomain(binding.domain_path)) {}

  SymbolicProblem build(const Grounding& grounding) const {
    return buildSymbolicProblem(domain, binding, graph, spec, grounding, "test-problem");
  }

  TaskSpec spec;
  ObservedGraph graph;
  DomainBinding binding;
  Domain domain;
};

class EveryTaskDomain : public ::testing::TestWithParam<TaskDomain> {};

TEST_P(EveryTaskDomain, EveryGroundingGivesAnOptimalValidPlan) {
  const GroundedTask task(GetParam());
  const GroundingOutcome grounding = ground(task.spec, task.graph);
  ASSERT_TRUE(grounding.sufficient);
  ASSERT_FALSE(grounding.all_groundings.empty());
  const size_t tried = std::min<size_t>(grounding.all_groundings.size(), 4);
  for (size_t i = 0; i < tried; ++i) {
    const SymbolicProblem problem = task.build(grounding.all_groundings[i]);
    const PlanOutcome outcome = solve(task.domain, problem.problem, settingsFor(SearchAlgorithm::AStar, "lmcut"));
    ASSERT_EQ(outcome.status, SearchStatus::Solved) << problem.text << (outcome.reason ? outcome.reason->text : "");
    EXPECT_EQ(outcome.plan.size(), GetParam().optimal) << formatPlan(outcome.plan);
    EXPECT_TRUE(validatePlan(task.domain, problem.problem, outcome.plan).valid);
  }
}

TEST_P(EveryTaskDomain, SatisficingSearchAlsoSolvesIt) {
  const GroundedTask task(GetParam());
  const SymbolicProblem problem = task.build(ground(task.spec, task.graph).grounding);
  const PlanOutcome outcome = solve(task.domain, problem.problem, settingsFor(SearchAlgorithm::GreedyBestFirst, "ff"));
  ASSERT_EQ(outcome.status, SearchStatus::Solved);
  EXPECT_GE(outcome.plan.size(), GetParam().optimal);
}

TEST_P(EveryTaskDomain, TheProblemTextRecordsPhiAndParsesOnItsOwn) {
  const GroundedTask task(GetParam());
  const GroundingOutcome grounding = ground(task.spec, task.graph);
  const SymbolicProblem problem = task.build(grounding.grounding);
  for (const auto& [instance, object] : grounding.grounding)
    EXPECT_NE(problem.text.find(";   " + instance + " -> " + object + "\n"), std::string::npos) << instance;
  const std::string path = ::testing::TempDir() + GetParam().name + "-problem.pddl";
  std::ofstream(path) << problem.text;
  const Problem reread = loadProblem(path, task.domain);
  EXPECT_EQ(reread.goal.size(), problem.problem.goal.size());
  EXPECT_EQ(reread.init.size(), problem.problem.init.size());
}

INSTANTIATE_TEST_SUITE_P(TableOne, EveryTaskDomain,
                         ::testing::Values(TaskDomain{"kitchen", "kitchen_after_d1", 14},
                                           TaskDomain{"living_room", "living_room", 20},
                                           TaskDomain{"workshop", "workshop_after_cabinet", 9}),
                         [](const auto& info) { return info.param.name; });

class Kitchen : public ::testing::Test {
 protected:
  GroundedTask task{TaskDomain{"kitchen", "kitchen_after_d1", 14}};
  Grounding phi = ground(task.spec, task.graph).grounding;
};

TEST_F(Kitchen, ObservedStateAndVerifiedRelationsBecomeFacts) {
  const SymbolicProblem problem = task.build(phi);
  for (const char* fact : {"(at stirrer_1 d1)", "(open d1)", "(openable d2)", "(insertable_in stirrer_1 cup_2)",
                           "(reaches_bottom spoon_narrow bowl_small)", "(provides pitcher_1 water)", "(served cup_1 person_1)"})
    EXPECT_NE(problem.text.find(fact), std::string::npos) << fact;
  EXPECT_EQ(problem.text.find("(open d2)"), std::string::npos);  // not inspected: closed
}

TEST_F(Kitchen, ARegionClosedAgainAfterItsInspectionIsNotOpen) {
  task.graph.markClosed("D1");
  const SymbolicProblem problem = task.build(phi);
  EXPECT_EQ(problem.text.find("(open d1)"), std::string::npos);
  EXPECT_NE(problem.text.find("(at stirrer_1 d1)"), std::string::npos);  // what it holds is still known
}

TEST_F(Kitchen, PlansNameRegionsByTheirOriginalIds) {
  const SymbolicProblem problem = task.build(phi);
  const PlanOutcome outcome = solve(task.domain, problem.problem, settingsFor(SearchAlgorithm::AStar, "lmcut"));
  const auto plan = withOriginalNames(outcome.plan, problem);
  const auto stir = std::find_if(plan.begin(), plan.end(), [](const PlanStep& step) { return step.action == "stir"; });
  ASSERT_NE(stir, plan.end());
  EXPECT_EQ(stir->args[2], "D1");
}

// A utensil standing in a dish is in the way of a source tilted over it and
// of a stirrer: it goes in after the dish's last pour and stir.
TEST_F(Kitchen, NothingIsPouredOrStirredIntoADishOnceItsUtensilIsIn) {
  const SymbolicProblem problem = task.build(phi);
  const PlanOutcome outcome = solve(task.domain, problem.problem, settingsFor(SearchAlgorithm::AStar, "lmcut"));
  ASSERT_EQ(outcome.status, SearchStatus::Solved);
  const auto plan = withOriginalNames(outcome.plan, problem);
  std::set<std::string> with_utensil;
  for (const PlanStep& step : plan) {
    if (step.action == "insert-utensil") with_utensil.insert(step.args[1]);
    if (step.action == "pour" || step.action == "stir") {
      const std::string& dish = step.args[step.action == "pour" ? 2 : 1];
      EXPECT_FALSE(with_utensil.count(dish)) << toString(step) << " after a utensil went into " << dish << "\n"
                                             << formatPlan(outcome.plan);
    }
  }
  EXPECT_EQ(with_utensil.size(), 2U) << formatPlan(outcome.plan);

  // The plan's own insertion moved before its dish's first pour does not apply.
  const auto pour = std::find_if(outcome.plan.begin(), outcome.plan.end(), [&](const PlanStep& step) {
    return step.action == "pour" && std::any_of(outcome.plan.begin(), outcome.plan.end(), [&](const PlanStep& other) {
             return other.action == "insert-utensil" && other.args[1] == step.args[2];
           });
  });
  ASSERT_NE(pour, outcome.plan.end());
  const auto insert = std::find_if(outcome.plan.begin(), outcome.plan.end(), [&](const PlanStep& step) {
    return step.action == "insert-utensil" && step.args[1] == pour->args[2];
  });
  const PlanStep early{"insert-utensil", {insert->args[0], pour->args[2], insert->args[2], pour->args[4]}};
  const PlanValidation validation = validatePlan(task.domain, problem.problem, {early, *pour});
  EXPECT_EQ(validation.failed_step, 1) << validation.message;
}

TEST_F(Kitchen, AnObjectInAClosedRegionIsReachedByOpeningIt) {
  Json document = graphToJson(task.graph);
  for (auto& object : document.at("objects"))
    if (object.at("id") == "coffee_jar_1") object["region"] = "C1";  // C1 is closed: not inspected
  const ObservedGraph graph = graphFromJson(document, "moved jar");
  const SymbolicProblem problem = buildSymbolicProblem(task.domain, task.binding, graph, task.spec, phi, "closed-c1");
  const PlanOutcome outcome = solve(task.domain, problem.problem, settingsFor(SearchAlgorithm::AStar, "lmcut"));
  ASSERT_EQ(outcome.status, SearchStatus::Solved);
  EXPECT_EQ(outcome.plan.size(), 15U);
  EXPECT_EQ(toString(outcome.plan.front()), "(open-region c1)");
}

TEST_F(Kitchen, ADishInACabinetIsTakenOutToTheWorktopBeforeAnythingIsPouredIntoIt) {
  const auto cup = std::find_if(phi.begin(), phi.end(), [](const auto& pair) { return pair.first == "coffee_cup#1"; });
  ASSERT_NE(cup, phi.end());
  Json document = graphToJson(task.graph);
  for (auto& object : document.at("objects"))
    if (object.at("id") == cup->second) object["region"] = "C1";
  const ObservedGraph graph = graphFromJson(document, "cup in c1");
  const SymbolicProblem problem = buildSymbolicProblem(task.domain, task.binding, graph, task.spec, phi, "cup-in-c1");
  const PlanOutcome outcome = solve(task.domain, problem.problem, settingsFor(SearchAlgorithm::AStar, "lmcut"));
  ASSERT_EQ(outcome.status, SearchStatus::Solved);
  const auto plan = withOriginalNames(outcome.plan, problem);
  const auto isStep = [&](const std::string& action) {
    return [&, action](const PlanStep& step) { return step.action == action && step.args[action == "pour" ? 2 : 0] == cup->second; };
  };
  const auto take_out = std::find_if(plan.begin(), plan.end(), isStep("take-out"));
  const auto first_pour = std::find_if(plan.begin(), plan.end(), isStep("pour"));
  ASSERT_NE(take_out, plan.end()) << formatPlan(outcome.plan);
  ASSERT_NE(first_pour, plan.end());
  EXPECT_LT(take_out - plan.begin(), first_pour - plan.begin());
  EXPECT_EQ(take_out->args[1], "C1");
  EXPECT_EQ(take_out->args[2], "countertop");
  EXPECT_EQ(outcome.plan.size(), 16U) << "open C1, take the cup out, then the 14 steps";
}

TEST_F(Kitchen, AGoalNoObjectCanProvideIsAPlanningFailureWithItsReason) {
  TaskSpec spec = task.spec;
  spec.constants.push_back("milk");
  spec.goals.push_back({"contains", {"coffee_cup#1", "milk"}});
  DomainBinding binding = task.binding;
  binding.constants.emplace_back("milk", "substance");
  const SymbolicProblem problem = buildSymbolicProblem(task.domain, binding, task.graph, spec, phi, "with-milk");
  const PlanOutcome outcome = solve(task.domain, problem.problem, settingsFor(SearchAlgorithm::AStar, "lmcut"));
  ASSERT_EQ(outcome.status, SearchStatus::Unsolvable);
  const PlanningFailureReason& reason = *outcome.reason;
  EXPECT_EQ(reason.kind, PlanningFailureKind::GoalUnreachable);
  ASSERT_EQ(reason.unreachable.size(), 1U);
  EXPECT_EQ(reason.unreachable[0].goal, "(contains cup_1 milk)");
  ASSERT_EQ(reason.unreachable[0].missing_facts.size(), 1U);
  EXPECT_NE(reason.unreachable[0].missing_facts[0].find(" milk)"), std::string::npos);
  EXPECT_NE(reason.text.find("is not in the initial state and no action makes it true"), std::string::npos) << reason.text;
}

TEST_F(Kitchen, BindingAndGroundingProblemsNameTheirField) {
  DomainBinding binding = task.binding;
  binding.object_types.erase("pot");
  binding.object_types["cup"] = "mug";
  const std::string errors = inputErrorOf([&] { buildSymbolicProblem(task.domain, binding, task.graph, task.spec, phi, "p"); });
  EXPECT_NE(errors.find("kitchen.yaml: object_types.cup: type 'mug' is not declared in"), std::string::npos) << errors;

  binding = task.binding;
  binding.object_types.erase("pot");
  Grounding missing = phi;
  missing.emplace_back("extra", "no_such_object");
  const std::string grounding_errors =
      inputErrorOf([&] { buildSymbolicProblem(task.domain, binding, task.graph, task.spec, missing, "p"); });
  EXPECT_NE(grounding_errors.find("grounding.soup_source: label 'pot' of soup_pot_1 has no type in object_types"),
            std::string::npos)
      << grounding_errors;
  EXPECT_NE(grounding_errors.find("grounding.extra: object 'no_such_object' is not in the observed graph"), std::string::npos)
      << grounding_errors;
}

// A cup was seen on the coffee table, an object of phi*, in no region: it
// is located there, and the plan picks it from there.
TEST(LivingRoom, ACupSeenOnAnotherObjectIsLocatedOnIt) {
  GroundedTask task{TaskDomain{"living_room", "living_room", 20}};
  Json document = core::graphToJson(task.graph);
  for (auto& object : document["objects"])
    if (object["id"] == "cup_1") object["region"] = "";
  for (auto& region : document["regions"]) {
    auto& contains = region["contains"];
    contains.erase(std::remove(contains.begin(), contains.end(), "cup_1"), contains.end());
  }
  document["relations"].push_back({{"predicate", core::kStandsOnRelation}, {"subject", "cup_1"}, {"object", "coffee_table"}});
  task.graph = core::graphFromJson(document, "remote_on_the_coffee_table");
  const SymbolicProblem problem = task.build(ground(task.spec, task.graph).grounding);
  EXPECT_NE(problem.text.find("(on cup_1 coffee_table)"), std::string::npos) << problem.text;
  EXPECT_EQ(problem.text.find("(on cup_1 sideboard)"), std::string::npos);
  const PlanOutcome outcome = solve(task.domain, problem.problem, settingsFor(SearchAlgorithm::AStar, "lmcut"));
  ASSERT_EQ(outcome.status, SearchStatus::Solved) << problem.text;
  EXPECT_NE(formatPlan(outcome.plan).find("(pick cup_1 coffee_table)"), std::string::npos) << formatPlan(outcome.plan);
}

TEST(DomainBinding, LoadErrorsNameTheFileAndField) {
  const std::string path = ::testing::TempDir() + "broken_binding.yaml";
  std::ofstream(path) << "domain: kitchen.pddl\nobject_types: [cup]\nregion_types: {}\nlocation_predicate: at\n"
                         "openable_kinds: [drawer]\ncolour: red\n";
  const std::string errors = inputErrorOf([&] { DomainBinding::load(path); });
  EXPECT_NE(errors.find(path + ": object_types: must be a map, not array"), std::string::npos) << errors;
  EXPECT_NE(errors.find(path + ": openable_kinds: needs open_predicate and openable_predicate"), std::string::npos) << errors;
  EXPECT_NE(errors.find("colour"), std::string::npos) << errors;
}

}  // namespace
}  // namespace grab_tamp::test
