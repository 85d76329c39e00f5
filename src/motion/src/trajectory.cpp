#include "grab_tamp/motion/trajectory.h"

#include <algorithm>
#include <cmath>

#include "grab_tamp/motion/motion_error.h"

namespace grab_tamp::motion {
namespace {

// The fraction of a rest-to-rest move of `duration` covered after `t` seconds.
double progress(double t, double duration, double distance, double max_velocity, double max_acceleration) {
  if (distance <= 0 || duration <= 0) return 1.0;
  const double ramp = std::min(max_velocity / max_acceleration, duration / 2);
  const double peak = max_acceleration * ramp;
  double covered;
  if (t < ramp) covered = 0.5 * max_acceleration * t * t;
  else if (t < duration - ramp) covered = 0.5 * peak * ramp + peak * (t - ramp);
  else covered = distance - 0.5 * max_acceleration * (duration - t) * (duration - t);
  return std::clamp(covered / distance, 0.0, 1.0);
}

}  // namespace

double restToRestDuration(double distance, double max_velocity, double max_acceleration) {
  const double ramp_distance = max_velocity * max_velocity / max_acceleration;
  if (distance <= ramp_distance) return 2 * std::sqrt(distance / max_acceleration);
  return distance / max_velocity + max_velocity / max_acceleration;
}

std::vector<TimedPoint> timeParameterize(const std::vector<Eigen::VectorXd>& waypoints, double max_velocity,
                                         double max_acceleration, double step) {
  if (max_velocity <= 0 || max_acceleration <= 0 || step <= 0)
    throw MotionError("time parameterization needs positive velocity, acceleration and step");
  std::vector<TimedPoint> points;
  if (waypoints.empty()) return points;
  points.push_back({waypoints.front(), 0.0});
  for (size_t i = 1; i < waypoints.size(); ++i) {
    if (waypoints[i].size() != waypoints[0].size()) throw MotionError("waypoints of different sizes");
    const Eigen::VectorXd delta = waypoints[i] - waypoints[i - 1];
    const double distance = delta.cwiseAbs().maxCoeff();  // the slowest joint sets the pace
    const double duration = restToRestDuration(distance, max_velocity, max_acceleration);
    const double start = points.back().time;
    for (double t = step; t < duration; t += step)
      points.push_back({waypoints[i - 1] + progress(t, duration, distance, max_velocity, max_acceleration) * delta, start + t});
    points.push_back({waypoints[i], start + duration});
  }
  return points;
}

}  // namespace grab_tamp::motion
