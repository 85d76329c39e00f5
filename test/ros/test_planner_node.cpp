// rostest: the real astar_planner node behind a real master, called over ROS
// with groundings the core computes from the example graphs.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <grab_tamp/PlanTask.h>

#include <fstream>

#include "conversions.h"
#include "service_call.h"
#include "grab_tamp/core/text.h"
#include "grab_tamp/planning/planner.h"

namespace {

using namespace grab_tamp;

std::string config(const std::string& relative) { return std::string(GRAB_TAMP_CONFIG_DIR) + "/" + relative; }

const core::PredicateRegistry& predicates() {
  static const core::PredicateRegistry registry = core::PredicateRegistry::load(config("predicates.yaml"));
  return registry;
}

// A request for the example graph of a domain with the grounding the core selects.
PlanTask::Request groundedRequest(const std::string& domain, const std::string& graph_file) {
  const core::TaskSpec spec = core::loadTaskSpec(config("specs/" + domain + ".yaml"), predicates());
  const core::ObservedGraph graph = core::loadObservedGraph(config("examples/" + graph_file + ".json"));
  const core::GroundingOutcome outcome = core::groundTask(spec, graph, predicates(),
                                                          core::GroundingSettings::load(config("grounding.yaml")),
                                                          core::VerificationLevel::Binary, false);
  EXPECT_TRUE(outcome.sufficient);
  PlanTask::Request request;
  request.domain = domain;
  request.spec = nodes::toMsg(spec);
  request.graph = nodes::toMsg(graph);
  for (const auto& [instance, object] : outcome.grounding) {
    RoleAssignment assignment;
    assignment.role_instance = instance;
    assignment.object_id = object;
    request.grounding.push_back(assignment);
  }
  return request;
}

std::vector<std::string> lowered(std::vector<std::string> names) {
  for (auto& name : names) name = core::lowerCase(name);
  return names;
}

PlanTask::Response call(PlanTask::Request request) {
  return test::callService<PlanTask>("/astar_planner/plan", std::move(request));
}

TEST(PlannerNode, PlansTheKitchenAndWritesTheProblemItSolved) {
  PlanTask::Request request = groundedRequest("kitchen", "kitchen_after_d1");
  request.output_dir = ::testing::TempDir();
  const PlanTask::Response response = call(request);
  ASSERT_TRUE(response.success) << response.message;
  ASSERT_TRUE(response.solved) << response.reason;
  EXPECT_EQ(response.status, "solved");
  EXPECT_EQ(response.plan.steps.size(), 14U);
  EXPECT_GT(response.expanded, 0U);
  const auto stir = std::find_if(response.plan.steps.begin(), response.plan.steps.end(),
                                 [](const PlanStep& step) { return step.action == "stir"; });
  ASSERT_NE(stir, response.plan.steps.end());
  EXPECT_EQ(stir->args[2], "D1");  // the region's own id, not the PDDL name d1
  // A person can rerun the problem: it parses against the domain and has the same optimum.
  const planning::Domain domain = planning::loadDomain(config("domains/kitchen.pddl"));
  const planning::Problem problem = planning::loadProblem(response.problem_path, domain);
  const planning::PlanOutcome again = planning::solve(domain, problem, planning::PlannerSettings::load(config("planner.yaml")));
  EXPECT_EQ(again.plan.size(), 14U);
}

TEST(PlannerNode, PlansTheOtherTaskDomains) {
  for (const auto& [domain, graph, length] :
       std::vector<std::tuple<std::string, std::string, size_t>>{{"living_room", "living_room", 20},
                                                                 {"workshop", "workshop_after_cabinet", 9}}) {
    const PlanTask::Response response = call(groundedRequest(domain, graph));
    ASSERT_TRUE(response.success) << response.message;
    EXPECT_TRUE(response.solved) << domain << ": " << response.reason;
    EXPECT_EQ(response.plan.steps.size(), length) << domain;
  }
}

// The screw was seen but not placed in any region: a valid grounding, and no plan.
TEST(PlannerNode, AnObjectThatIsNowhereIsAPlanningFailureWithItsReason) {
  PlanTask::Request request = groundedRequest("workshop", "workshop_after_cabinet");
  for (auto& object : request.graph.objects)
    if (object.id == "screw_phillips_4") object.region.clear();
  const PlanTask::Response response = call(request);
  ASSERT_TRUE(response.success) << response.message;
  EXPECT_FALSE(response.solved);
  EXPECT_EQ(response.status, "unsolvable");
  EXPECT_EQ(response.failure_kind, "goal_unreachable");
  EXPECT_NE(response.reason.find("- (fastened screw_phillips_4 workpiece_1): (fasten driver_phillips_2"), std::string::npos)
      << response.reason;
  EXPECT_NE(response.reason.find("Missing: (at screw_phillips_4 "), std::string::npos) << response.reason;
}

// After a step failed in the world: the rest of the task, from where the
// steps done left it, without the failed step.
TEST(PlannerNode, PlansAgainFromTheStepsDoneWithoutTheStepThatFailed) {
  PlanTask::Request request = groundedRequest("kitchen", "kitchen_after_d1");
  const PlanTask::Response first = call(request);
  ASSERT_TRUE(first.success && first.solved) << first.message << first.reason;
  request.done.assign(first.plan.steps.begin(), first.plan.steps.begin() + 2);
  const PlanStep failed = first.plan.steps[2];
  request.excluded.push_back(failed);
  request.output_dir = ::testing::TempDir();
  const PlanTask::Response again = call(request);
  ASSERT_TRUE(again.success) << again.message;
  ASSERT_TRUE(again.solved) << again.reason;
  for (const auto& step : again.plan.steps)
    EXPECT_FALSE(step.action == failed.action && step.args == failed.args) << "the failed step is planned again";
  EXPECT_GE(again.plan.steps.size(), first.plan.steps.size() - 2);
  // The plan goes on from the steps done: the two of them, then it, solve the task from the start.
  const planning::Domain domain = planning::loadDomain(config("domains/kitchen.pddl"));
  const planning::Problem problem = planning::loadProblem(again.problem_path, domain);
  std::vector<PlanStep> steps = request.done;
  steps.insert(steps.end(), again.plan.steps.begin(), again.plan.steps.end());
  std::vector<planning::PlanStep> whole;
  for (const auto& step : steps) whole.push_back(planning::PlanStep{core::lowerCase(step.action), lowered(step.args)});
  const planning::PlanValidation validation = planning::validatePlan(domain, problem, whole);
  EXPECT_TRUE(validation.valid) << validation.message;
  std::ifstream written(again.problem_path);
  const std::string text((std::istreambuf_iterator<char>(written)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("; excluded: (" + failed.action), std::string::npos) << "the problem file says what the plan avoids";
}

TEST(PlannerNode, MalformedRequestsGetAClearMessageAndTheNodeKeepsServing) {
  PlanTask::Request request = groundedRequest("kitchen", "kitchen_after_d1");
  request.domain = "garden";
  PlanTask::Response response = call(request);
  EXPECT_FALSE(response.success);
  EXPECT_NE(response.message.find("garden.yaml"), std::string::npos) << response.message;
  request = groundedRequest("kitchen", "kitchen_after_d1");
  request.grounding[0].object_id = "ghost_cup";
  response = call(request);
  EXPECT_FALSE(response.success);
  EXPECT_NE(response.message.find("object 'ghost_cup' is not in the observed graph"), std::string::npos) << response.message;
  response = call(groundedRequest("workshop", "workshop_after_cabinet"));
  EXPECT_TRUE(response.success && response.solved) << response.message;
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_planner_node");
  return RUN_ALL_TESTS();
}
