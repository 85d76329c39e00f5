// rostest: the real motion_executor on the real sim_bridge, with the objects
// perception put into the observed graph. Serving a cup at the table runs to the end with
// per-step feedback, after a look at the cup with the head camera; a goal is
// preempted mid-motion, and a plan naming an object nobody saw fails at its
// step with the reason.
#include <actionlib/client/simple_action_client.h>
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <grab_tamp/ExecutePlanAction.h>
#include <grab_tamp/Observe.h>
#include <grab_tamp/UpdateGraph.h>

#include "service_call.h"

namespace {

using namespace grab_tamp;
using test::callService;
using Client = actionlib::SimpleActionClient<ExecutePlanAction>;

const std::vector<std::string> kVocabulary{"cup", "mug", "bowl", "spoon", "stirrer", "coffee jar", "pitcher", "pot"};

PlanStep step(const std::string& action, const std::vector<std::string>& args) {
  PlanStep s;
  s.action = action;
  s.args = args;
  return s;
}

class MotionExecutorNode : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    Observe::Request observe;
    observe.vocabulary = kVocabulary;
    UpdateGraph::Request update;
    update.objects = callService<Observe>("/perception/observe", observe).objects;
    ASSERT_TRUE(callService<UpdateGraph>("/observed_graph/update", update).success);
  }

  MotionExecutorNode() : client("/motion_executor/execute_plan", true) {
    EXPECT_TRUE(client.waitForServer(ros::Duration(30.0))) << "the motion executor did not come up";
  }

  // Sends the plan; collects its feedback.
  void send(const std::vector<PlanStep>& steps) {
    ExecutePlanGoal goal;
    goal.plan.steps = steps;
    goal.vocabulary = kVocabulary;
    client.sendGoal(goal, Client::SimpleDoneCallback(), Client::SimpleActiveCallback(),
                    [this](const ExecutePlanFeedbackConstPtr& feedback) { phases.push_back(feedback->phase); });
  }

  Client client;
  std::vector<std::string> phases;
};

TEST_F(MotionExecutorNode, ServesTheCupAtItsPlaceWithFeedbackOnEveryPhase) {
  send({step("serve", {"cup_1", "person_1", "countertop", "place_1"})});
  ASSERT_TRUE(client.waitForResult(ros::Duration(240.0))) << "the serve did not finish";
  const auto result = client.getResult();
  EXPECT_EQ(client.getState(), actionlib::SimpleClientGoalState::SUCCEEDED) << result->reason;
  EXPECT_TRUE(result->success);
  EXPECT_EQ(result->failed_step, -1);
  for (const char* phase : {"approach", "grasp", "lift", "transport", "lower", "release", "retreat"})
    EXPECT_NE(std::find(phases.begin(), phases.end(), phase), phases.end()) << "no feedback for " << phase;
  ASSERT_EQ(result->looks.size(), 1u) << "one look, before the grasp of the cup";
  EXPECT_EQ(result->looks[0].rfind("step 1: cup_1: seen again, ", 0), 0u) << result->looks[0];
}

TEST_F(MotionExecutorNode, APreemptedPlanStopsMidMotion) {
  send({step("serve", {"bowl_1", "person_1", "countertop", "place_1"})});
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(60.0);
  while (phases.empty() && ros::WallTime::now() < deadline) ros::WallDuration(0.05).sleep();
  ASSERT_FALSE(phases.empty()) << "no feedback before the deadline";
  client.cancelGoal();
  ASSERT_TRUE(client.waitForResult(ros::Duration(20.0))) << "the preempted goal did not end";
  EXPECT_EQ(client.getState(), actionlib::SimpleClientGoalState::PREEMPTED);
  EXPECT_NE(client.getResult()->reason.find("preempted"), std::string::npos) << client.getResult()->reason;
}

TEST_F(MotionExecutorNode, AnObjectNobodySawFailsItsStepWithTheReason) {
  send({step("serve", {"cup_9", "person_1", "countertop", "place_1"})});
  ASSERT_TRUE(client.waitForResult(ros::Duration(60.0)));
  const auto result = client.getResult();
  EXPECT_EQ(client.getState(), actionlib::SimpleClientGoalState::ABORTED);
  EXPECT_FALSE(result->success);
  EXPECT_EQ(result->failed_step, 0);
  EXPECT_NE(result->reason.find("precondition not met in the world: serve: object cup_9 is not in the belief"), std::string::npos)
      << result->reason;
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_motion_executor_node");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
