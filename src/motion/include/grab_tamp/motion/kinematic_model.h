#pragma once
// The robot's kinematics from the MuJoCo model itself: forward kinematics is
// mj_kinematics on a private mjData that mirrors the world's state, and IK
// is damped least squares on the Jacobian of the arm's chain (ArmChain, read
// from the same model), within joint limits, with random restarts and a pull
// towards a rest posture.
#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <random>
#include <vector>

#include "grab_tamp/motion/arm_chain.h"
#include "grab_tamp/motion/motion_settings.h"

namespace grab_tamp::motion {

struct BasePose {
  double x = 0, y = 0, yaw = 0;
};

// A pose in MuJoCo's layout: a position and a row-major rotation matrix.
Eigen::Isometry3d poseFromMujoco(const mjtNum* position, const mjtNum* rotation);

class KinematicModel {
 public:
  // Throws MotionError naming a joint or site the model lacks.
  KinematicModel(const mjModel* model, RobotSettings robot);
  ~KinematicModel();
  KinematicModel(const KinematicModel&) = delete;
  KinematicModel& operator=(const KinematicModel&) = delete;

  const mjModel* model() const { return model_; }
  mjData* data() { return data_; }
  int armDofs() const { return static_cast<int>(arm_qpos_.size()); }
  const Eigen::VectorXd& lowerLimits() const { return lower_; }
  const Eigen::VectorXd& upperLimits() const { return upper_; }
  const Eigen::VectorXd& restPosture() const { return rest_; }
  const RobotSettings& robot() const { return robot_; }
  // Whether no arm configuration can put the hand at one of `poses`: it lies
  // farther from the first arm joint than the chain's links reach at full stretch.
  bool beyondReach(const std::vector<Eigen::Isometry3d>& poses);

  // Mirrors the world's whole state (qpos of size model->nq).
  void setWorldState(const double* qpos);
  void setBase(const BasePose& base);
  BasePose base() const;
  void setArm(const Eigen::VectorXd& q);
  Eigen::VectorXd arm() const;
  // An arm configuration drawn uniformly within the joint limits.
  Eigen::VectorXd randomArm(std::mt19937& rng) const;
  // Recomputes every body, geom and site pose of the mirror.
  void forward();

  // The hand site's pose in the world for the mirror's configuration.
  Eigen::Isometry3d handPose();
  Eigen::Isometry3d handPose(const Eigen::VectorXd& q);

  // An arm configuration putting the hand at `target` (position within the
  // tolerance, and orientation unless `position_only`), from `seed` first and
  // then from random configurations. The mirror keeps its arm unchanged.
  std::optional<Eigen::VectorXd> solveIk(const Eigen::Isometry3d& target, const Eigen::VectorXd& seed,
                                         const IkSettings& settings, std::mt19937& rng, bool position_only = false);

 private:
  Eigen::Isometry3d chainRoot();
  bool descend(const Eigen::Isometry3d& root, const Eigen::Isometry3d& target, Eigen::VectorXd& q, const IkSettings& settings,
               bool position_only) const;

  const mjModel* model_;
  mjData* data_;
  RobotSettings robot_;
  std::vector<int> arm_qpos_, arm_dofs_;
  int base_qpos_[3] = {0, 0, 0};
  int hand_site_ = -1;
  std::unique_ptr<ArmChain> chain_;
  Eigen::VectorXd lower_, upper_, rest_;
};

}  // namespace grab_tamp::motion
