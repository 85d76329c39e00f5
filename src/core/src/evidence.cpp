#include "grab_tamp/core/evidence.h"

#include <algorithm>
#include <cmath>

namespace grab_tamp::core {

Quantity operator+(const Quantity& a, const Quantity& b) {
  return {a.value + b.value, std::hypot(a.stddev, b.stddev)};
}

Quantity operator-(const Quantity& a, const Quantity& b) {
  return {a.value - b.value, std::hypot(a.stddev, b.stddev)};
}

Quantity operator*(const Quantity& a, const Quantity& b) {
  return {a.value * b.value, std::hypot(a.stddev * b.value, b.stddev * a.value)};
}

Quantity operator/(const Quantity& a, const Quantity& b) {
  const double ratio = a.value / b.value;
  return {ratio, std::hypot(a.stddev / b.value, ratio * b.stddev / b.value)};
}

Quantity operator*(double scale, const Quantity& q) { return {scale * q.value, std::abs(scale) * q.stddev}; }

MaybeQuantity fuse(const MaybeQuantity& a, const MaybeQuantity& b) {
  if (!a) return b;
  if (!b) return a;
  if (a->stddev == 0.0) return a;
  if (b->stddev == 0.0) return b;
  const double wa = 1.0 / (a->stddev * a->stddev);
  const double wb = 1.0 / (b->stddev * b->stddev);
  return Quantity{(wa * a->value + wb * b->value) / (wa + wb), std::sqrt(1.0 / (wa + wb))};
}

namespace {

std::map<std::string, int> typeReadings(const Tip& tip) {
  if (!tip.readings.empty() || tip.type.empty()) return tip.readings;
  return {{tip.type, 1}};
}

}  // namespace

void addTipReadings(Tip& tip, const std::map<std::string, int>& readings) {
  tip.readings = typeReadings(tip);
  for (const auto& [type, count] : readings) tip.readings[type] += count;
  int most = 0;
  tip.type.clear();
  for (const auto& [type, count] : tip.readings) {
    if (count == most) tip.type.clear();
    if (count > most) most = count, tip.type = type;
  }
}

bool tipTypeSettled(const Tip& tip) {
  constexpr int kSettlingMargin = 2;  // readings more than any other type
  if (tip.type.empty()) return false;
  int settled = 0, runner_up = 0;
  for (const auto& [type, count] : typeReadings(tip))
    if (type == tip.type) settled = count;
    else runner_up = std::max(runner_up, count);
  return settled - runner_up >= kSettlingMargin;
}

namespace {

// Two measurements further apart than this many combined stddevs are not of
// the same thing seen alike.
constexpr double kConsistentStddevs = 3.0;

bool consistent(const Quantity& a, const Quantity& b) {
  return std::abs(a.value - b.value) <= kConsistentStddevs * std::hypot(a.stddev, b.stddev);
}

// A size as a view sees it: something nearer hides part of an object, and no
// view shows more of it than there is. Of two sizes that disagree beyond their
// uncertainty the smaller was seen in part, and the larger stands.
MaybeQuantity fuseSeenSize(const MaybeQuantity& a, const MaybeQuantity& b) {
  if (a && b && !consistent(*a, *b)) return a->value >= b->value ? a : b;
  return fuse(a, b);
}

// The spread of an object's horizontal centre: half that of its length and
// width, whose ends place it. None without extents.
std::optional<double> centreVariance(const Extents& e) {
  if (!e.length || !e.width) return std::nullopt;
  return 0.25 * (e.length->stddev * e.length->stddev + e.width->stddev * e.width->stddev);
}

bool sameFootprint(const Extents& a, const Extents& b) {
  return consistent(*a.length, *b.length) && consistent(*a.width, *b.width);
}

double footprint(const Extents& e) { return e.length->value * e.width->value; }

// Where the object stands: the more precise view's pose when both saw the
// same footprint, weighted by precision; the larger footprint's pose when
// one saw only part of it; the newer pose when either has no extents.
void refinePose(ObjectEvidence& known, const ObjectEvidence& observation) {
  const auto takeObservedPose = [&] {
    known.position = observation.position;
    known.yaw = observation.yaw;
  };
  const auto known_variance = centreVariance(known.extents), seen_variance = centreVariance(observation.extents);
  if (!known_variance || !seen_variance) return takeObservedPose();
  if (!sameFootprint(known.extents, observation.extents)) {
    if (footprint(observation.extents) > footprint(known.extents)) takeObservedPose();
    return;
  }
  const double known_weight = 1.0 / std::max(*known_variance, 1e-12), seen_weight = 1.0 / std::max(*seen_variance, 1e-12);
  for (size_t axis = 0; axis < 3; ++axis)
    known.position[axis] = (known_weight * known.position[axis] + seen_weight * observation.position[axis]) / (known_weight + seen_weight);
  if (seen_weight > known_weight) known.yaw = observation.yaw;
}

// A top seen in part is smaller, and what stands on it is measured against
// the part: the whole top of the view that saw the larger area stands.
void refineSupport(SupportTop& known, const SupportTop& observation) {
  if (known.area && observation.area && !consistent(*known.area, *observation.area)) {
    if (observation.area->value > known.area->value) known = observation;
    return;
  }
  known.height = fuse(known.height, observation.height);
  known.length = fuse(known.length, observation.length);
  known.width = fuse(known.width, observation.width);
  known.area = fuse(known.area, observation.area);
  known.free_area = fuse(known.free_area, observation.free_area);
}

}  // namespace

void refineEvidence(ObjectEvidence& known, const ObjectEvidence& observation) {
  if (observation.score > known.score) {
    known.label = observation.label;
    known.score = observation.score;
  }
  if (!observation.region.empty()) known.region = observation.region;
  for (const auto& view : observation.views) {
    if (std::find(known.views.begin(), known.views.end(), view) == known.views.end()) known.views.push_back(view);
  }
  refinePose(known, observation);
  known.extents.length = fuseSeenSize(known.extents.length, observation.extents.length);
  known.extents.width = fuseSeenSize(known.extents.width, observation.extents.width);
  known.extents.height = fuseSeenSize(known.extents.height, observation.extents.height);
  known.cavity.opening = fuseSeenSize(known.cavity.opening, observation.cavity.opening);
  known.cavity.inner_depth = fuseSeenSize(known.cavity.inner_depth, observation.cavity.inner_depth);
  refineSupport(known.support, observation.support);
  addTipReadings(known.tip, typeReadings(observation.tip));
  known.tip.size = fuse(known.tip.size, observation.tip.size);
  known.grasp_width = fuseSeenSize(known.grasp_width, observation.grasp_width);
  known.nominal_size = fuse(known.nominal_size, observation.nominal_size);
  if (observation.thin_end) known.thin_end = observation.thin_end;  // the latest view that told the ends apart
}

}  // namespace grab_tamp::core
