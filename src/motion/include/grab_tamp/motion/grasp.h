#pragma once
// Grasps from object evidence (the oriented box and cavity that perception
// measured), never from the simulator: a side grasp across the body for
// objects the fingers span, a top grasp across the narrow axis (near the
// robot's end of an elongated object first, so that most of it hangs free),
// and for open vessels too wide to span, top grasps pinching the rim's wall.
#include <Eigen/Geometry>
#include <vector>

#include "grab_tamp/core/evidence.h"

namespace grab_tamp::motion {

struct Grasp {
  Eigen::Isometry3d hand;      // the hand site's pose at the grasp (x: approach direction, y: finger closing axis)
  Eigen::Isometry3d pregrasp;  // `approach` metres back along the approach, or above a rim grasp
  double width = 0;            // the width the fingers close across
};

struct GraspSettings {
  double max_width = 0.085;    // the widest object grasped (the predicate GRASPABLE's bound)
  double open_width = 0.11;    // the fingers' full opening
  double preshape_clearance = 0.04;  // on the way in, the fingers open this much wider than the object
  double approach = 0.1;       // distance of the pre-grasp from the grasp
  double side_height = 0.5;    // side grasps hold at this fraction of the height
  double top_depth = 0.015;    // top grasps close this far below the top
  double finger_tip = 0.015;   // how far the finger pads reach past the hand site
  double pad_half_height = 0.012;  // a pad's half extent square to the approach and the closing axis
  double end_margin = 0.03;    // elongated objects are held this far from an end
};

// Longer than three times its width (a spoon, a stirrer, a driver): held
// near an end, its far end is the one that goes in.
bool isElongated(const core::ObjectEvidence& object);

// Candidates, best first, for a robot whose base stands at `from` (x, y):
// side grasps facing away from it, then top grasps, then rim grasps from
// the side nearest it round. Empty when the object
// is wider than the fingers every way or its extents are unknown.
std::vector<Grasp> graspsFor(const core::ObjectEvidence& object, const Eigen::Vector2d& from, const GraspSettings& settings);

}  // namespace grab_tamp::motion
