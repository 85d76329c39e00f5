#pragma once
// The motions the action primitives are built from: drive the base to a
// standing pose, move the arm collision-free, move the hand in a straight
// line, grasp and release. Motions run on a Controller (the simulator in
// tests, the sim bridge's trajectory actions in the node); the collision
// world is refreshed from the controller's state before each.
#include <deque>
#include <functional>
#include <limits>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>

#include "grab_tamp/motion/grasp.h"
#include "grab_tamp/motion/motion_planner.h"
#include "grab_tamp/motion/trajectory.h"

namespace grab_tamp::motion {

enum class Failure { None, IkFailure, PlanningTimeout, Collision, GraspLost, PreconditionNotMet, Cancelled };
const char* toString(Failure failure);

struct Outcome {
  Outcome() = default;
  Outcome(Failure failure, std::string detail) : failure(failure), detail(std::move(detail)) {}

  Failure failure = Failure::None;
  std::string detail;
  std::string unreachable_object;  // the object no motion reached where it lies, when that is why it failed
  explicit operator bool() const { return failure == Failure::None; }
  // No reachable or plannable motion to the pose from here, and nothing
  // moved: another candidate pose may do.
  bool anotherPoseMayDo() const {
    return failure == Failure::IkFailure || failure == Failure::PlanningTimeout || failure == Failure::Collision;
  }
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual void followArm(const std::vector<std::string>& joints, const std::vector<TimedPoint>& trajectory) = 0;
  virtual void followBase(const std::vector<std::string>& joints, const std::vector<TimedPoint>& trajectory) = 0;
  virtual void followHead(const std::vector<std::string>& joints, const std::vector<TimedPoint>& trajectory) = 0;
  // Opens the fingers to `width`, releasing what they hold.
  virtual void open(double width) = 0;
  // Closes the fingers towards `width` (force-limited, they stop on what is
  // between them); the object held afterwards, or "".
  virtual std::string close(double width) = 0;
  // Drives a region's articulation (drawer, door, lid) open or closed while
  // the hand is at its front; false with a reason when it cannot.
  virtual bool articulate(const std::string& region, bool open, std::string& reason) = 0;
  // The world's state (qpos) the collision world mirrors.
  virtual std::vector<double> worldState() = 0;
};

// Thrown by a Controller whose motion was cancelled (a preempted goal).
struct MotionCancelled : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// How standingPose checks its poses. From `zone->from_pose` on, with the
// object in the zone left out (CollisionWorld::ignoreObjectsIn): the grasp
// and the lift. From `ik_only_from` on, each reached on from the one before
// and checked for the arm's links alone, not the hand or what it holds: the
// strokes that touch a vessel's floor.
struct GraspZone {
  Eigen::Vector3d centre, half_extents;
  size_t from_pose;
};
struct PoseChecks {
  const GraspZone* zone = nullptr;
  size_t ik_only_from = std::numeric_limits<size_t>::max();
};

// What a search for a standing pose met, for the reason it failed: the
// stands drawn, those where the robot stood free of the world, those within
// reach of every pose, and for each hand pose how many of the latter first
// failed there (no IK solution, or one in collision).
struct StandTally {
  int drawn = 0, free = 0, in_reach = 0;
  std::vector<int> failed_at;
  std::string describe() const;
};

class Manipulator {
 public:
  Manipulator(const mjModel* model, MotionSettings settings, Controller& controller, unsigned seed);

