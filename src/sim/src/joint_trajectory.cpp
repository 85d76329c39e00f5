#include "grab_tamp/sim/joint_trajectory.h"

#include <cstddef>

namespace grab_tamp::sim {

JointTargets trajectoryAt(const std::vector<double>& from, const std::vector<Waypoint>& waypoints, double t) {
  const std::vector<double>* previous = &from;
  double previous_time = 0;
  for (const auto& waypoint : waypoints) {
    if (t < waypoint.time) {
      const double duration = waypoint.time - previous_time, fraction = (t - previous_time) / duration;
      JointTargets targets{*previous, std::vector<double>(from.size(), 0.0)};
      for (std::size_t j = 0; j < from.size(); ++j) {
        const double change = waypoint.positions[j] - (*previous)[j];
        targets.positions[j] += fraction * change;
        targets.velocities[j] = change / duration;
      }
      return targets;
    }
    previous = &waypoint.positions;
    previous_time = waypoint.time;
  }
  return {*previous, std::vector<double>(from.size(), 0.0)};
}

}  // namespace grab_tamp::sim
