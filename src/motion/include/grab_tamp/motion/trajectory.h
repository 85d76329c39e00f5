#pragma once
// Time parameterization: each segment of a waypoint path becomes a
// trapezoidal (or triangular) velocity profile of its slowest joint, the
// other joints scaled to arrive with it, starting and stopping at rest.
#include <Eigen/Core>
#include <vector>

namespace grab_tamp::motion {

struct TimedPoint {
  Eigen::VectorXd positions;
  double time = 0;  // seconds from the start
};

// Samples every `step` seconds (and every waypoint). Throws MotionError for
// non-positive limits or waypoints of different sizes.
std::vector<TimedPoint> timeParameterize(const std::vector<Eigen::VectorXd>& waypoints, double max_velocity,
                                         double max_acceleration, double step);

// The time a rest-to-rest move of `distance` takes within the limits.
double restToRestDuration(double distance, double max_velocity, double max_acceleration);

}  // namespace grab_tamp::motion
