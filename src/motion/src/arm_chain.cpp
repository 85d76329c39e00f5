#include "grab_tamp/motion/arm_chain.h"

#include <algorithm>
#include <optional>
#include <string>

#include "grab_tamp/motion/motion_error.h"

namespace grab_tamp::motion {
namespace {

Eigen::Isometry3d localPose(const mjtNum* position, const mjtNum* quaternion) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Map<const Eigen::Vector3d>(position);
  pose.linear() = Eigen::Quaterniond(quaternion[0], quaternion[1], quaternion[2], quaternion[3]).normalized().toRotationMatrix();
  return pose;
}

std::string bodyName(const mjModel* model, int body) { return mj_id2name(model, mjOBJ_BODY, body) ? mj_id2name(model, mjOBJ_BODY, body) : "?"; }

}  // namespace

ArmChain::ArmChain(const mjModel* model, const std::vector<int>& arm_joints, int hand_site)
    : site_in_body_(localPose(model->site_pos + 3 * hand_site, model->site_quat + 4 * hand_site)) {
  const int first_body = model->jnt_bodyid[arm_joints.front()];
  root_body_ = model->body_parentid[first_body];
  for (int body = model->site_bodyid[hand_site]; body != root_body_; body = model->body_parentid[body]) {
    if (body == 0) throw MotionError("the hand site is not below the arm's first joint");
    Link link{localPose(model->body_pos + 3 * body, model->body_quat + 4 * body), -1, {}, {}, 0};
    if (model->body_jntnum[body] > 1) throw MotionError("arm body '" + bodyName(model, body) + "' has more than one joint");
    if (model->body_jntnum[body] == 1) {
      const int joint = model->body_jntadr[body];
      const auto in_arm = std::find(arm_joints.begin(), arm_joints.end(), joint);
      if (in_arm == arm_joints.end() || model->jnt_type[joint] != mjJNT_HINGE)
        throw MotionError("arm body '" + bodyName(model, body) + "' moves by a joint that is not one of the arm's hinges");
      link.joint = static_cast<int>(in_arm - arm_joints.begin());
      link.axis = Eigen::Map<const Eigen::Vector3d>(model->jnt_axis + 3 * joint).normalized();
      link.anchor = Eigen::Map<const Eigen::Vector3d>(model->jnt_pos + 3 * joint);
      link.reference = model->qpos0[model->jnt_qposadr[joint]];
    }
    links_.push_back(link);
  }
  std::reverse(links_.begin(), links_.end());
  int expected = 0;
  for (const Link& link : links_)
    if (link.joint >= 0 && link.joint != expected++) throw MotionError("the arm's joints are not listed from the base out");
  if (expected != static_cast<int>(arm_joints.size())) throw MotionError("an arm joint is not on the way to the hand site");
  measureReach();
}

void ArmChain::measureReach() {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  std::optional<Eigen::Vector3d> previous;
  for (const Link& link : links_) {
    pose = pose * link.from_parent;
    if (link.joint < 0) continue;
    const Eigen::Vector3d anchor = pose * link.anchor;
    if (previous) reach_ += (anchor - *previous).norm();
    previous = anchor;
  }
  reach_ += ((pose * site_in_body_).translation() - *previous).norm();
}

Eigen::Vector3d ArmChain::firstAnchor(const Eigen::Isometry3d& root) const {
  Eigen::Isometry3d pose = root;
  for (const Link& link : links_) {
    pose = pose * link.from_parent;
    if (link.joint >= 0) return pose * link.anchor;
  }
  return pose.translation();
}

Eigen::Isometry3d ArmChain::handPose(const Eigen::Isometry3d& root, const Eigen::VectorXd& q, Jacobian* jacobian) const {
  Eigen::Isometry3d pose = root;
  std::vector<Eigen::Vector3d> axes, anchors;
  for (const Link& link : links_) {
    pose = pose * link.from_parent;
    if (link.joint < 0) continue;
    const Eigen::Isometry3d turn =
        Eigen::Translation3d(link.anchor) * Eigen::AngleAxisd(q[link.joint] - link.reference, link.axis) * Eigen::Translation3d(-link.anchor);
    pose = pose * turn;
    if (jacobian) axes.push_back(pose.linear() * link.axis), anchors.push_back(pose * link.anchor);
  }
  const Eigen::Isometry3d hand = pose * site_in_body_;
  if (jacobian) {
    jacobian->resize(6, static_cast<Eigen::Index>(axes.size()));
    for (size_t j = 0; j < axes.size(); ++j) {
      jacobian->col(static_cast<Eigen::Index>(j)) << axes[j].cross(hand.translation() - anchors[j]), axes[j];
    }
  }
  return hand;
}

}  // namespace grab_tamp::motion
