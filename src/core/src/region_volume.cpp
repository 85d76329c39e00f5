#include "grab_tamp/core/region_volume.h"

#include <cmath>

namespace grab_tamp::core {

namespace {
constexpr double kBelowFloor = 0.02;  // an object's centre sinks a little into a soft or uneven floor
}

bool RegionVolume::contains(const std::array<double, 3>& point, double margin) const {
  return std::abs(point[0] - floor[0]) <= half_x + margin && std::abs(point[1] - floor[1]) <= half_y + margin &&
         point[2] >= floor[2] - kBelowFloor && point[2] <= floor[2] + height;
}

}  // namespace grab_tamp::core
