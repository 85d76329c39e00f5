#pragma once
// The closer look: the robot stands at a chosen distance from a point and
// points its head camera at it. The stand is sought around the point,
// nearest the robot's side first, with the head turned to one side of the
// base (LookSettings::side_pan) so that the arm stays out of the image; the
// base drives there collision-free (Manipulator::driveBase), then the head
// turns.
#include <Eigen/Geometry>
#include <optional>

#include "grab_tamp/motion/manipulator.h"

namespace grab_tamp::motion {

struct HeadAngles {
  double pan = 0, tilt = 0;
};

// The head's joint angles that put `target` on its camera's optical axis
// with the base at `base`, found on the model's own kinematics; none when
// they lie outside the joints' ranges.
class HeadAim {
 public:
  HeadAim(const mjModel* model, const MotionSettings& settings);
  // Mirrors the world's state (qpos): where the articulations stand.
  void setWorldState(const std::vector<double>& qpos);
  // The head's angles in a world state.
  HeadAngles anglesIn(const std::vector<double>& qpos) const;
  std::optional<HeadAngles> at(const BasePose& base, const Eigen::Vector3d& target);
  // Whether nothing of the occluder groups (the robot, the map) lies between
  // the camera and `target`, the head at `angles` and the base at `base`.
  bool sees(const BasePose& base, const HeadAngles& angles, const Eigen::Vector3d& target);
  // Where the camera is and which way it looks, for `base` and `angles`.
  Eigen::Isometry3d cameraPose(const BasePose& base, const HeadAngles& angles);

 private:
  KinematicModel kinematics_;
  LookSettings settings_;
  int pan_qpos_ = -1, tilt_qpos_ = -1, camera_ = -1;
  mjtByte occluders_[mjNGROUP] = {};  // the geom groups mj_ray tests, by group
  double pan_range_[2] = {0, 0}, tilt_range_[2] = {0, 0};
};

struct LookOutcome {
  Outcome outcome;
  BasePose stand;
  HeadAngles head;
  bool base_moved = false;
};

class Looker {
 public:
  Looker(const mjModel* model, const MotionSettings& settings, Manipulator& manipulator, Controller& controller);
  // Stands `distance` metres (horizontally) from `target`, farther for a low
  // target (LookSettings::max_tilt), and looks at it: from the directions
  // `around` (radians, from the target) first, then nearest the robot's side.
  LookOutcome look(const Eigen::Vector3d& target, double distance, const std::vector<double>& around = {});
  // Aims the head at `target` from where the base stands, if it can and,
  // unless `through_the_hand` (a look at what it holds), with a clear line
  // of sight and within LookSettings::max_tilt.
  LookOutcome aimFromHere(const Eigen::Vector3d& target, bool through_the_hand = false);
  // Turns the head back to face along the base's heading, level. Turned
  // aside and down as a look leaves it, the head stands where the arm's
  // tucked posture and the held objects pass.
  void faceAhead();

 private:
  // Stands around `target` in the directions `around`, then from headings
  // all round, nearest first and `from`'s side first among those as near,
  // each with the head angles that aim from it.
  std::vector<std::pair<BasePose, HeadAngles>> stands(const Eigen::Vector3d& target, double distance, const BasePose& from,
                                                      const std::vector<double>& around);
  std::optional<std::pair<BasePose, HeadAngles>> standAround(const Eigen::Vector3d& target, double distance, double around,
                                                             double side);
  void turnHead(const HeadAngles& angles);
  // Mirrors the world's state (the articulations, the robot) in the
  // kinematics and the head's aim; where the base stands.
  BasePose mirrorTheWorld();

  LookSettings settings_;
  Manipulator& manipulator_;
  Controller& controller_;
  KinematicModel kinematics_;
  HeadAim aim_;
};

}  // namespace grab_tamp::motion
