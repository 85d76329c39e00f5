#include "grab_tamp/perception/association.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>

#include "grab_tamp/perception/observation.h"

namespace grab_tamp::perception {
namespace {

constexpr double kRegionMargin = 0.03;

std::string newId(std::set<std::string>& taken, const std::string& label) {
  std::string stem = label.empty() ? "object" : label;
  std::replace(stem.begin(), stem.end(), ' ', '_');
  for (int n = 1;; ++n) {
    std::string id = stem + "_" + std::to_string(n);
    if (taken.insert(id).second) return id;
  }
}

// A fixture seen as an object (the workbench under its region's top) is
// named as its region is, so that the task has one place for both.
std::string newIdFor(const core::ObjectEvidence& object, const std::vector<core::RegionVolume>& regions,
                     std::set<std::string>& taken) {
  const Track footprint = Track::of(object);
  for (const auto& region : regions) {
    const bool under = footprint.min_x <= region.floor[0] && region.floor[0] <= footprint.max_x &&
                       footprint.min_y <= region.floor[1] && region.floor[1] <= footprint.max_y;
    if (!region.fixture.empty() && region.fixture == object.label && under && taken.insert(region.id).second)
      return region.id;
  }
  return newId(taken, object.label);
}

std::string regionOf(const core::ObjectEvidence& object, const std::vector<core::RegionVolume>& regions) {
  // The bottom of the object stands in the region, so test a point just above it.
  std::array<double, 3> base = object.position;
  if (object.extents.height) base[2] -= 0.5 * object.extents.height->value - 0.01;
  for (const auto& region : regions)
    if (region.contains(base, kRegionMargin)) return region.id;
  return "";
}

// An object that no region holds but that stands on another's measured top
// (a cup on a table that is itself an object) is observed (on cup table).
void addStandingOn(core::ObservedGraph& graph) {
  for (const auto& item : graph.objects()) {
    if (!item.region.empty()) continue;
    for (const auto& support : graph.objects())
      if (&support != &item && standsOn(item, support)) graph.addRelation({core::kStandsOnRelation, item.id, support.id});
  }
}

}  // namespace

Track Track::of(const core::ObjectEvidence& object) {
  if (!object.extents.length || !object.extents.width)
    return Track::around(object.label, object.position[0], object.position[1], 0, 0);
  const double c = std::abs(std::cos(object.yaw)), s = std::abs(std::sin(object.yaw));
  const double l = 0.5 * object.extents.length->value, w = 0.5 * object.extents.width->value;
  return Track::around(object.label, object.position[0], object.position[1], c * l + s * w, s * l + c * w);
}

Track Track::around(const std::string& label, double x, double y, double half_x, double half_y) {
  return {label, x, y, x - half_x, x + half_x, y - half_y, y + half_y};
}

double Track::overlap(const Track& other) const {
  const double ix = std::min(max_x, other.max_x) - std::max(min_x, other.min_x);
  const double iy = std::min(max_y, other.max_y) - std::max(min_y, other.min_y);
  const double smaller = std::min((max_x - min_x) * (max_y - min_y), (other.max_x - other.min_x) * (other.max_y - other.min_y));
  if (ix <= 0 || iy <= 0 || smaller <= 0) return 0;
  return ix * iy / smaller;
}

std::vector<int> associate(const std::vector<Track>& known, const std::vector<Track>& observed,
                           const AssociationSettings& settings) {
  std::vector<std::tuple<double, size_t, size_t>> pairs;
  for (size_t o = 0; o < observed.size(); ++o)
    for (size_t k = 0; k < known.size(); ++k) {
      const double distance = std::hypot(observed[o].x - known[k].x, observed[o].y - known[k].y);
      const bool near = distance <= settings.max_distance || observed[o].overlap(known[k]) >= settings.min_overlap;
      if (near && settings.compatible(observed[o].label, known[k].label))
        pairs.emplace_back(distance, o, k);
    }
  std::sort(pairs.begin(), pairs.end());
  std::vector<int> match(observed.size(), -1);
  std::vector<bool> taken(known.size(), false);
  for (const auto& [distance, o, k] : pairs) {
    if (match[o] >= 0 || taken[k]) continue;
    match[o] = static_cast<int>(k);
    taken[k] = true;
  }
  return match;
}

std::optional<size_t> observationOf(const core::ObjectEvidence& known, const std::vector<core::ObjectEvidence>& observations,
                                    const AssociationSettings& settings) {
  std::vector<Track> observed;
  for (const auto& observation : observations) observed.push_back(Track::of(observation));
  const std::vector<int> match = associate({Track::of(known)}, observed, settings);
  const auto found = std::find(match.begin(), match.end(), 0);
  if (found == match.end()) return std::nullopt;
  return static_cast<size_t>(found - match.begin());
}

std::vector<std::string> updateGraph(core::ObservedGraph& graph, std::vector<core::ObjectEvidence> observations,
                                     const std::vector<core::RegionVolume>& regions, const std::string& inspected_region,
                                     const AssociationSettings& settings) {
  std::vector<Track> known, observed;
  for (const auto& object : graph.objects()) known.push_back(Track::of(object));
  for (const auto& object : observations) observed.push_back(Track::of(object));
  const std::vector<int> match = associate(known, observed, settings);
  std::set<std::string> taken;
  for (const auto& object : graph.objects()) taken.insert(object.id);
  std::vector<std::string> ids;
  for (size_t o = 0; o < observations.size(); ++o) {
    auto& observation = observations[o];
    observation.id = match[o] >= 0 ? graph.objects()[match[o]].id : newIdFor(observation, regions, taken);
    observation.region = regionOf(observation, regions);
    ids.push_back(observation.id);
  }
  if (!inspected_region.empty()) graph.markInspected(inspected_region);
  graph.update(observations);
  addStandingOn(graph);
  return ids;
}

LookMisses::Outcome LookMisses::record(core::ObservedGraph& graph, const std::vector<std::string>& looked_at,
                                       const std::vector<std::string>& matched) {
  Outcome outcome;
  for (const auto& id : looked_at) {
    if (std::find(matched.begin(), matched.end(), id) != matched.end() || !graph.findObject(id)) {
      misses_.erase(id);
      continue;
    }
    outcome.unseen.push_back(id);
    if (++misses_[id] < looks_to_dismiss_) continue;
    graph.removeObject(id);
    misses_.erase(id);
    outcome.dismissed.push_back(id);
  }
  return outcome;
}

}  // namespace grab_tamp::perception
