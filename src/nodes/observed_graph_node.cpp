// observed_graph: G_O^k. ~update associates a batch of observations with the
// objects seen so far (perception::updateGraph), places each in the region
// whose volume holds it and marks the inspected region, once per sequence
// number, so that a caller whose response was lost may call again; ~get and ~clear;
// publishes the graph latched on ~graph and as rviz markers on ~markers
// (boxes and labels of objects, region volumes coloured by inspection).
// Regions come from the domain file (their kind and extent) and tf (their
// floor frames region_<id>, which move with drawers). Parameters:
// ~scenes_dir, ~domain, ~perception (its association section), ~world_frame.
#include <ros/ros.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <grab_tamp/GetGraph.h>
#include <grab_tamp/ObservedGraph.h>
#include <grab_tamp/UpdateGraph.h>
#include <std_srvs/Empty.h>

#include <mutex>

#include "conversions.h"
#include "markers.h"
#include "grab_tamp/perception/association.h"
#include "grab_tamp/sim/scene.h"

namespace {

using namespace grab_tamp;

constexpr double kRegionAlpha = 0.25;

using nodes::colour;

class ObservedGraphNode {
 public:
  ObservedGraphNode(ros::NodeHandle& private_nh, sim::SceneDomain domain, perception::AssociationSettings association,
                    std::string world_frame)
      : domain_(std::move(domain)), association_(std::move(association)), world_frame_(std::move(world_frame)),
        tf_listener_(tf_buffer_),
        graph_topic_(private_nh.advertise<ObservedGraph>("graph", 1, true)),
        markers_(private_nh.advertise<visualization_msgs::MarkerArray>("markers", 1, true)) {
    reset();
    services_.push_back(private_nh.advertiseService("update", &ObservedGraphNode::update, this));
    services_.push_back(private_nh.advertiseService("get", &ObservedGraphNode::get, this));
    services_.push_back(private_nh.advertiseService("clear", &ObservedGraphNode::clear, this));
    publish({});
  }

 private:
  // Every region of the domain, open surfaces already inspected.
  void reset() {
    graph_.clear();
    look_misses_.clear();
    last_update_ = {};
    for (const auto& region : domain_.regions) graph_.addRegion({region.id, region.kind, region.joint.empty(), {}, region.joint.empty()});
  }

  std::vector<core::RegionVolume> regionVolumes() {
    std::vector<core::RegionVolume> volumes;
    for (const auto& region : domain_.regions) {
      const auto floor = tf_buffer_.lookupTransform(world_frame_, "region_" + region.id, ros::Time(0), ros::Duration(1.0));
      const double site[3] = {floor.transform.translation.x, floor.transform.translation.y, floor.transform.translation.z};
      volumes.push_back(region.volumeAt(site));
    }
    return volumes;
  }

  bool update(UpdateGraph::Request& request, UpdateGraph::Response& response) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (request.sequence != 0 && request.sequence == last_update_.sequence) {
      response = last_update_.response;
      return true;
    }
    try {
      if (!request.inspected_region.empty() && !graph_.findRegion(request.inspected_region))
        throw core::InputError({"inspected_region: unknown region '" + request.inspected_region + "'"});
      const auto volumes = regionVolumes();
      for (const auto& region : request.closed_regions)
        if (!graph_.findRegion(region)) throw core::InputError({"closed_regions: unknown region '" + region + "'"});
      const auto matched = perception::updateGraph(graph_, nodes::fromMsg(request.objects), volumes, request.inspected_region, association_);
      const auto looked = look_misses_.record(graph_, request.looked_at, matched);
      response.unseen = looked.unseen;
      response.dismissed = looked.dismissed;
      for (const auto& id : response.dismissed)
        ROS_INFO("observed_graph: %s dismissed: %d looks at it saw nothing there", id.c_str(), association_.looks_to_dismiss);
      for (const auto& region : request.closed_regions) graph_.markClosed(region);
      response.graph = nodes::toMsg(graph_);
      response.success = true;
      publish(volumes);
    } catch (const std::exception& error) {  // core::InputError on bad evidence, tf2 exceptions
      response.message = error.what();
      ROS_WARN("observed_graph: update failed: %s", error.what());
    }
    last_update_ = {request.sequence, response};
    return true;
  }

