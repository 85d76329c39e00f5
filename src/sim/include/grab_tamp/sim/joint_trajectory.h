#pragma once
// A joint trajectory as the simulated controller follows it: straight
// lines between timed waypoints, starting from where the joints were.
#include <vector>

namespace grab_tamp::sim {

struct Waypoint {
  double time = 0;  // seconds from the trajectory's start
  std::vector<double> positions;
};

struct JointTargets {
  std::vector<double> positions, velocities;
};

// Where the trajectory has the joints `t` seconds after its start, and how
// fast they move there; at rest on the last waypoint once its time is past.
// `from` is where the joints were at the start.
JointTargets trajectoryAt(const std::vector<double>& from, const std::vector<Waypoint>& waypoints, double t);

}  // namespace grab_tamp::sim
