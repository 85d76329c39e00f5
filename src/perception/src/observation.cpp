#include "grab_tamp/perception/observation.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <pcl/common/common.h>

#include "grab_tamp/perception/association.h"
#include "grab_tamp/perception/depth_segmentation.h"
#include "grab_tamp/perception/geometry.h"

namespace grab_tamp::perception {
namespace {

constexpr double kStandingTolerance = 0.03;  // an object's bottom this close to a top stands on it

// One object's detections so far: clouds from each view, merged.
struct MergedObject {
  std::string label;
  double score = 0;
  std::vector<std::string> views;
  std::vector<ViewOfObject> seen_in;
  Cloud::Ptr cloud = std::make_shared<Cloud>();
  double pixel_size = 0;
  std::vector<double> surface_heights;  // of what it stands on, one per view that saw around it
  Detection best;  // the highest-scoring detection, for its recognised tip and nominal sizes
  std::map<std::string, int> tip_readings;  // the tip types its detections read
  Track track() const;
  void absorb(MergedObject&& other);
};

void MergedObject::absorb(MergedObject&& other) {
  *cloud += *other.cloud;
  views.insert(views.end(), other.views.begin(), other.views.end());
  seen_in.insert(seen_in.end(), other.seen_in.begin(), other.seen_in.end());
  pixel_size = std::max(pixel_size, other.pixel_size);
  surface_heights.insert(surface_heights.end(), other.surface_heights.begin(), other.surface_heights.end());
  for (const auto& [type, count] : other.tip_readings) tip_readings[type] += count;
  if (other.score > score) {
    label = other.label;
    score = other.score;
    best = std::move(other.best);
  }
}

Track MergedObject::track() const {
  pcl::PointXYZ low, high;
  pcl::getMinMax3D(*cloud, low, high);
  return Track::around(label, 0.5 * (low.x + high.x), 0.5 * (low.y + high.y), 0.5 * (high.x - low.x),
                       0.5 * (high.y - low.y));
}

core::ObjectEvidence evidenceOf(const MergedObject& merged, const ObjectGeometry& geometry) {
  core::ObjectEvidence evidence;
  evidence.label = merged.label;
  evidence.score = merged.score;
  evidence.views = merged.views;
  evidence.position = geometry.position;
  evidence.yaw = geometry.yaw;
  evidence.extents = geometry.extents;
  evidence.cavity = geometry.cavity;
  evidence.support = geometry.support;
  evidence.grasp_width = geometry.grasp_width;
  evidence.thin_end = geometry.thin_end;
  core::addTipReadings(evidence.tip, merged.tip_readings);
  evidence.tip.size = merged.best.tip_size;
  evidence.nominal_size = merged.best.nominal_size;
  return evidence;
}

std::optional<double> median(std::vector<double> values) {
  if (values.empty()) return std::nullopt;
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

// The surface around the mask, if the object's lowest points reach down to it.
std::optional<double> surfaceBelow(const SensorFrame& frame, const Detection& detection, const Cloud& cloud,
                                   const GeometrySettings& g) {
  const auto surface = surroundingSurfaceHeight(frame, detection.box, detection.mask, g.max_range);
  if (!surface || cloud.empty()) return std::nullopt;
  float lowest = INFINITY;
  for (const auto& p : cloud) lowest = std::min(lowest, p.z);
  // Points below the surface are the object's own only if they belong to its
  // cluster, not to background the mask bled onto past a depth edge (the
  // floor beyond a counter). Clustering costs: it runs only then.
  if (lowest < *surface - g.surface_clearance) lowest = lowestObjectPoint(cloud, g).value_or(lowest);
  if (lowest < *surface - g.surface_clearance || lowest > *surface + kMaxHiddenFoot) return std::nullopt;
  return surface;
}

bool cutByBorder(const cv::Rect& box, const SensorFrame& frame, int margin) {
  return box.x < margin || box.y < margin || box.x + box.width > frame.camera.width - margin ||
         box.y + box.height > frame.camera.height - margin;
}

std::optional<core::ObjectEvidence> measured(const MergedObject& object, const GeometrySettings& g) {
  const Cloud::Ptr cloud = filteredCloud(*object.cloud, g);
  std::vector<Eigen::Vector3d> viewpoints;
  for (const ViewOfObject& view : object.seen_in) viewpoints.push_back(view.frame->world_from_camera.translation());
  auto geometry = measureGeometry(*cloud, viewpoints, object.pixel_size,
                                 median(object.surface_heights), g);
  if (!geometry) return std::nullopt;
  boundOccludedExtents(*geometry, object.seen_in, g);
  return evidenceOf(object, *geometry);
}

// A view whose partial cloud lay beside the others' did not associate with
// them, and left its object twice. Measured, the two stand at one centre (a
// vessel's at its rim's) and share one footprint: compatible labels closer
// than the association's distance whose boxes overlap by its share are one
// object, measured again from all their views. (Two utensils side by side
// are close too, but their boxes do not overlap.)
bool sameObject(const core::ObjectEvidence& a, const core::ObjectEvidence& b, const AssociationSettings& association) {
  if (!association.compatible(a.label, b.label)) return false;
  const double distance = std::hypot(a.position[0] - b.position[0], a.position[1] - b.position[1]);
  return distance <= association.max_distance && Track::of(a).overlap(Track::of(b)) >= association.min_overlap;
}

// Each merged object measured, duplicates merged first.
std::vector<core::ObjectEvidence> measuredWithoutDuplicates(std::vector<MergedObject>& merged, const PerceptionSettings& settings) {
  std::vector<std::optional<core::ObjectEvidence>> evidence;
  for (const auto& object : merged) evidence.push_back(measured(object, settings.geometry));
  for (size_t i = 0; i < merged.size(); ++i) {
    for (size_t j = i + 1; evidence[i] && j < merged.size(); ++j) {
      if (!evidence[j] || !sameObject(*evidence[i], *evidence[j], settings.association)) continue;
      merged[i].absorb(std::move(merged[j]));
      evidence[j].reset();
      evidence[i] = measured(merged[i], settings.geometry);
    }
  }
  std::vector<core::ObjectEvidence> objects;
  for (auto& object : evidence)
    if (object) objects.push_back(std::move(*object));
  return objects;
}

}  // namespace

ObservationPipeline::ObservationPipeline(PerceptionSettings settings, std::unique_ptr<Detector> detector)
    : settings_(std::move(settings)), detector_(std::move(detector)) {}

std::vector<core::ObjectEvidence> ObservationPipeline::observe(const std::vector<SensorFrame>& frames,
                                                               const std::vector<std::string>& vocabulary) {
  const GeometrySettings& g = settings_.geometry;
  std::vector<MergedObject> merged;
  for (const auto& frame : frames) {
    std::vector<MergedObject> seen;
    for (auto& detection : detector_->detect(frame, vocabulary)) {
      if (cutByBorder(detection.box, frame, settings_.border_margin)) continue;
      MergedObject object;
      Cloud::Ptr cloud = maskedCloud(frame, detection.box, detection.mask, g.max_range);
      if (const auto surface = surfaceBelow(frame, detection, *cloud, g)) {
        object.surface_heights.push_back(*surface);
        cloud = abovePlane(*cloud, *surface, g.surface_clearance);
      }
      if (cloud->size() < static_cast<size_t>(g.min_points)) continue;
      object.label = detection.label;
      object.score = detection.score;
      object.views = {frame.view};
      object.seen_in = {{&frame, detection.box, detection.mask}};
      object.cloud = cloud;
      object.pixel_size = pixelFootprint(frame, *cloud);
      if (!detection.tip_type.empty()) object.tip_readings[detection.tip_type] = 1;
      object.best = std::move(detection);
      seen.push_back(std::move(object));
    }
    std::vector<Track> known, observed;
    for (const auto& object : merged) known.push_back(object.track());
    for (const auto& object : seen) observed.push_back(object.track());
    const std::vector<int> match = associate(known, observed, settings_.association);
    for (size_t i = 0; i < seen.size(); ++i) {
      if (match[i] < 0) {
        merged.push_back(std::move(seen[i]));
        continue;
      }
      merged[match[i]].absorb(std::move(seen[i]));
    }
  }
  std::vector<core::ObjectEvidence> objects = measuredWithoutDuplicates(merged, settings_);
  computeFreeAreas(objects);
  return objects;
}

bool standsOn(const core::ObjectEvidence& item, const core::ObjectEvidence& support) {
  if (!item.extents.height || !item.extents.length || !support.support.height) return false;
  const double bottom = item.position[2] - 0.5 * item.extents.height->value;
  if (std::abs(bottom - support.support.height->value) > kStandingTolerance) return false;
  const double dx = item.position[0] - support.position[0], dy = item.position[1] - support.position[1];
  const double c = std::cos(support.yaw), s = std::sin(support.yaw);
  return std::abs(c * dx + s * dy) <= 0.5 * support.support.length->value &&
         std::abs(-s * dx + c * dy) <= 0.5 * support.support.width->value;
}

void computeFreeAreas(std::vector<core::ObjectEvidence>& objects) {
  for (auto& support : objects) {
    if (!support.support.area) continue;
    core::Quantity free = *support.support.area;
    for (const auto& item : objects)
      if (&item != &support && standsOn(item, support)) free = free - *item.extents.length * *item.extents.width;
    free.value = std::max(free.value, 0.0);
    support.support.free_area = free;
  }
}

}  // namespace grab_tamp::perception