  // A collision-free base pose from which IK reaches every hand pose of
  // `poses`: where the base stands, else one of the last stands found, else
  // sampled behind the first pose along `heading` (the direction the hand
  // approaches in), facing it.
  std::optional<BasePose> standingPose(const std::vector<Eigen::Isometry3d>& poses, double heading,
                                       const PoseChecks& checks = {});
  // What the last standingPose met among the stands it drew.
  const StandTally& lastStandSearch() const { return stand_tally_; }
  // The failure of a search for a stand that reaches `what`, with what the last search met.
  Outcome noStandReaches(const std::string& what) const;
  Outcome driveBase(const BasePose& goal);
  // Whether the robot, its arm in the driving posture, stands free of the world at `base`.
  bool standsFree(const BasePose& base);
  Outcome moveArmTo(const Eigen::VectorXd& goal);
  Outcome moveArmToPose(const Eigen::Isometry3d& hand);
  // To `from`, in a configuration from which the straight hand motion to `to` is continuous.
  Outcome moveArmBeforeStraight(const Eigen::Isometry3d& from, const Eigen::Isometry3d& to);
  // Straight hand motion to `to` through IK steps a centimetre apart. Checked:
  // no step may bring an arm link short of the hand into the world
  // (CollisionWorld::armLinkContact). UntilBlocked: it stops short before the
  // first step that would. Unchecked: out of a start in collision. From a
  // start where an arm link is already in contact, every way is unchecked.
  enum class Way { Checked, UntilBlocked, Unchecked };
  Outcome moveHandStraight(const Eigen::Isometry3d& to, Way way = Way::Checked);
  // Straight joint-space motion, checked densely for collisions.
  Outcome moveArmDirect(const Eigen::VectorXd& goal);
  // Stands where it can, grasps by the first reachable candidate, lifts.
  // Failing to reach it, the outcome names the object as unreachable.
  Outcome pick(const core::ObjectEvidence& object);
  // Lowers the held object so its bottom reaches `bottom`, releases it, retreats.
  Outcome place(const Eigen::Vector3d& bottom);
  // Puts the held object back where it was picked from.
  Outcome placeBack();
  // Takes the held object through `poses` (of the object, as perceived when
  // picked): stands where every pose is reachable, plans to the first, then
  // moves straight in joint space (collision-checked) from pose to pose.
  // The stand must also reach `also_reachable`, poses of later strokes.
  Outcome carry(const std::vector<Eigen::Isometry3d>& poses, const std::vector<Eigen::Isometry3d>& also_reachable = {});
  // Straight hand motion that takes the held object to `pose`, where the
  // hand and the object may touch: the stroke of a stirrer to a vessel's floor.
  Outcome stroke(const Eigen::Isometry3d& pose, Way way = Way::Checked);
  // Back along the last straight hand motion in joint space, the way it went.
  Outcome retraceStroke();
  // Takes the held object to `from` in an arm configuration from which a
  // stroke to `to` keeps the arm's links clear, where one exists.
  Outcome readyForStroke(const Eigen::Isometry3d& from, const Eigen::Isometry3d& to);
  // Opens the fingers where the hand is and backs off `distance` the way the grasp came in (or up).
  Outcome release(double distance);
  // Drives a region's articulation with the hand at `front` (a point the
  // hand reaches horizontally, away from the base).
  Outcome articulate(const std::string& region, const Eigen::Vector3d& front, bool open);

  // Where the base stands now, by the world's state.
  BasePose basePose();
  const std::string& held() const { return held_; }
  // What was perceived of the held object, and its pose then (upright at
  // the perceived centre, turned by the perceived yaw).
  const core::ObjectEvidence& heldEvidence() const { return held_evidence_; }
  Eigen::Isometry3d heldPoseAtGrasp() const;
  // The hand in the held object's frame.
  const Eigen::Isometry3d& handInObject() const { return hand_in_object_; }
  // The held object's pose now, by the arm's kinematics.
  Eigen::Isometry3d heldPoseNow();
  // Takes what `seen`, a view of the held object now, shows along its axis
  // when that is more than was known: a longer object (the ends move, and
  // the object's frame with their middle), or which end is thin. False
  // when it shows nothing new.
  bool refineHeld(const core::ObjectEvidence& seen);
  // Holds the object up at `point`, level, its length square to the way
  // from the robot to the point, either way round: carried as it was
  // grasped, it may point along the robot's heading, and the head behind it
  // would see it end-on.
  Outcome holdUpAcrossTheView(const Eigen::Vector3d& point);
  // Where the last object let go was, by the arm's own kinematics at the
  // release: its centre, as it was perceived in the hand.
  const Eigen::Vector3d& releasedAt() const { return released_at_; }
  // How many times the hand has let go of something it had lifted: not
  // of an object a failed lift left where it stood.
  int putDowns() const { return put_downs_; }
  // Back to where a failed motion can be tried afresh: out of any contact,
  // the arm in its driving posture, the base backed off, the stands that
  // served before forgotten (one of them just failed). Announced as phase
  // "recover (why)".
  void recover(const std::string& why);
  // Called with the name of each phase as it starts (approach, grasp, lift, ...).
  void onPhase(std::function<void(const std::string&)> callback) { phase_ = std::move(callback); }

