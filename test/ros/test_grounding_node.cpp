// rostest: the real grounding node behind a real master, called over ROS.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <grab_tamp/Ground.h>

#include "conversions.h"
#include "service_call.h"

namespace {

using namespace grab_tamp;

const core::PredicateRegistry& predicates() {
  static const core::PredicateRegistry registry =
      core::PredicateRegistry::load(std::string(GRAB_TAMP_CONFIG_DIR) + "/predicates.yaml");
  return registry;
}

Ground::Request kitchenRequest(const std::string& graph_file) {
  Ground::Request request;
  request.spec = nodes::toMsg(core::loadTaskSpec(std::string(GRAB_TAMP_CONFIG_DIR) + "/specs/kitchen.yaml", predicates()));
  request.graph = nodes::toMsg(core::loadObservedGraph(std::string(GRAB_TAMP_CONFIG_DIR) + "/examples/" + graph_file));
  return request;
}

Ground::Response call(Ground::Request request) {
  return test::callService<Ground>("/grounding/ground", std::move(request));
}

std::string assigned(const GroundingResult& result, const std::string& instance) {
  for (const auto& assignment : result.grounding) {
    if (assignment.role_instance == instance) return assignment.object_id;
  }
  return "";
}

TEST(GroundingNode, KitchenAfterDrawerIsSufficient) {
  const Ground::Response response = call(kitchenRequest("kitchen_after_d1.json"));
  ASSERT_TRUE(response.success) << response.message;
  EXPECT_TRUE(response.result.sufficient);
  EXPECT_EQ(response.result.level, "binary");
  EXPECT_EQ(assigned(response.result, "stirrer"), "stirrer_1");
  EXPECT_EQ(assigned(response.result, "eating_utensil#2"), "spoon_serving");
  EXPECT_GT(response.result.binary_checks, 0U);
}

TEST(GroundingNode, InitialViewReportsTheMissingRoles) {
  Ground::Request request = kitchenRequest("kitchen_initial.json");
  request.level = "unary";
  const Ground::Response response = call(request);
  ASSERT_TRUE(response.success) << response.message;
  EXPECT_FALSE(response.result.sufficient);
  EXPECT_EQ(response.result.binary_checks, 0U);
  ASSERT_EQ(response.result.reason_items.size(), 2U);
  EXPECT_EQ(response.result.reason_items[0].kind, ReasonItem::NO_SEMANTIC_CANDIDATE);
  EXPECT_NE(response.result.reason.find("role 'stirrer'"), std::string::npos) << response.result.reason;
}

// No driver's tip fits the screw: the relation's closest failing pair comes
// back with the check, for the coordinator to look at again.
TEST(GroundingNode, ARelationNoPairSatisfiesComesBackWithItsClosestPair) {
  Ground::Request request;
  request.spec = nodes::toMsg(core::loadTaskSpec(std::string(GRAB_TAMP_CONFIG_DIR) + "/specs/workshop.yaml", predicates()));
  request.graph =
      nodes::toMsg(core::loadObservedGraph(std::string(GRAB_TAMP_CONFIG_DIR) + "/examples/workshop_after_cabinet.json"));
  for (auto& object : request.graph.objects)
    if (object.id == "driver_phillips_2") {
      object.tip_type = "torx";
      object.tip_read_types = {"torx"};
      object.tip_read_counts = {2};
    }
  const Ground::Response response = call(request);
  ASSERT_TRUE(response.success) << response.message;
  EXPECT_FALSE(response.result.sufficient);
  ASSERT_EQ(response.result.relation_failures.size(), 1U);
  const CheckRecord& failure = response.result.relation_failures[0];
  EXPECT_EQ(failure.predicate, "FITS_TOOL_HEAD");
  EXPECT_EQ(failure.result, CheckRecord::VIOLATED);
  ASSERT_EQ(failure.objects.size(), 2U);
  EXPECT_EQ(failure.objects[1], "screw_phillips_4");
}

TEST(GroundingNode, MalformedRequestsGetAClearMessage) {
  Ground::Request request = kitchenRequest("kitchen_initial.json");
  request.spec.roles[0].cardinality = 0;
  request.spec.relations[0].predicate = "FITS_INSIDE";
  Ground::Response response = call(request);
  EXPECT_FALSE(response.success);
  EXPECT_NE(response.message.find("TaskSpec message: roles[0].cardinality: must be in [1, 32] (got 0)"), std::string::npos)
      << response.message;
  EXPECT_NE(response.message.find("relations[0].predicate: unknown predicate 'FITS_INSIDE'"), std::string::npos)
      << response.message;
  request = kitchenRequest("kitchen_initial.json");
  request.level = "fuzzy";
  response = call(request);
  EXPECT_FALSE(response.success);
  EXPECT_NE(response.message.find("unknown level 'fuzzy'"), std::string::npos);
  // The node is still serving after bad requests.
  EXPECT_TRUE(call(kitchenRequest("kitchen_after_d1.json")).result.sufficient);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_grounding_node");
  return RUN_ALL_TESTS();
}
