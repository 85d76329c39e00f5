#include "grab_tamp/motion/manipulator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>

#include "grab_tamp/motion/held_object.h"

namespace grab_tamp::motion {
namespace {

constexpr double kStraightStep = 0.01;  // metres between IK steps of a straight hand motion
constexpr double kStraightTurn = 0.05;  // radians the hand turns between them at most
constexpr double kMaxStraightJump = 0.2;  // radians any joint may turn between two of them
constexpr double kLift = 0.12;          // how high a picked object is lifted
const double kArticulationStandoffs[] = {0.5, 1.0, 1.5};  // approach lengths the hand stops short of a front
const double kLowerings[] = {kLift, kLift / 2};  // how far a placed object comes down to its release
const double kReleaseClearances[] = {0.005, 0.015, 0.03};  // metres above its support an object is let go
constexpr double kTimeStep = 0.02;      // seconds between trajectory points
constexpr double kCloseEnough = 1e-3;   // a standing pose this near needs no drive
constexpr double kOutOfTheWayRadius = 0.3;  // metres around a stand the base found no way to
constexpr double kPastLimit = 0.05;     // radians past a joint limit that count as at it
constexpr int kStandingSamples = 120;  // collision-free stands whose reach is checked,
constexpr int kStandingDraws = 1500;   // of at most this many drawn: most land in the fixtures
constexpr size_t kRememberedStands = 8;  // the latest stands found, tried before any drawn
constexpr int kStandAttempts = 3;      // stands chosen again after the base stopped off its goal
constexpr int kGoalAttempts = 3;       // arm configurations tried for one hand pose when planning times out
constexpr double kReachMargin = 0.04;   // metres of reach a stand keeps in hand beyond every pose
constexpr double kEscape = 0.05;       // how far the hand moves out of a start in collision
constexpr double kNudge = 0.02;        // steps of the search for a free base pose next to a stuck one
const double kArmNudges[] = {0.1, 0.25, 0.5};  // radians per joint: the search for a free arm configuration next to a stuck one
constexpr int kArmNudgeSamples = 40;           // per spread
constexpr int kFreeIkAttempts = 3;     // IK from the given seed, the rest posture, a random one
constexpr int kClearLinkIkAttempts = 12;  // the same, then more random ones: a stroke's end with the elbow up
// Where the hand of a driving robot holds what it carries, in the base's
// frame, the first that is free: drawn in high, or further out where a wide
// object or the hand's turn would touch the head; never so low that what
// hangs from the hand meets a counter. Last, straight up from where the
// hand lifted it.
const Eigen::Vector3d kCarriedHands[] = {{0.35, 0.0, 1.15}, {0.45, 0.0, 1.15}, {0.55, 0.0, 1.15}, {0.65, 0.0, 1.15},
                                         {0.45, 0.0, 1.25}, {0.55, 0.0, 1.25}, {0.65, 0.0, 1.25}};
// A stick (a spoon, a stirrer) is also carried turned about the vertical by
// these: one picked from a drawer across the robot's heading may have no arm
// configuration that holds it ahead unturned. A vessel is carried as picked.
const double kStickTurns[] = {0.0, M_PI / 2, -M_PI / 2, M_PI};
// Close to a counter the rest posture's hand (0.94 m) is in it: the base
// first backs off by one of these (metres) to tuck the arm. A tuck that
// would touch something were the base this much further forward counts as
// touching: the arm ends a little off its posture.
const double kBackOffs[] = {0.1, 0.2, 0.3};
constexpr double kTuckClearance = 0.03;
// The fingers close this far under the perceived width: they press the
// object and centre a thin one between them, but a thin wall, squeezed harder,
// lets the pads through.
constexpr double kSqueeze = 0.01;
constexpr double kAcrossTheView = 0.35;     // radians off square to the view that a held object counts as across it
constexpr double kHeldAxisTolerance = 0.35;  // radians between a view's length and the held object's axis
constexpr double kLongerBy = 3.0;       // standard deviations by which a view of the held object must be longer to count
constexpr double kNear = 0.02;          // slack around a perceived box that still counts as the object
// Standing poses: this far behind the hand's first pose (m), this far to
// either side, headings spread by this much (rad).
constexpr double kStandMin = 0.3, kStandMax = 0.8, kStandLateral = 0.25, kStandTurn = 0.3;

double headingOf(const Eigen::Vector3d& direction) { return std::atan2(direction.y(), direction.x()); }
BasePose ahead(const BasePose& base, double distance) {
  return {base.x + distance * std::cos(base.yaw), base.y + distance * std::sin(base.yaw), base.yaw};
}

Outcome failed(Failure failure, std::string detail) { return {failure, std::move(detail)}; }

}  // namespace

const char* toString(Failure failure) {
  switch (failure) {
    case Failure::None: return "none";
    case Failure::IkFailure: return "IK failure";
    case Failure::PlanningTimeout: return "planning timeout";
    case Failure::Collision: return "collision";
    case Failure::GraspLost: return "grasp lost";
    case Failure::PreconditionNotMet: return "precondition not met in the world";
    case Failure::Cancelled: return "cancelled";
  }
  return "?";
}

Manipulator::Manipulator(const mjModel* model, MotionSettings settings, Controller& controller, unsigned seed)
    : settings_(std::move(settings)), controller_(controller),
      kinematics_(std::make_unique<KinematicModel>(model, settings_.robot)), rng_(seed) {
  sync();
  collisions_ = std::make_unique<CollisionWorld>(*kinematics_, settings_.planning.collision_margin);
  planner_ = std::make_unique<MotionPlanner>(*kinematics_, *collisions_, settings_.planning);
  sync();
}

void Manipulator::sync() {
  const std::vector<double> state = controller_.worldState();
  kinematics_->setWorldState(state.data());
  if (collisions_) collisions_->refreshWorld();
}

void Manipulator::phase(const std::string& name) const {
  if (phase_) phase_(name);
}

// The seed of IK attempt `attempt`: `first`, the rest posture, then random ones.
Eigen::VectorXd Manipulator::ikSeed(int attempt, const Eigen::VectorXd& first) {
  return attempt == 0 ? first : attempt == 1 ? kinematics_->restPosture() : kinematics_->randomArm(rng_);
}

std::optional<Eigen::VectorXd> Manipulator::freeIk(const Eigen::Isometry3d& hand, const Eigen::VectorXd& seed) {
  for (int attempt = 0; attempt < kFreeIkAttempts; ++attempt) {
    const auto q = kinematics_->solveIk(hand, ikSeed(attempt, seed), settings_.ik, rng_);
    if (q && !collisions_->armInCollision(*q)) return q;
  }
  return std::nullopt;
}

// Not at the edge of the arm's reach, where the arm is stretched straight
// and straight hand motions stall: the pose a little further out is
// reachable too.
bool Manipulator::withinReach(const Eigen::Isometry3d& pose) {
  const BasePose base = kinematics_->base();
  Eigen::Vector3d out = pose.translation() - Eigen::Vector3d(base.x, base.y, pose.translation().z());
  if (out.norm() < 1e-6) return true;
  Eigen::Isometry3d further = pose;
  further.translation() += kReachMargin * out.normalized();
  return kinematics_->solveIk(further, kinematics_->restPosture(), settings_.ik, rng_).has_value();
}

std::string StandTally::describe() const {
  std::string text = std::to_string(drawn) + " stands drawn, " + std::to_string(free) +
                     " free of the world in the driving posture, " + std::to_string(in_reach) + " within reach of every pose";
  for (size_t i = 0; i < failed_at.size(); ++i)
    if (failed_at[i] > 0)
      text += ", " + std::to_string(failed_at[i]) + " failing first at pose " + std::to_string(i + 1) + " of " +
              std::to_string(failed_at.size());
  return text;
}

bool Manipulator::reachableFromHere(const std::vector<Eigen::Isometry3d>& poses, const PoseChecks& checks, StandTally* tally) {
  if (kinematics_->beyondReach(poses)) return false;  // most stands fail here, before any IK
  if (tally) ++tally->in_reach;
  bool reachable = true;
  Eigen::VectorXd previous = kinematics_->restPosture();
  for (size_t i = 0; i < poses.size() && reachable; ++i) {
    if (checks.zone && i == checks.zone->from_pose) collisions_->ignoreObjectsIn(checks.zone->centre, checks.zone->half_extents);
    // A pose reached on from the one before, as a stroke into a vessel is:
    // the hand may touch there, the rest of the arm may not.
    const auto q = i < checks.ik_only_from ? freeIk(poses[i], kinematics_->restPosture())
                                           : kinematics_->solveIk(poses[i], previous, continuousIk(), rng_);
    reachable = q && (i < checks.ik_only_from || collisions_->armLinkContact(*q).first.empty()) && withinReach(poses[i]);
    if (q) previous = *q;
    if (!reachable && tally) ++tally->failed_at[i];
  }
  if (checks.zone) collisions_->stopIgnoring();
  return reachable;
}

std::optional<BasePose> Manipulator::standingPose(const std::vector<Eigen::Isometry3d>& poses, double heading,
                                                 const PoseChecks& checks) {
  sync();
  stand_tally_ = StandTally{0, 0, 0, std::vector<int>(poses.size(), 0)};
  const BasePose kept = kinematics_->base();
  const Eigen::VectorXd arm = kinematics_->arm();
  const bool here = reachableFromHere(poses, checks);  // no drive when the base already stands well
  kinematics_->setArm(arm);
  if (here) return kept;
  std::optional<BasePose> found = rememberedStand(poses, checks);
  const Eigen::Vector3d point = poses.front().translation();
  std::uniform_real_distribution<double> distance(kStandMin, kStandMax), lateral(-kStandLateral, kStandLateral);
  std::uniform_real_distribution<double> anywhere(-M_PI, M_PI);
  std::normal_distribution<double> turn(0.0, kStandTurn);
  const Eigen::VectorXd driving = drivingPosture(arm);
  // Half the draws behind the hand's heading, half from all round (a
  // heading along the counter leaves no room behind it), facing the point.
  while (stand_tally_.drawn < kStandingDraws && stand_tally_.free < kStandingSamples && !found) {
    const int draw = stand_tally_.drawn++;
    const double a = draw % 2 ? anywhere(rng_) : heading + turn(rng_), d = distance(rng_), side = lateral(rng_);
    const BasePose base{point.x() - d * std::cos(a) - side * std::sin(a), point.y() - d * std::sin(a) + side * std::cos(a),
                        std::remainder(a + turn(rng_), 2 * M_PI)};
    kinematics_->setBase(base);
    if (outOfTheWay(base) || collisions_->armInCollision(driving)) continue;
    ++stand_tally_.free;
    if (reachableFromHere(poses, checks, &stand_tally_)) found = base;
  }
  kinematics_->setBase(kept);
  kinematics_->setArm(arm);
  if (found) remember(*found);
  return found;
}

// A stand that served one motion often serves the next at the same place:
// putting back what was picked, pouring where the last pour was.
std::optional<BasePose> Manipulator::rememberedStand(const std::vector<Eigen::Isometry3d>& poses, const PoseChecks& checks) {
  const Eigen::VectorXd driving = drivingPosture(kinematics_->arm());
  for (const BasePose& stand : stands_) {
    if (outOfTheWay(stand)) continue;
    kinematics_->setBase(stand);
    if (!collisions_->armInCollision(driving) && reachableFromHere(poses, checks)) return stand;
  }
  return std::nullopt;
}

bool Manipulator::outOfTheWay(const BasePose& base) const {
  return std::any_of(out_of_the_way_.begin(), out_of_the_way_.end(), [&](const BasePose& stand) {
    return std::hypot(stand.x - base.x, stand.y - base.y) < kOutOfTheWayRadius;
  });
}

void Manipulator::remember(const BasePose& stand) {
  auto same = [&](const BasePose& other) {
    return std::hypot(other.x - stand.x, other.y - stand.y) + std::abs(other.yaw - stand.yaw) < kCloseEnough;
  };
  stands_.erase(std::remove_if(stands_.begin(), stands_.end(), same), stands_.end());
  stands_.push_front(stand);
  if (stands_.size() > kRememberedStands) stands_.pop_back();
}

// An empty hand drives tucked in at the rest posture; a full one with the
// hand drawn in above the base, keeping the object as it was lifted. The
// posture is in the base's frame, the same wherever the base stands.
Eigen::VectorXd Manipulator::drivingPosture(const Eigen::VectorXd& arm) const {
  if (held_.empty()) return kinematics_->restPosture();
  return carry_posture_ ? *carry_posture_ : arm;
}

bool Manipulator::tuckFits(const BasePose& base, const Eigen::VectorXd& tuck) {
  kinematics_->setBase(ahead(base, kTuckClearance));
  const bool fits = !collisions_->armInCollision(tuck);
  kinematics_->setBase(base);
  return fits && !collisions_->armInCollision(tuck);
}

Outcome Manipulator::tuckArm() {
  escapeCollision();  // the base cannot back off with an arm that touches something
  sync();
  const Eigen::VectorXd arm = kinematics_->arm(), tuck = drivingPosture(arm);
  const BasePose base = kinematics_->base();
  const bool tuck_fits_here = tuckFits(base, tuck);
  kinematics_->setArm(arm);
  const auto fits = [&](const BasePose& behind) { return tuckFits(behind, tuck); };
  // A hand down at a drawer cannot back out with the base: up out of it first.
  if (!tuck_fits_here && !backOff(fits) && raiseHand()) backOff(fits);
  return moveArmTo(tuck);
}

void Manipulator::recover(const std::string& why) {
  phase("recover (" + why + ")");
  stands_.clear();
  // Where even these fail, the next try says why.
  if (!tuckArm()) return;
  // From where the robot stood, the same motions would be sought again.
  sync();
  const Eigen::VectorXd tuck = drivingPosture(kinematics_->arm());
  backOff([&](const BasePose& behind) { return tuckFits(behind, tuck); });
}

bool Manipulator::raiseHand() {
  sync();
  Eigen::Isometry3d raised = kinematics_->handPose(kinematics_->arm());
  if (raised.translation().z() >= kCarriedHands[0].z()) return false;
  raised.translation().z() = kCarriedHands[0].z();
  return static_cast<bool>(moveArmToPose(raised));
}

bool Manipulator::backOff(const std::function<bool(const BasePose&)>& fits) {
  const BasePose base = kinematics_->base();
  const Eigen::VectorXd arm = kinematics_->arm();
  for (const double back : kBackOffs) {
    const BasePose behind = ahead(base, -back);
    const bool fits_behind = fits(behind);
    kinematics_->setBase(base);
    kinematics_->setArm(arm);
    if (!fits_behind) continue;
    const BasePath path = planner_->planBase(behind, BaseBounds{});
    if (path.status != PlanStatus::Solved) continue;
    followBasePath(path.waypoints);
    sync();
    return true;
  }
  return false;
}

// Free where the robot stands if it can be, else free of the robot itself:
// the tuck backs off from what it touches here, and each stand is checked with it.
void Manipulator::chooseCarryPosture() {
  sync();
  const BasePose base = kinematics_->base();
  const Eigen::VectorXd arm = kinematics_->arm();
  Eigen::Isometry3d carried = kinematics_->handPose(arm);
  std::vector<Eigen::Vector3d> hands;
  for (const Eigen::Vector3d& hand : kCarriedHands)
    hands.push_back(Eigen::Vector3d(base.x, base.y, 0) + Eigen::AngleAxisd(base.yaw, Eigen::Vector3d::UnitZ()) * hand);
  hands.emplace_back(carried.translation().x(), carried.translation().y(), kCarriedHands[0].z());  // straight up from here
  std::optional<Eigen::VectorXd> touching_the_world;
  carry_posture_.reset();
  const Eigen::Matrix3d lifted = carried.linear();
  const size_t turns = isElongated(held_evidence_) ? std::size(kStickTurns) : 1;
  for (size_t turn = 0; turn < turns && !carry_posture_; ++turn) {
    carried.linear() = Eigen::AngleAxisd(kStickTurns[turn], Eigen::Vector3d::UnitZ()) * lifted;
    for (const Eigen::Vector3d& hand : hands) {
      carried.translation() = hand;
      if ((carry_posture_ = freeIk(carried, arm)) && armGoesFromTo(arm, *carry_posture_)) break;
      carry_posture_.reset();
      if (touching_the_world) continue;
      const auto q = kinematics_->solveIk(carried, arm, settings_.ik, rng_);
      if (q && !collisions_->armTouchesItself(*q)) touching_the_world = q;
    }
  }
  if (!carry_posture_) carry_posture_ = touching_the_world;
  kinematics_->setArm(arm);
}

// A free configuration may lie in a pocket of free space the arm cannot
// reach, a joint at its limit with the held object tucked in behind it.
bool Manipulator::armGoesFromTo(const Eigen::VectorXd& from, const Eigen::VectorXd& to) {
  return planner_->denselyFree({from, to}) || planner_->planArm(from, to).status == PlanStatus::Solved;
}

Outcome Manipulator::driveBase(const BasePose& goal) {
  sync();
  const BasePose start = kinematics_->base();
  if (std::hypot(goal.x - start.x, goal.y - start.y) + std::abs(goal.yaw - start.yaw) < kCloseEnough) return {};
  const Outcome tucked = tuckArm();
  if (!tucked) return tucked;
  BasePath path = planner_->planBase(goal, BaseBounds{});
  // Stopped within the margin of a fixture: edge out to the nearest free pose first.
  if (path.status == PlanStatus::StartInCollision && edgeBaseOut()) path = planner_->planBase(goal, BaseBounds{});
  // Boxed in where it stands, a hand over an open drawer's side: straight back first.
  if (path.status == PlanStatus::Timeout && backOff([](const BasePose&) { return true; }))
    path = planner_->planBase(goal, BaseBounds{});
  if (path.status == PlanStatus::GoalInCollision) {
    // The tuck ends a little off its posture, which may touch at the goal
    // what the posture did not: the nearest free pose next to it will do.
    if (const auto free = freeBaseNear(goal)) path = planner_->planBase(*free, BaseBounds{});
  }
  if (path.status == PlanStatus::Timeout) out_of_the_way_.push_back(goal);
  if (path.status != PlanStatus::Solved)
    return failed(path.status == PlanStatus::Timeout ? Failure::PlanningTimeout : Failure::Collision,
                  std::string("base: ") + toString(path.status) + " " + path.detail);
  followBasePath(path.waypoints);
  out_of_the_way_.clear();
  // Stopped a little off its goal, within the margin of a fixture: every
  // arm motion from here would start in collision.
  sync();
  if (collisions_->inCollision()) edgeBaseOut();
  return {};
}

bool Manipulator::standsFree(const BasePose& base) {
  sync();
  const BasePose mirrored = kinematics_->base();
  const Eigen::VectorXd arm = kinematics_->arm();
  kinematics_->setBase(base);
  const bool free = !collisions_->armInCollision(drivingPosture(arm));
  kinematics_->setBase(mirrored);
  kinematics_->setArm(arm);
  return free;
}

bool Manipulator::edgeBaseOut() {
  const auto free = freeBaseNear(kinematics_->base());
  if (!free) return false;
  followBasePath({kinematics_->base(), *free});
  sync();
  return true;
}

void Manipulator::followBasePath(const std::vector<BasePose>& poses) {
  std::vector<Eigen::VectorXd> waypoints;
  for (const auto& pose : poses) waypoints.push_back(Eigen::Vector3d(pose.x, pose.y, pose.yaw));
  controller_.followBase(settings_.robot.base_joints, timeParameterize(waypoints, settings_.limits.base_velocity,
                                                                       settings_.limits.base_acceleration, kTimeStep));
}

std::optional<BasePose> Manipulator::freeBaseNear(const BasePose& base) {
  const Eigen::VectorXd arm = kinematics_->arm();
  const BasePose mirrored = kinematics_->base();
  std::optional<BasePose> found;
  for (double radius = kNudge; radius <= 3 * kNudge + 1e-9 && !found; radius += kNudge)
    for (int k = 0; k < 8 && !found; ++k) {
      const BasePose nudged{base.x + radius * std::cos(M_PI * k / 4), base.y + radius * std::sin(M_PI * k / 4), base.yaw};
      kinematics_->setBase(nudged);
      if (!collisions_->armInCollision(arm)) found = nudged;
    }
  kinematics_->setBase(mirrored);
  kinematics_->setArm(arm);
  return found;
}

std::optional<Eigen::VectorXd> Manipulator::freeArmNear(const Eigen::VectorXd& arm) {
  std::optional<Eigen::VectorXd> nearest;
  for (const double spread : kArmNudges) {
    std::uniform_real_distribution<double> turn(-spread, spread);
    for (int sample = 0; sample < kArmNudgeSamples; ++sample) {
      Eigen::VectorXd q = arm;
      for (int i = 0; i < q.size(); ++i) q[i] += turn(rng_);
      q = withinLimits(q);
      if ((!nearest || (q - arm).norm() < (*nearest - arm).norm()) && !collisions_->armInCollision(q)) nearest = q;
    }
    if (nearest) break;
  }
  kinematics_->setArm(arm);
  return nearest;
}

Eigen::VectorXd Manipulator::withinLimits(const Eigen::VectorXd& q) const {
  return q.cwiseMax(kinematics_->lowerLimits()).cwiseMin(kinematics_->upperLimits());
}

void Manipulator::escapeCollision() {
  sync();
  const Eigen::VectorXd start = withinLimits(kinematics_->arm());
  if (!collisions_->armInCollision(start)) return;
  // The base stopped within the margin of something (an open drawer's
  // front at the torso): it edges out, arm and all.
  if (edgeBaseOut()) return;
  // Within the margin of something (a rim just let go of, a cabinet
  // overhead): out of it, up, down or back towards the base.
  const BasePose base = kinematics_->base();
  const Eigen::Isometry3d hand = kinematics_->handPose(start);
  const Eigen::Vector3d back = -Eigen::Vector3d(std::cos(base.yaw), std::sin(base.yaw), 0.0);
  for (const Eigen::Vector3d& away : {Eigen::Vector3d(Eigen::Vector3d::UnitZ()), Eigen::Vector3d(-Eigen::Vector3d::UnitZ()), back}) {
    Eigen::Isometry3d out = hand;
    out.translation() += kEscape * away;
    const bool moved_out = static_cast<bool>(moveHandStraight(out, Way::Unchecked));
    sync();
    if (moved_out && !collisions_->armInCollision(withinLimits(kinematics_->arm()))) return;
  }
  // Within the margin of its own links (a wrist bent tight): a small turn of the joints out of it.
  const Eigen::VectorXd now = withinLimits(kinematics_->arm());
  if (collisions_->armInCollision(now))
    if (const auto free = freeArmNear(now)) followArmPath({now, *free}, 1.0);
}

Outcome Manipulator::moveArmTo(const Eigen::VectorXd& wanted) {
  sync();
  // Pushed by a contact, a joint may stand a hair past its limit (and so may
  // a posture taken from the arm): the planner works within them.
  const Eigen::VectorXd start = withinLimits(kinematics_->arm()), goal = withinLimits(wanted);
  if ((goal - wanted).cwiseAbs().maxCoeff() > kPastLimit)
    return failed(Failure::IkFailure, "arm: the goal lies past the joint limits");
  if ((goal - start).cwiseAbs().maxCoeff() < kCloseEnough) return {};
  JointPath path = planner_->planArm(start, goal);
  if (path.status == PlanStatus::StartInCollision && !escaping_) {
    escaping_ = true;
    escapeCollision();
    const Outcome moved = moveArmTo(goal);  // once: no escape from the escape
    escaping_ = false;
    return moved;
  }
  if (path.status != PlanStatus::Solved)
    return failed(path.status == PlanStatus::Timeout ? Failure::PlanningTimeout : Failure::Collision,
                  std::string("arm: ") + toString(path.status) + " " + path.detail);
  return followArmPath(path.waypoints, 1.0);
}

Outcome Manipulator::followArmPath(const std::vector<Eigen::VectorXd>& waypoints, double speed_fraction) {
  controller_.followArm(settings_.robot.arm_joints,
                        timeParameterize(waypoints, settings_.limits.max_velocity * speed_fraction,
                                         settings_.limits.max_acceleration * speed_fraction, kTimeStep));
  return {};
}

Outcome Manipulator::moveArmDirect(const Eigen::VectorXd& goal) {
  sync();
  const std::vector<Eigen::VectorXd> line{kinematics_->arm(), goal};
  if (collisions_->armInCollision(goal)) {
    const auto [a, b] = collisions_->firstContact();
    return failed(Failure::Collision, "arm: goal in collision: " + a + " touches " + b);
  }
  if (!planner_->denselyFree(line)) return moveArmTo(goal);  // the straight line clips something: plan around it
  return followArmPath(line, 1.0);
}

Outcome Manipulator::moveArmToPose(const Eigen::Isometry3d& hand) {
  sync();
  // A pose has many arm configurations; one the planner cannot reach in
  // time may lie behind an obstacle that another avoids.
  Outcome moved = failed(Failure::IkFailure, "no collision-free arm configuration reaches the hand pose");
  for (int attempt = 0; attempt < kGoalAttempts && (attempt == 0 || moved.failure == Failure::PlanningTimeout); ++attempt) {
    const auto q = freeIk(hand, attempt == 0 ? kinematics_->arm() : kinematics_->randomArm(rng_));
    if (!q) return moved;
    moved = moveArmDirect(*q);
  }
  return moved;
}

// IK from the seed alone: a random restart would be a jump of the arm.
IkSettings Manipulator::continuousIk() const {
  IkSettings continuous = settings_.ik;
  continuous.restarts = 0;
  return continuous;
}

Outcome Manipulator::moveArmBeforeStraight(const Eigen::Isometry3d& from, const Eigen::Isometry3d& to) {
  sync();
  // The arm's links clear at `to`, so that the straight motion may get there;
  // the configuration at `from` solved from that one, so that the motion
  // stays in one branch of the arm's solutions, and the steps between them
  // tried before the arm goes: a joint limit on the way breaks the branch.
  const Eigen::VectorXd now = kinematics_->arm();
  for (int attempt = 0; attempt < kClearLinkIkAttempts; ++attempt) {
    const auto end = kinematics_->solveIk(to, ikSeed(attempt, now), settings_.ik, rng_);
    if (!end || !collisions_->armLinkContact(*end).first.empty()) continue;
    const auto start = kinematics_->solveIk(from, *end, continuousIk(), rng_);
    if (!start || collisions_->armInCollision(*start)) continue;
    std::vector<Eigen::VectorXd> steps{*start};
    if (straightSteps(to, Way::Unchecked, steps)) return moveArmDirect(*start);
  }
  return moveArmToPose(from);
}

Outcome Manipulator::moveHandStraight(const Eigen::Isometry3d& to, Way way) {
  sync();
  std::vector<Eigen::VectorXd> waypoints{kinematics_->arm()};
  // Starting within the margin of something (a drawer's front over the
  // forearm), no step can be judged by the check.
  if (way != Way::Unchecked && !collisions_->armLinkContact(waypoints.front()).first.empty()) way = Way::Unchecked;
  if (Outcome steps = straightSteps(to, way, waypoints); !steps) return steps;
  last_straight_ = waypoints;
  return followArmPath(waypoints, 0.5);
}

Outcome Manipulator::retraceStroke() {
  if (last_straight_.size() < 2) return failed(Failure::PreconditionNotMet, "no straight hand motion to retrace");
  sync();
  std::vector<Eigen::VectorXd> back(last_straight_.rbegin(), last_straight_.rend());
  back.front() = kinematics_->arm();  // from where the arm stands, a little off the end it was sent to
  return followArmPath(back, 0.5);
}

Outcome Manipulator::straightSteps(const Eigen::Isometry3d& to, Way way, std::vector<Eigen::VectorXd>& waypoints) {
  const Eigen::Isometry3d from = kinematics_->handPose(waypoints.back());
  const double length = (to.translation() - from.translation()).norm();
  const double angle = Eigen::AngleAxisd(to.linear() * from.linear().transpose()).angle();
  const int steps = std::max({1, static_cast<int>(std::ceil(length / kStraightStep)), static_cast<int>(std::ceil(angle / kStraightTurn))});
  // The hand turns on the way as well: a heavy object may have tipped it
  // from the pose it was sent to, and one IK step cannot turn it back.
  const Eigen::Quaterniond turn_from(from.linear()), turn_to(to.linear());
  for (int k = 1; k <= steps; ++k) {
    const double t = static_cast<double>(k) / steps;
    Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
    target.linear() = turn_from.slerp(t, turn_to).toRotationMatrix();
    target.translation() = from.translation() + (to.translation() - from.translation()) * t;
    const auto q = kinematics_->solveIk(target, waypoints.back(), continuousIk(), rng_);
    if (!q || (*q - waypoints.back()).cwiseAbs().maxCoeff() > kMaxStraightJump)
      return failed(Failure::IkFailure, "a straight hand motion leaves the arm's reach");
    if (way != Way::Unchecked)
      if (const auto [link, other] = collisions_->armLinkContact(*q); !link.empty()) {
        if (way == Way::UntilBlocked && waypoints.size() > 1) break;
        return failed(Failure::Collision, "a straight hand motion would bring " + link + " into " + other);
      }
    waypoints.push_back(*q);
  }
  return {};
}

Outcome Manipulator::noStandReaches(const std::string& what) const {
  return failed(Failure::IkFailure, "no standing pose reaches " + what + " (" + stand_tally_.describe() + ")");
}

Outcome Manipulator::standAndReach(const std::vector<Eigen::Isometry3d>& hands, double heading, size_t ik_only_from) {
  // The base stops a little off its goal; where that leaves the first pose
  // out of reach, the stand is chosen again from where it stopped.
  Outcome reached = noStandReaches("the motion's hand poses");
  for (int attempt = 0; attempt < kStandAttempts && reached.failure == Failure::IkFailure; ++attempt) {
    const auto stand = standingPose(hands, heading, {nullptr, ik_only_from});
    if (!stand) return noStandReaches("the motion's hand poses");
    if (Outcome driven = driveBase(*stand); !driven) return driven;
    reached = moveArmToPose(hands.front());
  }
  return reached;
}

BasePose Manipulator::basePose() {
  sync();
  return kinematics_->base();
}

Outcome Manipulator::pick(const core::ObjectEvidence& object) {
  if (!held_.empty()) return failed(Failure::PreconditionNotMet, "the hand already holds " + held_);
  Outcome outcome = reachAndGrasp(object);
  if (outcome.anotherPoseMayDo() && held_.empty()) outcome.unreachable_object = object.id;
  return outcome;
}

Outcome Manipulator::reachAndGrasp(const core::ObjectEvidence& object) {
  if (!object.extents.length || !object.extents.height)
    return failed(Failure::PreconditionNotMet, "the extents of " + object.id + " are unknown: no grasp can be chosen");
  sync();
  const BasePose base = kinematics_->base();
  const Eigen::Vector3d half(object.extents.length->value / 2 + kNear, object.extents.length->value / 2 + kNear,
                             object.extents.height->value / 2 + kNear);
  const Eigen::Vector3d centre(object.position[0], object.position[1], object.position[2]);
  phase("approach");
  // Opened first, so that every check sees the fingers as they come in, and
  // no wider than the object needs: drawers and neighbours leave little room.
  const std::vector<Grasp> candidates = graspsFor(object, Eigen::Vector2d(base.x, base.y), grasps_);
  double widest = 0;
  for (const Grasp& grasp : candidates) widest = std::max(widest, grasp.width);
  const double preshape = std::min(grasps_.open_width, widest + grasps_.preshape_clearance);
  controller_.open(preshape);
  Outcome last = noStandReaches("a grasp of " + object.id);
  bool stood = false;
  for (const Grasp& grasp : candidates) {
    Eigen::Isometry3d lifted = grasp.hand;
    lifted.translation().z() += kLift;
    const Eigen::Vector3d approach = grasp.hand.translation() - Eigen::Vector3d(base.x, base.y, 0.0);
    // The object is left out where the fingers reach around it: at the grasp
    // and on the straight way in, not on the way to the pre-grasp.
    const GraspZone zone{centre, half, 1};
    const auto stand = standingPose({grasp.pregrasp, grasp.hand, lifted}, headingOf(approach), {&zone});
    if (!stand) {
      if (!stood) last = noStandReaches("a grasp of " + object.id);
      continue;
    }
    stood = true;
    if (Outcome driven = driveBase(*stand); !driven) return driven;
    // Where the base stopped, a little off its goal, this candidate may no
    // longer be free: the next one is tried from here.
    if (Outcome reached = moveArmBeforeStraight(grasp.pregrasp, grasp.hand); !reached) {
      last = reached;
      continue;
    }
    collisions_->ignoreObjectsIn(centre, half);
    if (Outcome in = moveHandStraight(grasp.hand); !in) {  // nothing moved: the next grasp is tried from here
      collisions_->stopIgnoring();
      if (!in.anotherPoseMayDo()) return in;
      last = in;
      continue;
    }
    phase("grasp");
    held_ = controller_.close(std::max(0.0, grasp.width - kSqueeze));
    if (held_.empty()) {
      const Eigen::Vector3d at = grasp.hand.translation();
      char where[96];
      std::snprintf(where, sizeof where, " (hand at %.3f %.3f %.3f, closing to %.1f mm)", at.x(), at.y(), at.z(),
                    1e3 * std::max(0.0, grasp.width - kSqueeze));
      return failed(Failure::GraspLost, "the fingers closed on nothing at " + object.id + where);
    }
    sync();
    collisions_->attach(held_);
    held_evidence_ = object;
    held_height_ = grasp.hand.translation().z() - (object.position[2] - object.extents.height->value / 2);
    grasp_hand_ = grasp.hand;
    hand_in_object_ = heldPoseAtGrasp().inverse() * grasp.hand;
    way_in_ = grasp.hand.linear().transpose() * (grasp.hand.translation() - grasp.pregrasp.translation()).normalized();
    phase("lift");
    const Outcome up = moveHandStraight(lifted);
    if (up) {
      lifted_ = true;
      chooseCarryPosture();
      return up;
    }
    // Beyond the arm's reach or blocked on the way up (moveHandStraight
    // moves only once every step is solved): let go, back out, try the next grasp.
    if (!up.anotherPoseMayDo()) return up;
    if (!release((grasp.pregrasp.translation() - grasp.hand.translation()).norm())) return up;
    // Let go, the fingers opened wide: from there they would not close on the next grasp in time.
    controller_.open(preshape);
    last = up;
  }
  return last;
}

Eigen::Isometry3d Manipulator::heldPoseAtGrasp() const {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(held_evidence_.position[0], held_evidence_.position[1], held_evidence_.position[2]);
  pose.linear() = Eigen::AngleAxisd(held_evidence_.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return pose;
}

Eigen::Isometry3d Manipulator::heldPoseNow() {
  sync();
  return kinematics_->handPose(kinematics_->arm()) * hand_in_object_.inverse();
}

Outcome Manipulator::holdUpAcrossTheView(const Eigen::Vector3d& point) {
  Outcome held_up = failed(Failure::PreconditionNotMet, "the hand holds nothing to hold up");
  // The stand the carry chose may look along the object: then once more from there.
  for (int attempt = 0; attempt < 2; ++attempt) {
    const BasePose base = basePose();
    const double across = std::atan2(point.y() - base.y, point.x() - base.x) + M_PI / 2;
    const Eigen::Vector3d axis = heldPoseNow().linear().col(0);
    if (held_up && std::abs(std::cos(std::atan2(axis.y(), axis.x()) - across)) > std::cos(kAcrossTheView)) return held_up;
    for (const double yaw : {across, across + M_PI}) {
      const Eigen::Isometry3d pose = Eigen::Translation3d(point) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
      if ((held_up = carry({pose}))) break;
    }
    if (!held_up) return held_up;
  }
  return held_up;
}

bool Manipulator::refineHeld(const core::ObjectEvidence& seen) {
  if (held_.empty() || !held_evidence_.extents.length || !seen.extents.length) return false;
  const auto in_hand = seenInHand(heldPoseNow(), hand_in_object_.translation(), seen, kHeldAxisTolerance);
  if (!in_hand) return false;
  const core::Quantity known = *held_evidence_.extents.length;
  const bool longer = in_hand->length.value > known.value + kLongerBy * std::hypot(known.stddev, in_hand->length.stddev);
  if (!longer && !(in_hand->thin_end && !held_evidence_.thin_end)) return false;
  // The object's frame at the grasp, and the hand in it, follow the seen box.
  const Eigen::Isometry3d at_grasp = heldPoseAtGrasp() * in_hand->frame;
  const Eigen::Vector3d centre = at_grasp.translation(), along = at_grasp.linear().col(0);
  held_evidence_.position = {centre.x(), centre.y(), centre.z()};
  held_evidence_.yaw = std::atan2(along.y(), along.x());
  if (longer) held_evidence_.extents.length = in_hand->length;
  held_evidence_.thin_end.reset();
  if (in_hand->thin_end) {
    const Eigen::Vector3d thin = at_grasp.linear() * *in_hand->thin_end;
    held_evidence_.thin_end = std::array<double, 3>{thin.x(), thin.y(), thin.z()};
  }
  hand_in_object_ = in_hand->frame.inverse() * hand_in_object_;
  return true;
}

Outcome Manipulator::place(const Eigen::Vector3d& bottom) {
  if (held_.empty()) return failed(Failure::PreconditionNotMet, "the hand holds nothing to place");
  phase("transport");
  // The hand keeps the grasp's orientation, so the robot stands behind its
  // approach. At the release the fingers may touch the support, as they did at the grasp.
  const double height = held_evidence_.extents.height->value, length = held_evidence_.extents.length->value;
  const GraspZone zone{bottom + Eigen::Vector3d(0, 0, height / 2),
                       Eigen::Vector3d(length / 2 + kNear, length / 2 + kNear, height / 2 + kNear), 1};
  // An object may sit lower in the hand than it was seen (a grasp settles,
  // a pour pulls): where the planned height touches the support, it is
  // released a little higher. At the edge of the arm's reach, it comes down
  // from less high. Where the base stopped off its stand and the arm no
  // longer reaches, the next height is tried from where it stands.
  Outcome last = noStandReaches("the place for " + held_);
  bool stood = false;
  for (size_t k = 0; k < std::size(kReleaseClearances) * std::size(kLowerings); ++k) {
    Eigen::Isometry3d release_pose = grasp_hand_;
    release_pose.translation() = bottom + Eigen::Vector3d(0, 0, held_height_ + kReleaseClearances[k % std::size(kReleaseClearances)]);
    Eigen::Isometry3d above = release_pose;
    above.translation().z() += kLowerings[k / std::size(kReleaseClearances)];
    const auto stand = standingPose({above, release_pose}, headingOf(release_pose.linear().col(0)), {&zone});
    if (!stand) {
      if (!stood) last = noStandReaches("the place for " + held_);
      continue;
    }
    stood = true;
    if (Outcome driven = driveBase(*stand); !driven) return driven;
    Outcome lowered = moveArmBeforeStraight(above, release_pose);
    if (lowered) {
      phase("lower");
      lowered = moveHandStraight(release_pose);
    }
    if (lowered) return release(grasps_.approach);
    if (!lowered.anotherPoseMayDo()) return lowered;
    last = lowered;
  }
  return last;
}

Outcome Manipulator::placeBack() {
  const Eigen::Vector3d spot = grasp_hand_.translation() - Eigen::Vector3d(0, 0, held_height_);
  return place(spot);
}

Outcome Manipulator::release(double distance) {
  if (held_.empty()) return failed(Failure::PreconditionNotMet, "the hand holds nothing to release");
  phase("release");
  sync();
  released_at_ = (kinematics_->handPose(kinematics_->arm()) * hand_in_object_.inverse()).translation();
  if (lifted_) ++put_downs_;
  lifted_ = false;
  controller_.open(grasps_.open_width);
  collisions_->detach();
  held_.clear();
  carry_posture_.reset();
  sync();
  const Eigen::Isometry3d hand = kinematics_->handPose(kinematics_->arm());
  std::vector<Eigen::Isometry3d> outs{hand, hand};
  outs[0].translation() -= distance * (hand.linear() * way_in_);  // back the way the grasp came in
  outs[1].translation().z() += distance;                           // up, where that leaves the arm's reach
  phase("retreat");
  // Straight out as far as the arm's links stay clear; where the first step
  // of each way already leaves the arm's reach or touches, around it.
  Outcome retreated;
  for (const Eigen::Isometry3d& out : outs)
    if (retreated = moveHandStraight(out, Way::UntilBlocked); retreated || !retreated.anotherPoseMayDo()) return retreated;
  for (const Eigen::Isometry3d& out : outs)
    if (retreated = moveArmToPose(out); retreated || !retreated.anotherPoseMayDo()) return retreated;
  return retreated;
}

Outcome Manipulator::carry(const std::vector<Eigen::Isometry3d>& poses, const std::vector<Eigen::Isometry3d>& also_reachable) {
  if (held_.empty()) return failed(Failure::PreconditionNotMet, "the hand holds nothing to carry");
  std::vector<Eigen::Isometry3d> hands;
  for (const auto& pose : poses) hands.push_back(pose * hand_in_object_);
  std::vector<Eigen::Isometry3d> reach = hands;
  for (const auto& pose : also_reachable) reach.push_back(pose * hand_in_object_);
  const Eigen::Vector3d towards = hands.front().translation();
  sync();
  const BasePose base = kinematics_->base();
  phase("transport");
  if (Outcome reached = standAndReach(reach, std::atan2(towards.y() - base.y, towards.x() - base.x), hands.size()); !reached)
    return reached;
  for (size_t i = 1; i < hands.size(); ++i) {
    sync();
    const auto q = freeIk(hands[i], kinematics_->arm());
    if (!q) return failed(Failure::IkFailure, "no collision-free arm configuration takes the held object to its next pose");
    if (Outcome moved = moveArmDirect(*q); !moved) return moved;
  }
  return {};
}

Outcome Manipulator::stroke(const Eigen::Isometry3d& pose, Way way) { return moveHandStraight(pose * hand_in_object_, way); }

Outcome Manipulator::readyForStroke(const Eigen::Isometry3d& from, const Eigen::Isometry3d& to) {
  return moveArmBeforeStraight(from * hand_in_object_, to * hand_in_object_);
}

Outcome Manipulator::articulate(const std::string& region, const Eigen::Vector3d& front, bool open) {
  if (!held_.empty()) return failed(Failure::PreconditionNotMet, "the hand holds " + held_ + " and cannot work " + region);
  sync();
  const BasePose base = kinematics_->base();
  Eigen::Vector3d away = front - Eigen::Vector3d(base.x, base.y, front.z());
  away.z() = 0;
  if (away.norm() < 1e-6) away = Eigen::Vector3d::UnitX();
  away.normalize();
  const Eigen::Vector3d closing = Eigen::Vector3d::UnitZ().cross(away);
  Eigen::Isometry3d at = Eigen::Isometry3d::Identity();
  at.linear().col(0) = away;
  at.linear().col(1) = closing;
  at.linear().col(2) = away.cross(closing);
  // The pads just short of the front, or further back where the closed door
  // or drawer front stands before the region's floor.
  phase("approach");
  Outcome reached;
  for (double standoff : kArticulationStandoffs) {
    at.translation() = front - standoff * grasps_.approach * away;
    reached = standAndReach({at}, headingOf(away));
    if (reached || !reached.anotherPoseMayDo()) break;
  }
  if (!reached) return reached;
  phase(open ? "open" : "close");
  std::string reason;
  if (!controller_.articulate(region, open, reason)) return failed(Failure::PreconditionNotMet, reason);
  phase("retreat");
  return moveArmTo(kinematics_->restPosture());
}

}  // namespace grab_tamp::motion
