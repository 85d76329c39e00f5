#include "grab_tamp/motion/kinematic_model.h"

#include <Eigen/Dense>

#include "grab_tamp/motion/motion_error.h"

namespace grab_tamp::motion {
namespace {

int jointId(const mjModel* model, const std::string& name) {
  const int id = mj_name2id(model, mjOBJ_JOINT, name.c_str());
  if (id < 0) throw MotionError("the model has no joint '" + name + "'");
  return id;
}

Eigen::Vector3d rotationError(const Eigen::Matrix3d& target, const Eigen::Matrix3d& current) {
  const Eigen::AngleAxisd error(target * current.transpose());
  return error.angle() * error.axis();
}

}  // namespace

Eigen::Isometry3d poseFromMujoco(const mjtNum* position, const mjtNum* rotation) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Map<const Eigen::Vector3d>(position);
  pose.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(rotation);
  return pose;
}

KinematicModel::KinematicModel(const mjModel* model, RobotSettings robot)
    : model_(model), data_(mj_makeData(model)), robot_(std::move(robot)) {
  const int n = static_cast<int>(robot_.arm_joints.size());
  lower_.resize(n);
  upper_.resize(n);
  for (int i = 0; i < n; ++i) {
    const int joint = jointId(model, robot_.arm_joints[i]);
    arm_qpos_.push_back(model->jnt_qposadr[joint]);
    arm_dofs_.push_back(model->jnt_dofadr[joint]);
    lower_[i] = model->jnt_range[2 * joint];
    upper_[i] = model->jnt_range[2 * joint + 1];
  }
  for (int i = 0; i < 3; ++i) base_qpos_[i] = model->jnt_qposadr[jointId(model, robot_.base_joints.at(i))];
  hand_site_ = mj_name2id(model, mjOBJ_SITE, robot_.hand_site.c_str());
  if (hand_site_ < 0) throw MotionError("the model has no site '" + robot_.hand_site + "'");
  rest_ = Eigen::Map<const Eigen::VectorXd>(robot_.rest_posture.data(), static_cast<Eigen::Index>(robot_.rest_posture.size()));
  if (rest_.size() != n) throw MotionError("robot.rest_posture has " + std::to_string(rest_.size()) + " values for " +
                                           std::to_string(n) + " arm joints");
  std::vector<int> joints;
  for (const auto& name : robot_.arm_joints) joints.push_back(jointId(model, name));
  chain_ = std::make_unique<ArmChain>(model, joints, hand_site_);
  mju_copy(data_->qpos, model->qpos0, model->nq);
  setArm(rest_);
}

bool KinematicModel::beyondReach(const std::vector<Eigen::Isometry3d>& poses) {
  const Eigen::Vector3d shoulder = chain_->firstAnchor(chainRoot());
  for (const auto& pose : poses)
    if ((pose.translation() - shoulder).norm() > chain_->reach()) return true;
  return false;
}

Eigen::Isometry3d KinematicModel::chainRoot() {
  mj_kinematics(model_, data_);
  const int root = chain_->rootBody();
  return poseFromMujoco(data_->xpos + 3 * root, data_->xmat + 9 * root);
}

KinematicModel::~KinematicModel() { mj_deleteData(data_); }

void KinematicModel::setWorldState(const double* qpos) { mju_copy(data_->qpos, qpos, model_->nq); }

void KinematicModel::setBase(const BasePose& base) {
  data_->qpos[base_qpos_[0]] = base.x;
  data_->qpos[base_qpos_[1]] = base.y;
  data_->qpos[base_qpos_[2]] = base.yaw;
}

BasePose KinematicModel::base() const {
  return {data_->qpos[base_qpos_[0]], data_->qpos[base_qpos_[1]], data_->qpos[base_qpos_[2]]};
}

void KinematicModel::setArm(const Eigen::VectorXd& q) {
  for (int i = 0; i < armDofs(); ++i) data_->qpos[arm_qpos_[i]] = q[i];
}

Eigen::VectorXd KinematicModel::randomArm(std::mt19937& rng) const {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Eigen::VectorXd q(armDofs());
  for (int i = 0; i < armDofs(); ++i) q[i] = lower_[i] + unit(rng) * (upper_[i] - lower_[i]);
  return q;
}

Eigen::VectorXd KinematicModel::arm() const {
  Eigen::VectorXd q(armDofs());
  for (int i = 0; i < armDofs(); ++i) q[i] = data_->qpos[arm_qpos_[i]];
  return q;
}

void KinematicModel::forward() {
  mj_kinematics(model_, data_);
  mj_comPos(model_, data_);  // the joint axes mj_jacSite reads
}

Eigen::Isometry3d KinematicModel::handPose() {
  forward();
  return poseFromMujoco(data_->site_xpos + 3 * hand_site_, data_->site_xmat + 9 * hand_site_);
}

Eigen::Isometry3d KinematicModel::handPose(const Eigen::VectorXd& q) {
  setArm(q);
  return handPose();
}

bool KinematicModel::descend(const Eigen::Isometry3d& root, const Eigen::Isometry3d& target, Eigen::VectorXd& q,
                             const IkSettings& s, bool position_only) const {
  const int n = armDofs(), rows = position_only ? 3 : 6;
  ArmChain::Jacobian full;
  for (int iteration = 0; iteration < s.max_iterations; ++iteration) {
    const Eigen::Isometry3d hand = chain_->handPose(root, q, &full);
    Eigen::VectorXd error(rows);
    error.head<3>() = target.translation() - hand.translation();
    if (!position_only) error.tail<3>() = rotationError(target.linear(), hand.linear());
    const bool orientation_ok = position_only || error.tail<3>().norm() < s.orientation_tolerance;
    if (error.head<3>().norm() < s.position_tolerance && orientation_ok) return true;
    const Eigen::MatrixXd jacobian = full.topRows(rows);
    const Eigen::MatrixXd jjt = jacobian * jacobian.transpose() + s.damping * s.damping * Eigen::MatrixXd::Identity(rows, rows);
    const Eigen::MatrixXd pseudo_inverse = jacobian.transpose() * jjt.ldlt().solve(Eigen::MatrixXd::Identity(rows, rows));
    const Eigen::VectorXd null_space = (Eigen::MatrixXd::Identity(n, n) - pseudo_inverse * jacobian) * (rest_ - q);
    q = (q + pseudo_inverse * error + s.posture_weight * null_space).cwiseMax(lower_).cwiseMin(upper_);
  }
  return false;
}

std::optional<Eigen::VectorXd> KinematicModel::solveIk(const Eigen::Isometry3d& target, const Eigen::VectorXd& seed,
                                                       const IkSettings& settings, std::mt19937& rng, bool position_only) {
  const Eigen::Isometry3d root = chainRoot();
  std::optional<Eigen::VectorXd> solution;
  for (int attempt = 0; attempt <= settings.restarts && !solution; ++attempt) {
    Eigen::VectorXd q = attempt == 0 ? seed : randomArm(rng);
    if (descend(root, target, q, settings, position_only)) solution = q;
  }
  return solution;
}

}  // namespace grab_tamp::motion
