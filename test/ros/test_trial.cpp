// rostest: whole trials through launch/trial.launch, every node real. The
// coordinator's latched ~result and its trial.json are what a user reads.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <grab_tamp/TrialResult.h>
#include <grab_tamp/TrialState.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

namespace {

using Json = nlohmann::json;

struct Trial {
  grab_tamp::TrialResult result;
  Json record;
  std::set<std::string> states;
};

// Waits for the trial's outcome; the states seen on ~state on the way.
Trial awaitTrial(const std::string& output_dir) {
  ros::NodeHandle nh;
  Trial trial;
  const auto subscriber = nh.subscribe<grab_tamp::TrialState>(
      "/coordinator/state", 100, [&](const grab_tamp::TrialStateConstPtr& state) { trial.states.insert(state->state); });
  const auto result = ros::topic::waitForMessage<grab_tamp::TrialResult>("/coordinator/result", ros::Duration(500.0));
  EXPECT_TRUE(result) << "the trial ended without a result";
  if (!result) return trial;
  trial.result = *result;
  trial.record = Json::parse(result->result_json);
  std::ifstream file(output_dir + "/trial.json");
  EXPECT_TRUE(file.good()) << "no trial.json in " << output_dir;
  if (file.good()) EXPECT_EQ(Json::parse(file), trial.record);
  return trial;
}

TEST(Trial, AKitchenWithOneCupIsAGroundingFailureNamingTheRole) {
  const Trial trial = awaitTrial("/tmp/grab_tamp_test_trial_infeasible");
  EXPECT_EQ(trial.result.outcome, "GROUNDING_FAILURE") << trial.result.reason;
  EXPECT_NE(trial.result.reason.find("coffee_cup"), std::string::npos) << trial.result.reason;
  // Every region was inspected before it gave up, and nothing was planned.
  EXPECT_EQ(trial.record["regions_inspected"].size(), 5u) << trial.record["regions_inspected"].dump();
  EXPECT_TRUE(trial.record["plan"].empty());
  EXPECT_TRUE(trial.states.count("INSPECT_NEXT_REGION"));
}

TEST(Trial, AFeasibleKitchenIsGroundedPlannedAndExecuted) {
  const Trial trial = awaitTrial("/tmp/grab_tamp_test_trial_feasible");
  // Grounding and planning succeed; execution runs (and may fail at a step, with its reason).
  EXPECT_TRUE(trial.result.outcome == "SUCCESS" || trial.result.outcome == "EXECUTION_FAILURE")
      << trial.result.outcome << ": " << trial.result.reason;
  EXPECT_EQ(trial.record["plan"].size(), 14u) << trial.record["plan"].dump();
  EXPECT_GE(trial.record["phi_star"].size(), 9u);
  const auto inspected = trial.record["regions_inspected"].get<std::vector<std::string>>();
  EXPECT_NE(std::find(inspected.begin(), inspected.end(), "D1"), inspected.end()) << "the utensils are in D1";
  EXPECT_TRUE(trial.record.contains("goals_in_simulator"));
  for (const char* stage : {"PROPOSE_SPEC", "OBSERVE", "VERIFY_AND_GROUND", "PLAN", "EXECUTE"}) {
    EXPECT_TRUE(trial.states.count(stage)) << "no transition " << stage;
    EXPECT_TRUE(trial.record["stage_seconds"].contains(stage)) << stage;
  }
  if (trial.result.outcome == "EXECUTION_FAILURE")
    EXPECT_NE(trial.result.reason.find("step "), std::string::npos) << "the failure names no step: " << trial.result.reason;
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_trial");
  ros::AsyncSpinner spinner(1);
  spinner.start();
  return RUN_ALL_TESTS();
}
