// grounding: the verification + joint-assignment service (~ground). The
// last result is published latched on ~result, and drawn for rviz on
// ~markers (G_F over the scene, phi* coloured by verification).
// Thresholds and settings are ROS parameters (~predicate_config,
// ~grounding_config), loaded from config/predicates.yaml and
// config/grounding.yaml by the launch file; ~world_frame names the graph's frame.
#include <ros/ros.h>

#include <grab_tamp/Ground.h>

#include "conversions.h"
#include "grounding_markers.h"

namespace {

using namespace grab_tamp;

class GroundingNode {
 public:
  GroundingNode(ros::NodeHandle& private_nh, core::PredicateRegistry predicates, core::GroundingSettings settings,
                core::VerificationLevel level)
      : predicates_(std::move(predicates)), settings_(settings), default_level_(level),
        world_frame_(private_nh.param<std::string>("world_frame", "world")),
        result_topic_(private_nh.advertise<GroundingResult>("result", 1, true)),
        markers_(private_nh.advertise<visualization_msgs::MarkerArray>("markers", 1, true)) {}

  bool ground(Ground::Request& request, Ground::Response& response) {
    const auto level = request.level.empty() ? std::optional(default_level_) : core::parseLevel(request.level);
    if (!level) {
      response.message = "level: unknown level '" + request.level + "' (expected semantic, unary or binary)";
      ROS_WARN("grounding: %s", response.message.c_str());
      return true;
    }
    try {
      const core::TaskSpec spec = nodes::fromMsg(request.spec, predicates_);
      const core::ObservedGraph graph = nodes::fromMsg(request.graph);
      const core::GroundingOutcome outcome = core::groundTask(spec, graph, predicates_, settings_, *level, request.list_all);
      response.result = nodes::toMsg(spec, graph, outcome);
      response.result.header.stamp = ros::Time::now();
      response.success = true;
      result_topic_.publish(response.result);
      markers_.publish(nodes::groundingMarkers(spec, request.graph, response.result, world_frame_));
      ROS_INFO("grounding: %s at level %s (%zu semantic, %zu unary, %zu binary checks)",
               outcome.sufficient ? "sufficient" : "not sufficient", core::levelName(*level), outcome.checks.semantic,
               outcome.checks.unary, outcome.checks.binary);
    } catch (const core::InputError& error) {
      response.success = false;
      response.message = error.what();
      ROS_WARN("grounding: rejected request:\n%s", error.what());
    }
    return true;
  }

 private:
  core::PredicateRegistry predicates_;
  core::GroundingSettings settings_;
  core::VerificationLevel default_level_;
  std::string world_frame_;
  ros::Publisher result_topic_, markers_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "grounding");
  ros::NodeHandle private_nh("~");
  auto predicates = nodes::loadConfigParam<core::PredicateRegistry>(
      private_nh, "predicate_config", "config/predicates.yaml", &core::PredicateRegistry::fromDocument);
  auto settings = nodes::loadConfigParam<core::GroundingSettings>(private_nh, "grounding_config", "config/grounding.yaml",
                                                                  &core::GroundingSettings::fromDocument);
  const std::string level_name = private_nh.param<std::string>("verification_level", "binary");
  const auto level = core::parseLevel(level_name);
  if (!level) ROS_FATAL("grounding: ~verification_level: unknown level '%s'", level_name.c_str());
  if (!predicates || !settings || !level) return 1;

  GroundingNode node(private_nh, std::move(*predicates), *settings, *level);
  ros::ServiceServer service = private_nh.advertiseService("ground", &GroundingNode::ground, &node);
  ROS_INFO("grounding: ready on %s", service.getService().c_str());
  ros::spin();
  return 0;
}
