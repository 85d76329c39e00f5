#pragma once
// What a view of the object in the hand tells of it. Picked where a view
// saw it only in part (a driver in a cabinet seen end-on, its shaft behind
// its own handle), a held object is seen whole once it is held up in the
// open: its box, and which of its ends is thin, in the frame the hand
// believes it has.
#include <optional>

#include <Eigen/Geometry>

#include "grab_tamp/core/evidence.h"

namespace grab_tamp::motion {

struct SeenInHand {
  // The object's frame as seen, in its believed frame: centred between the
  // seen box's ends, its x along the object's axis (the way the believed x
  // points), turned about the vertical only (the object is held level). The
  // axis runs through the point the fingers hold (which centre what they
  // squeeze) and, once the view told it, the thin end: a box of a round
  // handle seen from one side lies off the axis, towards the camera.
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  core::Quantity length;
  std::optional<Eigen::Vector3d> thin_end;  // in that frame, when the view told the ends apart
};

// `seen`, an observation in the world frame, of the object whose believed
// pose is now `object_now`, held at `held_at` (in its believed frame); none
// when it has no length, or its length or the line from `held_at` to its thin
// end lies more than `max_angle` radians off the object's believed axis.
std::optional<SeenInHand> seenInHand(const Eigen::Isometry3d& object_now, const Eigen::Vector3d& held_at,
                                     const core::ObjectEvidence& seen, double max_angle);

}  // namespace grab_tamp::motion