 private:
  Outcome reachAndGrasp(const core::ObjectEvidence& object);
  void sync();
  void phase(const std::string& name) const;
  // A collision-free IK solution, tried from `seed`, the rest posture, then random postures.
  Eigen::VectorXd ikSeed(int attempt, const Eigen::VectorXd& first);
  std::optional<Eigen::VectorXd> freeIk(const Eigen::Isometry3d& hand, const Eigen::VectorXd& seed);
  Eigen::VectorXd drivingPosture(const Eigen::VectorXd& arm) const;
  Eigen::VectorXd withinLimits(const Eigen::VectorXd& q) const;
  // Out of a contact the arm stands in (within the collision margin): the hand
  // moves out of it, or the joints turn a little; nothing when it is free.
  void escapeCollision();
  // The free configuration nearest `arm` of a few sampled within a small turn
  // of each joint, wider turns only when no small one is free.
  std::optional<Eigen::VectorXd> freeArmNear(const Eigen::VectorXd& arm);
  // Into the driving posture; backs the base off first where the posture touches something.
  Outcome tuckArm();
  // Whether `tuck` is free at `base`, and a little ahead of it. Leaves the mirror's arm at `tuck`.
  bool tuckFits(const BasePose& base, const Eigen::VectorXd& tuck);
  IkSettings continuousIk() const;
  void followBasePath(const std::vector<BasePose>& poses);
  std::optional<BasePose> freeBaseNear(const BasePose& base);
  // Moves the base to freeBaseNear its pose; whether there was one.
  bool edgeBaseOut();
  // Drives straight back to the first of kBackOffs where `fits` holds and
  // the base can go; whether it moved.
  bool backOff(const std::function<bool(const BasePose&)>& fits);
  // Moves the hand, turned as it is, up to the carrying height; whether it went.
  bool raiseHand();
  // The carrying posture: the hand above the base, or straight up from
  // where it is, free where the robot stands and reachable from `arm`.
  void chooseCarryPosture();
  // Whether the arm can move from `from` to `to` where the robot stands.
  bool armGoesFromTo(const Eigen::VectorXd& from, const Eigen::VectorXd& to);
  bool withinReach(const Eigen::Isometry3d& pose);
  bool reachableFromHere(const std::vector<Eigen::Isometry3d>& poses, const PoseChecks& checks, StandTally* tally = nullptr);
  bool outOfTheWay(const BasePose& base) const;
  std::optional<BasePose> rememberedStand(const std::vector<Eigen::Isometry3d>& poses, const PoseChecks& checks);
  void remember(const BasePose& stand);
  Outcome standAndReach(const std::vector<Eigen::Isometry3d>& hands, double heading,
                        size_t ik_only_from = std::numeric_limits<size_t>::max());
  Outcome followArmPath(const std::vector<Eigen::VectorXd>& waypoints, double speed_fraction);
  // The IK steps of moveHandStraight from `start` (appended to `waypoints`,
  // which hold it), nothing moved; fails where it would.
  Outcome straightSteps(const Eigen::Isometry3d& to, Way way, std::vector<Eigen::VectorXd>& waypoints);

  MotionSettings settings_;
  GraspSettings grasps_;
  Controller& controller_;
  std::unique_ptr<KinematicModel> kinematics_;
  std::unique_ptr<CollisionWorld> collisions_;
  std::unique_ptr<MotionPlanner> planner_;
  std::mt19937 rng_;
  std::string held_;
  core::ObjectEvidence held_evidence_;
  double held_height_ = 0;       // from the object's bottom to the hand site
  Eigen::Isometry3d grasp_hand_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d hand_in_object_ = Eigen::Isometry3d::Identity();
  std::vector<Eigen::VectorXd> last_straight_;  // the arm's steps of the last straight hand motion
  StandTally stand_tally_;
  Eigen::Vector3d way_in_ = Eigen::Vector3d::UnitX();  // the grasp's way in, in the hand's frame: a release backs out along it
  Eigen::Vector3d released_at_ = Eigen::Vector3d::Zero();
  bool lifted_ = false;  // the held object was lifted where it was grasped
  int put_downs_ = 0;
  std::function<void(const std::string&)> phase_;
  std::optional<Eigen::VectorXd> carry_posture_;  // how the arm holds what it carries while the base drives
  std::deque<BasePose> stands_;  // the latest stands found, newest first
  // Stands the base found no way to from where it stood (a pocket between
  // furniture): not drawn again until the base has driven somewhere.
  std::vector<BasePose> out_of_the_way_;
  bool escaping_ = false;  // rising out of a start in collision, once
};

}  // namespace grab_tamp::motion
