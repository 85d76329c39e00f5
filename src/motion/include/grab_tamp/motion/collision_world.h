#pragma once
// FCL collision objects mirrored from the MuJoCo model: every geom becomes a
// box, cylinder, capsule, sphere or mesh BVH at its pose in the kinematic
// model's mirror. The robot's geoms (below robot.root_body, inflated by a
// margin) are checked against the world's and against each other, except
// pairs in one body, in adjacent, sibling or grandparent and grandchild
// bodies (the wrist's short links), or touching at the rest posture.
// A held object moves with the hand and is checked against the world,
// inflated by the same margin: what the hand carries swings with the arm's
// tracking error as the links do, and the light objects it passes get knocked.
#include <fcl/fcl.h>

#include <memory>
#include <string>
#include <vector>

#include "grab_tamp/motion/kinematic_model.h"

namespace grab_tamp::motion {

class CollisionWorld {
 public:
  CollisionWorld(KinematicModel& kinematics, double margin);

  // Moves the world's objects to the mirror's current state (drawers and
  // doors as they are, objects where they stand). Call after setWorldState.
  void refreshWorld();

  // Whether the robot, in the mirror's base pose and arm configuration `q`,
  // touches the world or itself. Updates the mirror's arm.
  bool armInCollision(const Eigen::VectorXd& q);
  // Whether the robot touches itself at `q`, whatever the world. Updates the mirror's arm.
  bool armTouchesItself(const Eigen::VectorXd& q);
  // The same as armInCollision for the mirror's current configuration.
  bool inCollision();
  // The geom names of the first colliding pair, for a reason; empty when free.
  std::pair<std::string, std::string> firstContact();
  // The first pair in which one of the arm's links short of the hand (those
  // the arm joints move) touches the world at `q`, or the robot touches
  // itself; empty when none does. The hand, its fingers and what they hold
  // are left out against the world: they go where a motion is meant to
  // touch, such as a stick into a vessel. So are the base and torso, which
  // an arm motion does not move. Updates the mirror's arm.
  std::pair<std::string, std::string> armLinkContact(const Eigen::VectorXd& q);

  // Leaves out of the world the free objects whose origin lies in the box
  // around `centre` (half extents, world axes): the object perception saw
  // there, about to be grasped, which the fingers must reach around. The
  // fingers and what they hold may also touch what reaches into the box,
  // such as the drawer floor under a spoon or the counter an object is put
  // down on, as closing fingers and a release do. attach() or detach() ends it.
  void ignoreObjectsIn(const Eigen::Vector3d& centre, const Eigen::Vector3d& half_extents);
  // Counts everything again.
  void stopIgnoring() { restoreIgnored(); }
  // Treats the body `object` (a free object) as part of the hand from now on.
  void attach(const std::string& object);
  void detach();
  const std::string& held() const { return held_name_; }

 private:
  struct Part {
    int geom;
    int body;
    std::shared_ptr<fcl::CollisionObjectd> object;
  };

  // One geom of the held object: its index in world_, a copy inflated by the
  // margin that moves with the hand, and its pose in the object's frame.
  struct HeldPart {
    size_t index;
    Part inflated;
    fcl::Transform3d offset;
  };

  void placeRobot();
  void restoreIgnored();
  bool isFinger(const Part& part) const;
  bool collides(std::pair<int, int>* contact);
  bool touchesWorld(std::pair<int, int>* contact, bool hand_too);
  std::pair<std::string, std::string> namesOf(const std::pair<int, int>& contact) const;
  bool touchesItself(std::pair<int, int>* contact) const;

  KinematicModel& kinematics_;
  std::vector<Part> robot_, world_;
  std::unique_ptr<fcl::BroadPhaseCollisionManagerd> world_manager_;
  std::vector<std::pair<size_t, size_t>> self_pairs_;  // indices into robot_
  std::vector<HeldPart> held_parts_;
  double margin_;
  std::string held_name_;
  std::vector<size_t> ignored_parts_;
  std::vector<char> finger_contacts_allowed_;  // per geom, while a grasp is under way
  int held_body_ = -1, hand_body_ = -1, arm_body_ = -1;  // arm_body_: the first arm joint's
  Eigen::Isometry3d hand_to_held_ = Eigen::Isometry3d::Identity();
};

}  // namespace grab_tamp::motion
