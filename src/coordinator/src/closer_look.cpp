#include "grab_tamp/coordinator/closer_look.h"

#include <algorithm>
#include <cmath>

namespace grab_tamp::coordinator {
namespace {

bool lookedAt(const std::vector<Look>& taken, const std::string& subject) {
  return std::any_of(taken.begin(), taken.end(), [&](const Look& look) { return look.subject == subject; });
}

double largestExtent(const core::ObjectEvidence& object, double unmeasured) {
  double size = 0;
  for (const auto& extent : {object.extents.length, object.extents.width, object.extents.height})
    if (extent) size = std::max(size, extent->value);
  return size > 0 ? size : unmeasured;
}

std::vector<double> acrossIfStick(const core::ObjectEvidence& object, double min_elongation) {
  const auto& e = object.extents;
  if (!e.length || !e.width || e.length->value < min_elongation * e.width->value) return {};
  return {object.yaw + M_PI_2, object.yaw - M_PI_2};
}

// The largest standard deviation of the object's measured sizes relative to
// the size; a tip type one misreading could change counts as a size as
// uncertain as it is large.
double relativeUncertainty(const core::ObjectEvidence& object) {
  double largest = !object.tip.type.empty() && !core::tipTypeSettled(object.tip) ? 1.0 : 0.0;
  const auto& e = object.extents;
  for (const auto& q : {e.length, e.width, e.height, object.cavity.opening, object.cavity.inner_depth, object.support.height,
                        object.support.area, object.grasp_width})
    if (q) largest = std::max(largest, q->stddev / std::max(std::abs(q->value), 1e-3));
  return largest;
}

struct UncertainCandidate {
  const RoleState* role = nullptr;
  const core::ObjectEvidence* object = nullptr;
  std::string predicate;  // its first unknown check
};

// A candidate of a role in the reason with an unknown check, not yet looked
// at: the one whose evidence is the least certain (of the two objects of an
// unknown relation, the one a look can improve most).
std::optional<UncertainCandidate> mostUncertain(const core::ObservedGraph& graph, const std::vector<RoleState>& roles,
                                                const std::vector<Look>& taken) {
  std::optional<UncertainCandidate> best;
  double best_uncertainty = -1;
  for (const auto& role : roles) {
    if (!role.in_reason) continue;
    for (const auto& check : role.unknown) {
      const core::ObjectEvidence* object = graph.findObject(check.object);
      if (!object || lookedAt(taken, object->id)) continue;
      const double uncertainty = relativeUncertainty(*object);
      if (uncertainty <= best_uncertainty) continue;
      best = UncertainCandidate{&role, object, check.predicate};
      best_uncertainty = uncertainty;
    }
  }
  return best;
}

std::optional<Look> objectLook(const core::ObservedGraph& graph, const std::vector<RoleState>& roles, const std::vector<Look>& taken,
                               const LookSettings& settings) {
  const auto chosen = mostUncertain(graph, roles, taken);
  if (!chosen) return std::nullopt;
  const core::ObjectEvidence& object = *chosen->object;
  Look look;
  look.subject = object.id;
  look.role = chosen->role->role;
  for (const auto& other : chosen->role->unknown)
    if (other.object == object.id) look.unknown_predicates.push_back(other.predicate);
  look.why = chosen->predicate + " unknown for " + object.id + " (" + look.role + ")";
  look.target = object.position;
  look.around = acrossIfStick(object, settings.stick_elongation);
  const double size = largestExtent(object, settings.unmeasured_size);
  look.distance = std::clamp(size * settings.focal_pixels / settings.target_pixels, settings.min_distance, settings.max_distance);
  look.whole_in_view = size * settings.focal_pixels / look.distance <= settings.view_pixels;
  return look;
}

// Where an object stands: its region, or, in none, the object itself.
std::string placeOf(const core::ObjectEvidence& object) { return object.region.empty() ? object.id : object.region; }

// The centre of the role's candidates that stand where the first of them not yet looked over stands.
std::optional<Look> placeLook(const core::ObservedGraph& graph, const RoleState& role, const std::vector<Look>& taken,
                              const LookSettings& settings) {
  for (const auto& id : role.candidates) {
    const core::ObjectEvidence* first = graph.findObject(id);
    if (!first) continue;
    const std::string place = placeOf(*first);
    if (lookedAt(taken, place)) continue;
    Look look;
    look.kind = Look::Kind::Place;
    look.subject = place;
    look.role = role.role;
    look.why = role.role + " is short of candidates: looking over " + place + " for more";
    int count = 0;
    for (const auto& other_id : role.candidates) {
      const core::ObjectEvidence* other = graph.findObject(other_id);
      if (!other || placeOf(*other) != place) continue;
      for (int i = 0; i < 3; ++i) look.target[i] += other->position[i];
      ++count;
    }
    for (auto& coordinate : look.target) coordinate /= count;
    look.distance = settings.max_distance;
    return look;
  }
  return std::nullopt;
}

std::optional<Look> regionLook(const core::ObservedGraph& graph, const RoleState& role, std::vector<RegionPoint> inspected,
                               const std::vector<Look>& taken, const LookSettings& settings) {
  const auto seen_in = [&](const RegionPoint& region) {
    const core::Region* known = graph.findRegion(region.id);
    return known ? known->contains.size() : 0;
  };
  std::stable_sort(inspected.begin(), inspected.end(), [&](const auto& a, const auto& b) { return seen_in(a) < seen_in(b); });
  for (const auto& region : inspected) {
    if (lookedAt(taken, region.id)) continue;
    Look look;
    look.kind = Look::Kind::Place;
    look.subject = region.id;
    look.role = role.role;
    look.why = role.role + (role.candidates.empty() ? " has no candidate" : " is short of candidates") + ": looking into " +
               region.id + " from near";
    look.target = region.floor;
    look.distance = settings.min_distance;
    return look;
  }
  return std::nullopt;
}

}  // namespace

std::optional<Look> nextLook(const core::ObservedGraph& graph, const std::vector<RoleState>& roles,
                             const std::vector<RegionPoint>& inspected, const std::vector<Look>& taken, bool regions_left,
                             const LookSettings& settings) {
  if (static_cast<int>(taken.size()) >= settings.budget) return std::nullopt;
  if (auto look = objectLook(graph, roles, taken, settings)) return look;
  if (regions_left) return std::nullopt;
  for (const auto& role : roles)
    if (role.in_reason && role.short_of_candidates)
      if (auto look = placeLook(graph, role, taken, settings)) return look;
  for (const auto& role : roles)
    if (role.in_reason && (role.short_of_candidates || role.candidates.empty()))
      if (auto look = regionLook(graph, role, inspected, taken, settings)) return look;
  return std::nullopt;
}

std::vector<std::pair<std::string, std::string>> checksAfter(const Look& look, const std::vector<RoleState>& roles) {
  const auto has = [&](const std::vector<UnknownCheck>& checks, const std::string& predicate) {
    return std::any_of(checks.begin(), checks.end(),
                       [&](const UnknownCheck& c) { return c.object == look.subject && c.predicate == predicate; });
  };
  std::vector<std::pair<std::string, std::string>> after;
  for (const auto& predicate : look.unknown_predicates) {
    std::string result = "satisfied";
    for (const auto& role : roles) {
      if (role.role != look.role) continue;
      if (has(role.unknown, predicate)) result = "unknown";
      else if (has(role.violated, predicate)) result = "violated";
    }
    after.push_back({predicate, result});
  }
  return after;
}

}  // namespace grab_tamp::coordinator