  bool get(GetGraph::Request&, GetGraph::Response& response) {
    std::lock_guard<std::mutex> lock(mutex_);
    response.graph = nodes::toMsg(graph_);
    return true;
  }

  bool clear(std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
    std::lock_guard<std::mutex> lock(mutex_);
    reset();
    publish({});
    return true;
  }

  void publish(const std::vector<core::RegionVolume>& volumes) {
    auto msg = nodes::toMsg(graph_);
    msg.header.stamp = ros::Time::now();
    msg.header.frame_id = world_frame_;
    graph_topic_.publish(msg);
    markers_.publish(markersOf(msg, volumes));
  }

  visualization_msgs::Marker marker(const std::string& ns, int id, int type) const {
    return nodes::makeMarker(world_frame_, ns, id, type);
  }

  visualization_msgs::MarkerArray markersOf(const ObservedGraph& graph, const std::vector<core::RegionVolume>& volumes) const {
    visualization_msgs::MarkerArray array;
    array.markers.push_back(nodes::deleteAllMarkers());
    int id = 0;
    for (const auto& object : graph.objects) {
      auto box = marker("objects", id, visualization_msgs::Marker::CUBE);
      box.pose = object.pose;
      box.scale.x = object.length.known ? object.length.value : 0.02;
      box.scale.y = object.width.known ? object.width.value : 0.02;
      box.scale.z = object.height.known ? object.height.value : 0.02;
      box.color = colour(0.2f, 0.6f, 1.0f, 0.6f);
      auto label = marker("labels", id++, visualization_msgs::Marker::TEXT_VIEW_FACING);
      label.pose.position = object.pose.position;
      label.pose.position.z += 0.5 * box.scale.z + 0.04;
      label.scale.z = 0.04;
      label.color = colour(1, 1, 1, 1);
      label.text = object.id + " (" + object.label + ")";
      array.markers.push_back(box);
      array.markers.push_back(label);
    }
    for (const auto& volume : volumes) {
      const auto region = std::find_if(graph.regions.begin(), graph.regions.end(), [&](const Region& r) { return r.id == volume.id; });
      const bool inspected = region != graph.regions.end() && region->inspected;
      auto box = marker("regions", id++, visualization_msgs::Marker::CUBE);
      box.pose.position.x = volume.floor[0];
      box.pose.position.y = volume.floor[1];
      box.pose.position.z = volume.floor[2] + 0.5 * volume.height;
      box.scale.x = 2 * volume.half_x;
      box.scale.y = 2 * volume.half_y;
      box.scale.z = volume.height;
      box.color = inspected ? colour(0.2f, 0.9f, 0.3f, kRegionAlpha) : colour(0.9f, 0.3f, 0.2f, kRegionAlpha);
      array.markers.push_back(box);
    }
    return array;
  }

  sim::SceneDomain domain_;
  perception::AssociationSettings association_;
  std::string world_frame_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  ros::Publisher graph_topic_, markers_;
  std::vector<ros::ServiceServer> services_;
  std::mutex mutex_;
  core::ObservedGraph graph_;
  perception::LookMisses look_misses_{association_.looks_to_dismiss};
  struct AnsweredUpdate {
    uint32_t sequence = 0;
    UpdateGraph::Response response;
  } last_update_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "observed_graph");
  ros::NodeHandle private_nh("~");
  auto settings = nodes::loadConfigParam<perception::PerceptionSettings>(
      private_nh, "perception", "config/perception.yaml", perception::PerceptionSettings::fromDocument);
  if (!settings) return 1;
  std::string scenes_dir, domain_name;
  if (!private_nh.getParam("scenes_dir", scenes_dir) || !private_nh.getParam("domain", domain_name)) {
    ROS_FATAL("observed_graph: ~scenes_dir and ~domain must be set");
    return 1;
  }
  std::optional<sim::SceneDomain> domain;
  try {
    domain = sim::SceneDomain::load(scenes_dir, domain_name);
  } catch (const core::InputError& error) {
    ROS_FATAL("observed_graph: %s", error.what());
    return 1;
  }
  ObservedGraphNode node(private_nh, *domain, settings->association, private_nh.param("world_frame", std::string("world")));
  ros::AsyncSpinner spinner(2);  // tf keeps arriving while a service call looks a frame up
  spinner.start();
  ros::waitForShutdown();
  return 0;
}
