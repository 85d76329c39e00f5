#include "grounding_markers.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "grab_tamp/core/role_instances.h"
#include "markers.h"

namespace grab_tamp::nodes {
namespace {

using visualization_msgs::Marker;

constexpr double kRingHeightAboveObjects = 1.3;  // metres, clear of wall cabinets
constexpr double kRoleRadius = 0.05;

geometry_msgs::Point point(double x, double y, double z) {
  geometry_msgs::Point p;
  p.x = x;
  p.y = y;
  p.z = z;
  return p;
}

// Role instances evenly on a horizontal ring over the middle of the observed objects.
std::vector<geometry_msgs::Point> ringOver(const ObservedGraph& graph, size_t count) {
  const SceneExtent extent = extentOf(graph);
  const double radius = std::max(0.4, 0.5 * std::max(extent.max_x - extent.min_x, extent.max_y - extent.min_y));
  const geometry_msgs::Point centre = pointOver(extent, kRingHeightAboveObjects);
  std::vector<geometry_msgs::Point> ring;
  for (size_t i = 0; i < count; ++i) {
    const double angle = 2 * M_PI * i / std::max<size_t>(count, 1);
    ring.push_back(point(centre.x + radius * std::cos(angle), centre.y + radius * std::sin(angle), centre.z));
  }
  return ring;
}

std_msgs::ColorRGBA colourOfCheck(const std::string& result) {
  return result == CheckRecord::VIOLATED ? VerificationColours::violated() : VerificationColours::unknown();
}

}  // namespace

SceneExtent extentOf(const ObservedGraph& graph) {
  SceneExtent extent;
  std::vector<double> heights;
  for (size_t i = 0; i < graph.objects.size(); ++i) {
    const auto& p = graph.objects[i].pose.position;
    extent.min_x = i ? std::min(extent.min_x, p.x) : p.x;
    extent.max_x = i ? std::max(extent.max_x, p.x) : p.x;
    extent.min_y = i ? std::min(extent.min_y, p.y) : p.y;
    extent.max_y = i ? std::max(extent.max_y, p.y) : p.y;
    heights.push_back(p.z);
  }
  if (!heights.empty()) {
    std::nth_element(heights.begin(), heights.begin() + heights.size() / 2, heights.end());
    extent.level = heights[heights.size() / 2];
  }
  return extent;
}

geometry_msgs::Point pointOver(const SceneExtent& extent, double height) {
  return point(0.5 * (extent.min_x + extent.max_x), 0.5 * (extent.min_y + extent.max_y), extent.level + height);
}

std_msgs::ColorRGBA VerificationColours::assigned() { return colour(0.0f, 1.0f, 0.0f); }
std_msgs::ColorRGBA VerificationColours::verified() { return colour(0.6f, 0.6f, 0.6f); }
std_msgs::ColorRGBA VerificationColours::violated() { return colour(1.0f, 0.0f, 0.0f); }
std_msgs::ColorRGBA VerificationColours::unknown() { return colour(1.0f, 0.7f, 0.0f); }

visualization_msgs::MarkerArray groundingMarkers(const core::TaskSpec& spec, const ObservedGraph& graph,
                                                 const GroundingResult& result, const std::string& frame) {
  const core::ExpandedTask task = core::expandRoles(spec);
  const std::vector<geometry_msgs::Point> ring = ringOver(graph, task.instances.size());
  std::map<std::string, geometry_msgs::Point> object_at;
  for (const auto& object : graph.objects) object_at[object.id] = object.pose.position;
  std::map<std::string, std::string> assigned;
  for (const auto& assignment : result.grounding) assigned[assignment.role_instance] = assignment.object_id;

  visualization_msgs::MarkerArray array;
  array.markers.push_back(deleteAllMarkers());
  int id = 0;
  for (size_t i = 0; i < task.instances.size(); ++i) {
    const std::string& instance = task.instances[i].id;
    auto role = makeMarker(frame, "roles", id++, Marker::SPHERE);
    role.pose.position = ring[i];
    role.scale.x = role.scale.y = role.scale.z = 2 * kRoleRadius;
    role.color = assigned.count(instance) ? VerificationColours::assigned() : VerificationColours::unknown();
    auto label = makeMarker(frame, "role_labels", id++, Marker::TEXT_VIEW_FACING);
    label.pose.position = ring[i];
    label.pose.position.z += 2 * kRoleRadius;
    label.scale.z = 0.05;
    label.color = colour(1, 1, 1);
    label.text = instance;
    array.markers.push_back(role);
    array.markers.push_back(label);
  }

  auto relations = makeMarker(frame, "relations", id++, Marker::LINE_LIST);
  relations.scale.x = 0.008;
  relations.color = colour(0.3f, 0.7f, 1.0f);
  for (const auto& relation : task.relations) {
    relations.points.push_back(ring[relation.a]);
    relations.points.push_back(ring[relation.b]);
    auto name = makeMarker(frame, "relation_labels", id++, Marker::TEXT_VIEW_FACING);
    name.pose.position = point(0.5 * (ring[relation.a].x + ring[relation.b].x), 0.5 * (ring[relation.a].y + ring[relation.b].y),
                               0.5 * (ring[relation.a].z + ring[relation.b].z));
    name.scale.z = 0.035;
    name.color = relations.color;
    name.text = spec.relations[relation.relation].predicate;
    array.markers.push_back(name);
  }
  if (!relations.points.empty()) array.markers.push_back(relations);

  // phi*: thick lines from each instance to its object; thin ones from a role's
  // first instance to the candidates verification kept or rejected.
  auto chosen = makeMarker(frame, "grounding", id++, Marker::LINE_LIST);
  chosen.scale.x = 0.012;
  chosen.color = VerificationColours::assigned();
  auto candidates = makeMarker(frame, "candidates", id++, Marker::LINE_LIST);
  candidates.scale.x = 0.004;
  candidates.color = VerificationColours::verified();
  const auto link = [&](Marker& lines, const geometry_msgs::Point& from, const std::string& object, const std_msgs::ColorRGBA& c) {
    if (!object_at.count(object)) return;
    lines.points.push_back(from);
    lines.points.push_back(object_at[object]);
    lines.colors.push_back(c);
    lines.colors.push_back(c);
  };
  for (size_t i = 0; i < task.instances.size(); ++i)
    if (assigned.count(task.instances[i].id)) link(chosen, ring[i], assigned[task.instances[i].id], VerificationColours::assigned());
  for (const auto& role : result.candidates) {
    const auto first = std::find_if(task.instances.begin(), task.instances.end(),
                                    [&](const core::RoleInstance& instance) { return spec.roles[instance.role].id == role.role; });
    if (first == task.instances.end()) continue;
    const auto& from = ring[first - task.instances.begin()];
    for (const auto& object : role.verified) link(candidates, from, object, VerificationColours::verified());
    for (const auto& rejection : role.rejections)
      if (!rejection.objects.empty()) link(candidates, from, rejection.objects.front(), colourOfCheck(rejection.result));
  }
  for (auto* lines : {&chosen, &candidates})
    if (!lines->points.empty()) array.markers.push_back(*lines);
  return array;
}

}  // namespace grab_tamp::nodes
