// rostest: the real sim_bridge, perception and observed_graph nodes on the
// Kitchen k01 variant (dishes on the counter, utensils in the closed drawer
// D1), before and after D1 is inspected. No test reads the simulator's state.
#include <gtest/gtest.h>
#include <ros/master.h>
#include <ros/ros.h>
#include <ros/topic.h>
#include <visualization_msgs/MarkerArray.h>

#include <grab_tamp/GetGraph.h>
#include <grab_tamp/InspectRegion.h>
#include <grab_tamp/Observe.h>
#include <grab_tamp/ObservedGraph.h>
#include <grab_tamp/UpdateGraph.h>
#include <std_srvs/Empty.h>

#include <algorithm>
#include <set>

#include "service_call.h"

namespace {

using namespace grab_tamp;
using test::callService;

const std::vector<std::string> kVocabulary{"cup", "mug", "bowl", "spoon", "stirrer", "coffee jar", "pitcher", "pot"};

Observe::Response observe(const std::string& region, const std::vector<std::string>& views = {}) {
  Observe::Request request;
  request.vocabulary = kVocabulary;
  request.views = views;
  request.region = region;
  return callService<Observe>("/perception/observe", request);
}

UpdateGraph::Response update(const std::vector<ObjectEvidence>& objects, const std::string& inspected, uint32_t sequence = 0) {
  UpdateGraph::Request request;
  request.objects = objects;
  request.inspected_region = inspected;
  request.sequence = sequence;
  return callService<UpdateGraph>("/observed_graph/update", request);
}

// The nodes the master lists as subscribed to `topic`.
std::set<std::string> subscribersOf(const std::string& topic) {
  XmlRpc::XmlRpcValue args, result, payload;
  args[0] = ros::this_node::getName();
  std::set<std::string> nodes;
  if (!ros::master::execute("getSystemState", args, result, payload, true)) return nodes;
  XmlRpc::XmlRpcValue& subscriptions = payload[1];
  for (int i = 0; i < subscriptions.size(); ++i) {
    if (static_cast<std::string>(subscriptions[i][0]) != topic) continue;
    for (int j = 0; j < subscriptions[i][1].size(); ++j) nodes.insert(static_cast<std::string>(subscriptions[i][1][j]));
  }
  return nodes;
}

size_t countIn(const ObservedGraph& graph, const std::string& region) {
  return std::count_if(graph.objects.begin(), graph.objects.end(), [&](const ObjectEvidence& o) { return o.region == region; });
}

const Region* regionOf(const ObservedGraph& graph, const std::string& id) {
  for (const auto& region : graph.regions)
    if (region.id == id) return &region;
  return nullptr;
}

// The cases run in this order on one world: each builds on the one before.
TEST(PerceptionNodes, TheInitialViewsShowTheCounterAndNothingInTheClosedDrawer) {
  const auto seen = observe("");
  ASSERT_TRUE(seen.success) << seen.message;
  EXPECT_GE(seen.objects.size(), 6u);  // seven dishes and sources on the counter, detector recall 0.97
  const auto cup = std::find_if(seen.objects.begin(), seen.objects.end(), [](const ObjectEvidence& o) { return o.label == "cup"; });
  ASSERT_NE(cup, seen.objects.end());
  EXPECT_TRUE(cup->opening.known);
  EXPECT_NEAR(cup->opening.value, 0.072, 0.008);  // 4 cm radius, 4 mm wall
  EXPECT_NEAR(cup->height.value, 0.10, 0.008);
  EXPECT_GT(cup->views.size(), 1u);
  for (const auto& object : seen.objects) EXPECT_NE(object.label, "spoon") << "a spoon seen through a closed drawer";

  const auto graph = update(seen.objects, "");
  ASSERT_TRUE(graph.success) << graph.message;
  EXPECT_EQ(countIn(graph.graph, "countertop"), seen.objects.size());
  ASSERT_TRUE(regionOf(graph.graph, "D1"));
  EXPECT_FALSE(regionOf(graph.graph, "D1")->inspected);
  EXPECT_TRUE(regionOf(graph.graph, "countertop")->inspected);

  const auto latched = ros::topic::waitForMessage<ObservedGraph>("/observed_graph/graph", ros::Duration(10.0));
  ASSERT_TRUE(latched);
  EXPECT_EQ(latched->objects.size(), graph.graph.objects.size());
  EXPECT_EQ(latched->header.frame_id, "world");
  const auto markers = ros::topic::waitForMessage<visualization_msgs::MarkerArray>("/observed_graph/markers", ros::Duration(10.0));
  ASSERT_TRUE(markers);
  const auto boxes = std::count_if(markers->markers.begin(), markers->markers.end(),
                                   [](const visualization_msgs::Marker& m) { return m.ns == "objects"; });
  EXPECT_EQ(static_cast<size_t>(boxes), graph.graph.objects.size());
}

TEST(PerceptionNodes, InspectingTheDrawerAddsItsUtensilsAndKeepsTheCounter) {
  const auto before = callService<GetGraph>("/observed_graph/get", {}).graph;
  InspectRegion::Request open;
  open.region = "D1";
  const auto opened = callService<InspectRegion>("/sim_bridge/inspect_region", open);
  ASSERT_TRUE(opened.success) << opened.message;
  const auto seen = observe("D1");
  ASSERT_TRUE(seen.success) << seen.message;
  const auto after = update(seen.objects, "D1");
  ASSERT_TRUE(after.success) << after.message;
  EXPECT_TRUE(regionOf(after.graph, "D1")->inspected);
  EXPECT_GE(countIn(after.graph, "D1"), 2u);  // two spoons and a stirrer, 8 mm wide
  EXPECT_EQ(countIn(after.graph, "countertop"), countIn(before, "countertop")) << "counter objects re-seen as new ones";
  for (const auto& object : before.objects) {
    const bool kept = std::any_of(after.graph.objects.begin(), after.graph.objects.end(),
                                  [&](const ObjectEvidence& o) { return o.id == object.id; });
    EXPECT_TRUE(kept) << object.id;
  }
  const auto spoon = std::find_if(after.graph.objects.begin(), after.graph.objects.end(),
                                  [](const ObjectEvidence& o) { return o.label == "spoon"; });
  ASSERT_NE(spoon, after.graph.objects.end());
  EXPECT_GT(spoon->length.value / spoon->width.value, 3.0);
  EXPECT_EQ(after.graph.step, before.step + 1);
}

TEST(PerceptionNodes, AnUpdateCalledAgainWithItsSequenceIsAppliedOnce) {
  const auto seen = observe("");
  ASSERT_TRUE(seen.success) << seen.message;
  const auto first = update(seen.objects, "", 7);
  ASSERT_TRUE(first.success) << first.message;
  const auto again = update(seen.objects, "", 7);  // as after a lost response
  EXPECT_EQ(again.graph.step, first.graph.step);
  EXPECT_EQ(again.graph.objects.size(), first.graph.objects.size());
  EXPECT_EQ(callService<GetGraph>("/observed_graph/get", {}).graph.step, first.graph.step);
  const auto next = update(seen.objects, "", 8);
  EXPECT_EQ(next.graph.step, first.graph.step + 1);
}

// The sim bridge renders a camera only while someone subscribes to it.
TEST(PerceptionNodes, ACameraIsSubscribedToOnlyWhileAnObservationWaitsForIt) {
  for (const char* topic : {"/camera/front/rgb/image_raw", "/camera/front/depth/image_raw", "/camera/head_camera/rgb/image_raw"})
    EXPECT_FALSE(subscribersOf(topic).count("/perception")) << topic << " between observations";
  ASSERT_TRUE(observe("").success);
  EXPECT_FALSE(subscribersOf("/camera/front/rgb/image_raw").count("/perception")) << "after an observation";
}

TEST(PerceptionNodes, BadRequestsAreErrorsInTheResponse) {
  const auto unknown_view = observe("", {"ceiling"});
  EXPECT_FALSE(unknown_view.success);
  EXPECT_NE(unknown_view.message.find("unknown view 'ceiling'"), std::string::npos) << unknown_view.message;
  const auto unknown_region = update({}, "attic");
  EXPECT_FALSE(unknown_region.success);
  EXPECT_NE(unknown_region.message.find("unknown region 'attic'"), std::string::npos) << unknown_region.message;
  ObjectEvidence bad;
  bad.id = "x";
  bad.label = "cup";
  bad.score = 3.0f;
  bad.pose.orientation.w = 1;
  const auto bad_score = update({bad}, "");
  EXPECT_FALSE(bad_score.success);
  EXPECT_NE(bad_score.message.find("score: must lie in [0, 1]"), std::string::npos) << bad_score.message;
}

TEST(PerceptionNodes, ClearEmptiesTheGraphButKeepsTheRegions) {
  callService<std_srvs::Empty>("/observed_graph/clear", {});
  const auto graph = callService<GetGraph>("/observed_graph/get", {}).graph;
  EXPECT_TRUE(graph.objects.empty());
  EXPECT_FALSE(graph.regions.empty());
  EXPECT_FALSE(regionOf(graph, "D1")->inspected);
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_perception_nodes");
  ros::AsyncSpinner spinner(1);
  spinner.start();
  return RUN_ALL_TESTS();
}
