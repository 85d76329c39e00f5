#pragma once
// The arm alone as a chain of fixed transforms and hinges, read from the
// MuJoCo model: the hand site's pose and Jacobian for an arm configuration
// without recomputing every body of the scene, as IK needs them hundreds of
// times per solve. It follows MuJoCo's own kinematics (hinge angles from
// qpos0), so the two agree to rounding.
#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <vector>

namespace grab_tamp::motion {

class ArmChain {
 public:
  using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;  // rows: position, then rotation, in the world

  // Throws MotionError when the bodies from the first joint's to the site's
  // are not a chain whose only joints are `arm_joints`, in order, all hinges.
  ArmChain(const mjModel* model, const std::vector<int>& arm_joints, int hand_site);

  // The body the chain hangs from; its world pose is the chain's root.
  int rootBody() const { return root_body_; }
  // The first joint's anchor in the world, and how far the site gets from it
  // at most: the sum of the distances from joint to joint and on to the site.
  Eigen::Vector3d firstAnchor(const Eigen::Isometry3d& root) const;
  double reach() const { return reach_; }
  // The site's pose for `q`, with the chain's root at `root`; fills `jacobian` when given.
  Eigen::Isometry3d handPose(const Eigen::Isometry3d& root, const Eigen::VectorXd& q, Jacobian* jacobian = nullptr) const;

 private:
  void measureReach();
  struct Link {
    Eigen::Isometry3d from_parent;  // the body in its parent's frame
    int joint = -1;                 // index into q, or -1 for a body without a joint
    Eigen::Vector3d axis, anchor;   // the hinge in the body's frame
    double reference = 0;           // the angle at which the body sits at from_parent
  };
  std::vector<Link> links_;  // from the root's child to the site's body
  Eigen::Isometry3d site_in_body_;
  int root_body_ = -1;
  double reach_ = 0;
};

}  // namespace grab_tamp::motion
