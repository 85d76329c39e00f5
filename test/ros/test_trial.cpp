// rostest: whole trials through launch/trial.launch, every node real. The
// coordinator's latched ~result and its trial.json are what a user reads.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <grab_tamp/TrialResult.h>
#include <grab_tamp/TrialState.h>

#include <chrono>
#include <csignal>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <set>

#include "node_pid.h"

namespace {

using Json = nlohmann::json;

struct Trial {
  grab_tamp::TrialResult result;
  Json record;
  std::set<std::string> states;
};

// Waits for the trial's outcome; the states seen on ~state on the way, each
// also handed to `on_state`.
Trial awaitTrial(const std::string& output_dir, std::function<void(const grab_tamp::TrialState&)> on_state = {},
                 double wait_seconds = 500.0) {
  ros::NodeHandle nh;
  Trial trial;
  const auto subscriber = nh.subscribe<grab_tamp::TrialState>(
      "/coordinator/state", 100, [&](const grab_tamp::TrialStateConstPtr& state) {
        trial.states.insert(state->state);
        if (on_state) on_state(*state);
      });
  const auto result = ros::topic::waitForMessage<grab_tamp::TrialResult>("/coordinator/result", ros::Duration(wait_seconds));
  EXPECT_TRUE(result) << "the trial ended without a result";
  if (!result) return trial;
  trial.result = *result;
  trial.record = Json::parse(result->result_json);
  std::ifstream file(output_dir + "/trial.json");
  EXPECT_TRUE(file.good()) << "no trial.json in " << output_dir;
  if (file.good()) {
    EXPECT_EQ(Json::parse(file), trial.record);
  }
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

TEST(Trial, AGoalNoObjectCanMeetIsAPlanningFailureWithItsReason) {
  // The spec asks for milk in each coffee, and no role for a milk source.
  const Trial trial = awaitTrial("/tmp/grab_tamp_test_trial_planning_failure");
  EXPECT_EQ(trial.result.outcome, "PLANNING_FAILURE") << trial.result.reason;
  EXPECT_NE(trial.result.reason.find("goal_unreachable"), std::string::npos) << trial.result.reason;
  EXPECT_NE(trial.result.reason.find("milk"), std::string::npos) << trial.result.reason;
  EXPECT_NE(trial.result.reason.find("Missing: (provides "), std::string::npos) << trial.result.reason;
  EXPECT_GE(trial.record["phi_star"].size(), 9u) << "every role grounds: " << trial.record["phi_star"].dump();
  EXPECT_TRUE(trial.record["plan"].empty());
  EXPECT_TRUE(trial.states.count("PLAN"));
  EXPECT_FALSE(trial.states.count("EXECUTE"));
}

TEST(Trial, ALivingRoomTrialSetsEachPersonsTableAndItsSeatsGroundWithoutARim) {
  // Lockstep makes this trial the one that once failed: seat_1 measured a vessel 1.57 m wide, in no region.
  const Trial trial = awaitTrial("/tmp/grab_tamp_test_trial_seats", {}, 900.0);
  EXPECT_EQ(trial.result.outcome, "SUCCESS") << trial.result.reason;
  int seats = 0;
  for (const auto& object : trial.record["observed_graph"]["objects"]) {
    if (object["label"] != "seat") continue;
    ++seats;
    EXPECT_FALSE(object.contains("cavity")) << object.dump();
    EXPECT_FALSE(object["region"].get<std::string>().empty()) << object.dump();
  }
  EXPECT_GE(seats, 2);
  // Navigation to the tables the grounding chose, perceived objects and not regions of the map.
  bool to_a_table = false;
  for (const auto& step : trial.record["plan"]) to_a_table |= step.get<std::string>().find("(navigate sideboard side_table") == 0;
  EXPECT_TRUE(to_a_table) << trial.record["plan"].dump();
  // E2E: each person's cup and plate, and the remote between them, as the simulator's evaluator finds them.
  ASSERT_EQ(trial.record["goals_in_simulator"].size(), 5u) << trial.record["goals_in_simulator"].dump();
  for (const auto& goal : trial.record["goals_in_simulator"]) EXPECT_TRUE(goal["holds"].get<bool>()) << goal.dump();
}

// The pid a node reports over its XML-RPC API, or -1.
TEST(Trial, APerceptionNodeKilledMidTrialEndsItAsErrorWithinItsTimeout) {
  // Killed (SIGKILL, as a crash) once the first grounding asked for more regions.
  const double call_timeout = 10.0;  // trial_perception_killed.test
  std::chrono::steady_clock::time_point killed_at;
  bool killed = false;
  const Trial trial = awaitTrial("/tmp/grab_tamp_test_trial_perception_killed", [&](const grab_tamp::TrialState& state) {
    if (killed || state.state != "VERIFY_AND_GROUND") return;
    const int pid = grab_tamp::nodes::pidOf("/perception");
    ASSERT_GT(pid, 0) << "no pid for /perception";
    ASSERT_EQ(::kill(pid, SIGKILL), 0);
    killed_at = std::chrono::steady_clock::now();
    killed = true;
  });
  ASSERT_TRUE(killed);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - killed_at).count();
  EXPECT_EQ(trial.result.outcome, "ERROR") << trial.result.reason;
  EXPECT_EQ(trial.result.reason.rfind("perception is gone", 0), 0u) << "the reason names another node: " << trial.result.reason;
  EXPECT_LT(seconds, 2 * call_timeout + 10) << "the trial outlived its timeouts";
  EXPECT_FALSE(trial.record["regions_inspected"].empty()) << "the kill came before the first inspection";
  // Named as gone, with what it last said, however the failed call reads.
  ASSERT_EQ(trial.record["nodes_gone"].size(), 1u) << trial.record["nodes_gone"].dump();
  EXPECT_EQ(trial.record["nodes_gone"][0]["node"], "perception");
  const std::string last_log = trial.record["nodes_gone"][0]["last_log"];
  EXPECT_EQ(last_log.rfind("perception: ", 0), 0u) << last_log;
  EXPECT_EQ(trial.result.reason.rfind("perception is gone (it last logged: " + last_log + "); the trial stopped at: perception: ", 0), 0u)
      << trial.result.reason;
}

TEST(Trial, ASimBridgeThatCannotStartIsNamedNotThePerceptionThatWaitedOnIt) {
  const Trial trial = awaitTrial("/tmp/grab_tamp_test_trial_startup_death");
  EXPECT_EQ(trial.result.outcome, "ERROR") << trial.result.reason;
  EXPECT_EQ(trial.result.reason.rfind("sim_bridge is gone", 0), 0u) << trial.result.reason;
  std::set<std::string> gone;
  for (const auto& node : trial.record["nodes_gone"]) gone.insert(node["node"].get<std::string>());
  EXPECT_TRUE(gone.count("sim_bridge")) << trial.record["nodes_gone"].dump();
  EXPECT_FALSE(gone.count("perception")) << "perception waited for images, and lives";
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_trial");
  ros::AsyncSpinner spinner(1);
  spinner.start();
  return RUN_ALL_TESTS();
}
