#pragma once
// Grasps from object evidence (the oriented box and cavity that perception
// measured), never from the simulator: a side grasp across the body for
// objects the fingers span, a top grasp across the narrow axis otherwise.
#include <Eigen/Geometry>
#include <vector>

#include "grab_tamp/core/evidence.h"

namespace grab_tamp::motion {

struct Grasp {
  Eigen::Isometry3d hand;      // the hand site's pose at the grasp (x: approach direction, y: finger closing axis)
  Eigen::Isometry3d pregrasp;  // `approach` metres back along the approach
  double width = 0;            // the width the fingers close across
};

struct GraspSettings {
  double max_width = 0.085;    // the widest object grasped (the predicate GRASPABLE's bound)
  double open_width = 0.11;    // the fingers' full opening, for clearance on the way in
  double approach = 0.1;       // distance of the pre-grasp from the grasp
  double side_height = 0.5;    // side grasps hold at this fraction of the height
  double top_depth = 0.015;    // top grasps close this far below the top
};

// Candidates, best first, for a robot whose base stands at `from` (x, y):
// side grasps facing away from it, then top grasps. Empty when the object
// is wider than the fingers every way or its extents are unknown.
std::vector<Grasp> graspsFor(const core::ObjectEvidence& object, const Eigen::Vector2d& from, const GraspSettings& settings);

}  // namespace grab_tamp::motion
