#pragma once
// The space of an inspectable region (a drawer, a cabinet shelf, a counter):
// a box standing on the region's floor, axis-aligned in the world frame.
#include <array>
#include <string>

namespace grab_tamp::core {

struct RegionVolume {
  std::string id;
  std::array<double, 3> floor{0, 0, 0};  // centre of the floor, world frame
  double half_x = 0, half_y = 0;         // half extents of where objects may stand
  double height = 0.25;                  // how far above the floor something still counts as in it
  std::string fixture;                   // the detector category of the fixture whose top this is ("" for none)

  // Within the floor area (plus `margin`), from just below the floor to `height` above it.
  bool contains(const std::array<double, 3>& point, double margin) const;
};

}  // namespace grab_tamp::core
