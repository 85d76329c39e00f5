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

void refineEvidence(ObjectEvidence& known, const ObjectEvidence& observation) {
  if (observation.score > known.score) {
    known.label = observation.label;
    known.score = observation.score;
  }
  if (!observation.region.empty()) known.region = observation.region;
  for (const auto& view : observation.views) {
    if (std::find(known.views.begin(), known.views.end(), view) == known.views.end()) known.views.push_back(view);
  }
  known.position = observation.position;
  known.yaw = observation.yaw;
  known.extents.length = fuse(known.extents.length, observation.extents.length);
  known.extents.width = fuse(known.extents.width, observation.extents.width);
  known.extents.height = fuse(known.extents.height, observation.extents.height);
  known.cavity.opening = fuse(known.cavity.opening, observation.cavity.opening);
  known.cavity.inner_depth = fuse(known.cavity.inner_depth, observation.cavity.inner_depth);
  known.support.height = fuse(known.support.height, observation.support.height);
  known.support.length = fuse(known.support.length, observation.support.length);
  known.support.width = fuse(known.support.width, observation.support.width);
  known.support.area = fuse(known.support.area, observation.support.area);
  known.support.free_area = fuse(known.support.free_area, observation.support.free_area);
  if (!observation.tip.type.empty()) known.tip.type = observation.tip.type;
  known.tip.size = fuse(known.tip.size, observation.tip.size);
  known.grasp_width = fuse(known.grasp_width, observation.grasp_width);
  known.nominal_size = fuse(known.nominal_size, observation.nominal_size);
}

}  // namespace grab_tamp::core
