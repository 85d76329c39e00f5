// Motion on the real Kitchen model: MuJoCo kinematics and IK, the FCL
// collision world mirrored from it, OMPL planning, time parameterization.
#include <gtest/gtest.h>

#include <random>

#include "grab_tamp/motion/arm_chain.h"
#include "grab_tamp/motion/grasp.h"
#include "grab_tamp/motion/held_object.h"
#include "grab_tamp/motion/motion_error.h"
#include "grab_tamp/motion/motion_planner.h"
#include "grab_tamp/motion/trajectory.h"
#include "grab_tamp/sim/sim_world.h"

namespace grab_tamp::motion {
namespace {

// A driver believed 7 cm long (its handle, seen end-on), held at its
// believed centre and now lying level at (1, 0, 1) turned by 0.3 rad.
Eigen::Isometry3d heldDriverNow() {
  return Eigen::Translation3d(1.0, 0.0, 1.0) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) * Eigen::Isometry3d::Identity();
}

// An observation of it in the world frame: its box centred at `centre` (in
// the believed frame), `length` long along `yaw_off` from the believed axis,
// its thin end at `thin` (believed frame) when given.
core::ObjectEvidence seenHeld(const Eigen::Vector3d& centre, double length, double yaw_off,
                              std::optional<Eigen::Vector3d> thin = std::nullopt) {
  const Eigen::Isometry3d now = heldDriverNow();
  const Eigen::Vector3d at = now * centre;
  core::ObjectEvidence seen;
  seen.position = {at.x(), at.y(), at.z()};
  seen.yaw = 0.3 + yaw_off;
  seen.extents.length = core::Quantity{length, 0.003};
  if (thin) {
    const Eigen::Vector3d offset = now * *thin - at;
    seen.thin_end = std::array<double, 3>{offset.x(), offset.y(), offset.z()};
  }
  return seen;
}

TEST(HeldObject, AViewOfTheWholeObjectMovesItsFrameToTheMiddleOfItsEndsAndTellsItsThinEnd) {
  // Seen whole: 19 cm from x = -0.035 to 0.155 in the believed frame, reversed yaw, the shaft at +x.
  const auto in_hand = seenInHand(heldDriverNow(), Eigen::Vector3d::Zero(),
                                  seenHeld({0.06, 0, 0}, 0.19, M_PI, Eigen::Vector3d(0.155, 0, 0)), 0.35);
  ASSERT_TRUE(in_hand);
  EXPECT_TRUE(in_hand->frame.translation().isApprox(Eigen::Vector3d(0.06, 0, 0), 1e-9));
  EXPECT_TRUE(in_hand->frame.linear().isIdentity(1e-9));
  EXPECT_DOUBLE_EQ(in_hand->length.value, 0.19);
  ASSERT_TRUE(in_hand->thin_end);
  EXPECT_TRUE(in_hand->thin_end->isApprox(Eigen::Vector3d(0.095, 0, 0), 1e-9));
}

TEST(HeldObject, TheAxisRunsFromWhereTheFingersHoldItToItsThinEnd) {
  // The box of a round handle seen from one side lies 2 cm off the axis;
  // the shaft's end, 15 cm from the fingers, 1.5 cm to the side: the
  // object lies turned in the hand by atan(0.1).
  const auto in_hand = seenInHand(heldDriverNow(), Eigen::Vector3d::Zero(),
                                  seenHeld({0.06, 0.02, 0}, 0.19, 0.0, Eigen::Vector3d(0.15, 0.015, 0)), 0.35);
  ASSERT_TRUE(in_hand);
  const Eigen::Vector3d along = in_hand->frame.linear().col(0);
  EXPECT_NEAR(std::atan2(along.y(), along.x()), std::atan(0.1), 1e-9);
  EXPECT_NEAR(in_hand->frame.translation().y(), 0.06 * std::sin(std::atan(0.1)), 1e-3) << "on the axis, not the box";
  ASSERT_TRUE(in_hand->thin_end);
  EXPECT_NEAR(in_hand->thin_end->y(), 0.0, 1e-9);
}

TEST(HeldObject, AViewWhoseLengthLiesAcrossTheAxisTellsNothing) {
  EXPECT_FALSE(seenInHand(heldDriverNow(), Eigen::Vector3d::Zero(), seenHeld({0, 0, 0}, 0.19, M_PI / 2), 0.35));
  core::ObjectEvidence unmeasured = seenHeld({0, 0, 0}, 0.19, 0.0);
  unmeasured.extents.length.reset();
  EXPECT_FALSE(seenInHand(heldDriverNow(), Eigen::Vector3d::Zero(), unmeasured, 0.35));
}

const BasePose kAtCounter{0.45, -0.3, 0.0};  // facing the counter, clear of drawer D1's front

class KitchenMotion : public ::testing::Test {
 protected:
  KitchenMotion()
      : settings(MotionSettings::load(GRAB_TAMP_CONFIG_DIR "/motion.yaml")),
        world(GRAB_TAMP_SCENES_DIR, "kitchen", "k01_counter_and_d1", 1),
        kinematics(world.model(), settings.robot) {
    kinematics.setWorldState(world.data()->qpos);
    kinematics.setBase(kAtCounter);
    collisions = std::make_unique<CollisionWorld>(kinematics, settings.planning.collision_margin);
    collisions->refreshWorld();
  }

  Eigen::VectorXd randomFreeConfiguration(std::mt19937& rng) {
    for (;;) {
      const Eigen::VectorXd q = kinematics.randomArm(rng);
      if (!collisions->armInCollision(q)) return q;
    }
  }

  // Out in the open, with the arm at `q`, the mirror's cup moved to the hand
  // and attached to it; the hand's pose.
  Eigen::Isometry3d holdTheCupInTheOpen(const Eigen::VectorXd& q) {
    kinematics.setBase({-1.5, 0.0, 0.0});
    kinematics.setArm(q);
    const int cup = mj_name2id(world.model(), mjOBJ_BODY, "cup_a");
    const int address = world.model()->jnt_qposadr[world.model()->body_jntadr[cup]];
    const Eigen::Isometry3d hand = kinematics.handPose(q);
    for (int i = 0; i < 3; ++i) kinematics.data()->qpos[address + i] = hand.translation()[i];
    collisions->refreshWorld();
    collisions->attach("cup_a");
    return hand;
  }

  // Every configuration along the path, 0.005 rad of joint motion apart, is
  // free of the true (uninflated) geometry.
  bool pathIsFree(const std::vector<Eigen::VectorXd>& path) {
    CollisionWorld exact(kinematics, 0.0);
    exact.refreshWorld();
    for (size_t i = 1; i < path.size(); ++i) {
      const int steps = std::max(1, static_cast<int>((path[i] - path[i - 1]).cwiseAbs().maxCoeff() / 0.005));
      for (int k = 0; k <= steps; ++k)
        if (exact.armInCollision(path[i - 1] + (path[i] - path[i - 1]) * (static_cast<double>(k) / steps))) {
          ADD_FAILURE() << "segment " << i << ": " << exact.firstContact().first << " touches " << exact.firstContact().second;
          return false;
        }
    }
    return true;
  }

  MotionSettings settings;
  sim::SimWorld world;
  KinematicModel kinematics;
  std::unique_ptr<CollisionWorld> collisions;
};

TEST_F(KitchenMotion, ForwardKinematicsFollowsTheSimulator) {
  // The simulator's own hand site, with the arm and base set there too.
  std::mt19937 rng(4);
  const Eigen::VectorXd q = randomFreeConfiguration(rng);
  const Eigen::Isometry3d hand = kinematics.handPose(q);
  mjData* data = world.data();
  mju_copy(data->qpos, kinematics.data()->qpos, world.model()->nq);
  mj_kinematics(world.model(), data);
  const int site = mj_name2id(world.model(), mjOBJ_SITE, "grasp_site");
  EXPECT_NEAR((hand.translation() - Eigen::Map<const Eigen::Vector3d>(data->site_xpos + 3 * site)).norm(), 0.0, 1e-9);
}

// IK's chain against MuJoCo's kinematics and site Jacobian.
TEST_F(KitchenMotion, TheArmChainAgreesWithMujocoOnTheHandAndItsJacobian) {
  const mjModel* model = world.model();
  std::vector<int> joints;
  for (const auto& name : settings.robot.arm_joints) joints.push_back(mj_name2id(model, mjOBJ_JOINT, name.c_str()));
  const int site = mj_name2id(model, mjOBJ_SITE, "grasp_site");
  const ArmChain chain(model, joints, site);
  mjData* data = kinematics.data();
  std::mt19937 rng(11);
  std::vector<mjtNum> jacp(3 * model->nv), jacr(3 * model->nv);
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::Vector3d base(std::uniform_real_distribution<double>(-1, 1)(rng), 0.3 * trial, 0.5 * trial);
    kinematics.setBase({base.x(), base.y(), base.z()});
    const Eigen::VectorXd q = kinematics.randomArm(rng);
    const Eigen::Isometry3d mujoco_hand = kinematics.handPose(q);
    mj_jacSite(model, data, jacp.data(), jacr.data(), site);
    const int root = chain.rootBody();
    ArmChain::Jacobian jacobian;
    const Eigen::Isometry3d hand = chain.handPose(poseFromMujoco(data->xpos + 3 * root, data->xmat + 9 * root), q, &jacobian);
    EXPECT_LT((hand.matrix() - mujoco_hand.matrix()).cwiseAbs().maxCoeff(), 1e-9);
    for (size_t j = 0; j < joints.size(); ++j)
      for (int r = 0; r < 3; ++r) {
        const int column = model->jnt_dofadr[joints[j]];
        EXPECT_NEAR(jacobian(r, j), jacp[r * model->nv + column], 1e-9) << "joint " << j;
        EXPECT_NEAR(jacobian(3 + r, j), jacr[r * model->nv + column], 1e-9) << "joint " << j;
      }
    const Eigen::Vector3d shoulder = chain.firstAnchor(poseFromMujoco(data->xpos + 3 * root, data->xmat + 9 * root));
    EXPECT_LE((hand.translation() - shoulder).norm(), chain.reach());
  }
}

TEST(ArmChain, AJointOffTheWayToTheHandIsAClearError) {
  sim::SimWorld world(GRAB_TAMP_SCENES_DIR, "kitchen", "k01_counter_and_d1", 1);
  const mjModel* model = world.model();
  const std::vector<int> joints{mj_name2id(model, mjOBJ_JOINT, "arm_1"), mj_name2id(model, mjOBJ_JOINT, "head_pan")};
  try {
    ArmChain chain(model, joints, mj_name2id(model, mjOBJ_SITE, "grasp_site"));
    FAIL();
  } catch (const MotionError& error) {
    EXPECT_NE(std::string(error.what()).find("moves by a joint that is not one of the arm's hinges"), std::string::npos) << error.what();
  }
}

TEST_F(KitchenMotion, IkRoundTripsRandomReachablePoses) {
  std::mt19937 rng(7);
  int solved = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Isometry3d target = kinematics.handPose(randomFreeConfiguration(rng));
    const auto q = kinematics.solveIk(target, kinematics.restPosture(), settings.ik, rng);
    if (!q) continue;
    ++solved;
    const Eigen::Isometry3d reached = kinematics.handPose(*q);
    EXPECT_LT((reached.translation() - target.translation()).norm(), settings.ik.position_tolerance);
    EXPECT_LT(Eigen::AngleAxisd(reached.linear() * target.linear().transpose()).angle(), settings.ik.orientation_tolerance);
    EXPECT_TRUE(((*q).array() >= kinematics.lowerLimits().array() - 1e-9).all());
    EXPECT_TRUE(((*q).array() <= kinematics.upperLimits().array() + 1e-9).all());
  }
  EXPECT_GE(solved, 18) << "IK found too few of 20 poses the arm can reach";
}

TEST_F(KitchenMotion, IkReportsAnUnreachablePose) {
  std::mt19937 rng(1);
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(3.0, 0.0, 1.0);  // 2.5 m beyond the shoulder
  EXPECT_FALSE(kinematics.solveIk(far, kinematics.restPosture(), settings.ik, rng));
}

TEST_F(KitchenMotion, TheCollisionWorldSeesTheCounterAndTheRobotItself) {
  EXPECT_FALSE(collisions->armInCollision(kinematics.restPosture()));
  Eigen::VectorXd into_counter = Eigen::VectorXd::Zero(7);  // the arm straight ahead at shoulder height (0.88 m)
  ASSERT_TRUE(collisions->armInCollision(into_counter));
  const auto [robot, world_geom] = collisions->firstContact();
  EXPECT_FALSE(robot.empty());
  EXPECT_TRUE(world_geom == "countertop" || world_geom.find('/') != std::string::npos)  // or an object's part on it
      << world_geom;
  kinematics.setBase({-1.5, 0.0, 0.0});  // out in the open
  collisions->refreshWorld();
  EXPECT_FALSE(collisions->armInCollision(into_counter));
  Eigen::VectorXd folded = Eigen::VectorXd::Zero(7);
  folded[0] = 2.9;  // the arm swung all the way round, into the torso and head
  folded[1] = -1.0;
  EXPECT_TRUE(collisions->armInCollision(folded));
}

// Straight motions into a vessel check the arm's links and leave out the
// hand: a hand pointing down onto the counter touches it with its links clear.
TEST_F(KitchenMotion, TheArmsLinksAreCheckedApartFromTheHand) {
  const int hand_body = world.model()->site_bodyid[mj_name2id(world.model(), mjOBJ_SITE, "grasp_site")];
  const auto inHand = [&](const std::string& geom) {
    for (int body = world.model()->geom_bodyid[mj_name2id(world.model(), mjOBJ_GEOM, geom.c_str())]; body > 0;
         body = world.model()->body_parentid[body])
      if (body == hand_body) return true;
    return false;
  };
  Eigen::Isometry3d down = Eigen::Isometry3d::Identity();
  down.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();  // approach pointing down
  down.translation() = Eigen::Vector3d(0.95, -0.3, 0.93);  // the grasp point 1 cm above the counter top
  std::mt19937 rng(3);
  std::optional<Eigen::VectorXd> on_counter;
  for (int attempt = 0; attempt < 20 && !(on_counter && !collisions->armTouchesItself(*on_counter)); ++attempt)
    on_counter = kinematics.solveIk(down, kinematics.randomArm(rng), settings.ik, rng);
  ASSERT_TRUE(on_counter && !collisions->armTouchesItself(*on_counter));
  ASSERT_TRUE(collisions->armInCollision(*on_counter));
  EXPECT_TRUE(inHand(collisions->firstContact().first)) << collisions->firstContact().first;
  const auto [clear_link, clear_other] = collisions->armLinkContact(*on_counter);
  EXPECT_TRUE(clear_link.empty()) << clear_link << " touches " << clear_other;
  const Eigen::VectorXd into_counter = Eigen::VectorXd::Zero(7);  // the arm straight ahead at shoulder height
  const auto [link, other] = collisions->armLinkContact(into_counter);
  ASSERT_FALSE(link.empty());
  EXPECT_FALSE(inHand(link)) << link << " touches " << other;
}

// Swung about near the counter's objects, the held cup comes within the
// planning margin of something (inflated as the links are) where its true
// geometry touches nothing.
TEST_F(KitchenMotion, AHeldObjectKeepsThePlanningMarginAsTheLinksDo) {
  holdTheCupInTheOpen(kinematics.restPosture());
  CollisionWorld exact(kinematics, 0.0);
  exact.attach("cup_a");
  kinematics.setBase({0.25, -0.45, 0.0});
  const auto touchesTheCup = [](const std::pair<std::string, std::string>& contact) {
    return contact.first.rfind("cup_a", 0) == 0 || contact.second.rfind("cup_a", 0) == 0;
  };
  std::mt19937 rng(7);
  bool within_margin = false;
  for (int sample = 0; sample < 5000 && !within_margin; ++sample) {
    const Eigen::VectorXd q = kinematics.randomArm(rng);
    within_margin = collisions->armInCollision(q) && touchesTheCup(collisions->firstContact()) && !exact.armInCollision(q);
  }
  EXPECT_TRUE(within_margin) << "the held cup has no margin";
}

// A wrist bent onto the forearm blocks a straight motion as a link in the counter does.
TEST_F(KitchenMotion, AnArmTouchingItselfIsALinkContact) {
  std::mt19937 rng(5);
  Eigen::VectorXd q = kinematics.randomArm(rng);
  for (int attempt = 0; attempt < 500 && !collisions->armTouchesItself(q); ++attempt) q = kinematics.randomArm(rng);
  ASSERT_TRUE(collisions->armTouchesItself(q));
  const auto [link, other] = collisions->armLinkContact(q);
  EXPECT_FALSE(link.empty());
  EXPECT_FALSE(other.empty());
}

TEST_F(KitchenMotion, AHeldObjectMovesWithTheHandAndCollidesWithTheWorld) {
  const Eigen::VectorXd q = kinematics.restPosture();
  holdTheCupInTheOpen(q);
  EXPECT_EQ(collisions->held(), "cup_a");
  EXPECT_FALSE(collisions->armInCollision(q)) << "the held cup collides with the hand holding it";
  kinematics.setBase({0.45, -0.69, 0.0});  // the held cup now swings through the counter's objects
  collisions->refreshWorld();
  Eigen::VectorXd reach = q;
  reach[1] = -0.2;
  reach[3] = 0.9;
  const bool held_cup_hits = collisions->armInCollision(reach);
  collisions->detach();
  EXPECT_TRUE(held_cup_hits || collisions->armInCollision(reach));
  EXPECT_TRUE(collisions->held().empty());
}

// Placing an object back where it came from, the grasp zone around the
// spot holds the held object itself: it must stay with the hand, not be
// taken out of the world a second time (FCL's tree would be corrupted).
TEST_F(KitchenMotion, AGraspZoneAroundTheHeldObjectLeavesItWithTheHand) {
  const Eigen::VectorXd q = kinematics.restPosture();
  const Eigen::Isometry3d hand = holdTheCupInTheOpen(q);
  for (int round = 0; round < 3; ++round) {
    collisions->ignoreObjectsIn(hand.translation(), Eigen::Vector3d(0.1, 0.1, 0.1));
    EXPECT_FALSE(collisions->armInCollision(q));
    collisions->stopIgnoring();
  }
  collisions->detach();
  // Let go in the open, the cup is part of the world again: an arm swung through it touches it.
  EXPECT_TRUE(collisions->armInCollision(q)) << "the let-go cup, still at the hand, is not in the world";
  EXPECT_NE(collisions->firstContact().second.find("cup_a"), std::string::npos) << collisions->firstContact().second;
}

TEST_F(KitchenMotion, PlansAroundTheCounterAndItsObjects) {
  std::mt19937 rng(11);
  Eigen::Isometry3d above_cup = Eigen::Isometry3d::Identity();
  above_cup.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();  // pointing down
  above_cup.translation() = Eigen::Vector3d(0.95, -0.45, 1.15);  // over the mug, 10 cm above its rim
  std::optional<Eigen::VectorXd> goal;  // a collision-free solution
  for (int attempt = 0; attempt < 20 && !(goal && !collisions->armInCollision(*goal)); ++attempt)
    goal = kinematics.solveIk(above_cup, attempt == 0 ? kinematics.restPosture() : kinematics.randomArm(rng), settings.ik, rng);
  ASSERT_TRUE(goal);
  ASSERT_FALSE(collisions->armInCollision(*goal));
  MotionPlanner planner(kinematics, *collisions, settings.planning);
  const JointPath path = planner.planArm(kinematics.restPosture(), *goal);
  ASSERT_EQ(path.status, PlanStatus::Solved) << path.detail;
  EXPECT_TRUE(path.waypoints.front().isApprox(kinematics.restPosture(), 1e-6));
  EXPECT_TRUE(path.waypoints.back().isApprox(*goal, 1e-6));
  EXPECT_TRUE(pathIsFree(path.waypoints));
}

TEST_F(KitchenMotion, AStartOrGoalInCollisionIsNamed) {
  MotionPlanner planner(kinematics, *collisions, settings.planning);
  const JointPath path = planner.planArm(kinematics.restPosture(), Eigen::VectorXd::Zero(7));
  EXPECT_EQ(path.status, PlanStatus::GoalInCollision);
  EXPECT_NE(path.detail.find(" touches "), std::string::npos) << path.detail;
  EXPECT_EQ(planner.planArm(Eigen::VectorXd::Zero(7), kinematics.restPosture()).status, PlanStatus::StartInCollision);
}

// The yaw joint stops at +-pi. Close to the counter, facing it (yaw 0)
// touches it and facing away does not: a turn from 2.9 to -2.9 rad cannot
// go the short way through pi, and what the base follows, the straight
// segments between the waypoints, must be free.
TEST_F(KitchenMotion, TheBaseTurnsWithinItsYawJointsRangeAlongACheckedPath) {
  kinematics.setArm(kinematics.restPosture());
  kinematics.setBase({0.55, 0.0, 0.0});
  ASSERT_TRUE(collisions->inCollision());
  kinematics.setBase({0.55, 0.0, 2.9});
  collisions->refreshWorld();
  MotionPlanner planner(kinematics, *collisions, settings.planning);
  const BasePath path = planner.planBase({0.55, 0.0, -2.9 + 2 * M_PI}, BaseBounds{-2, 2, -2, 2.5});
  ASSERT_EQ(path.status, PlanStatus::Solved) << path.detail;
  EXPECT_NEAR(path.waypoints.back().yaw, -2.9, 1e-6);  // the goal's yaw, in the joint's range
  for (size_t i = 1; i < path.waypoints.size(); ++i) {
    const BasePose &from = path.waypoints[i - 1], &to = path.waypoints[i];
    EXPECT_LE(std::abs(to.yaw), M_PI);
    for (double f = 0; f <= 1.0; f += 0.005) {
      kinematics.setBase({from.x + f * (to.x - from.x), from.y + f * (to.y - from.y), from.yaw + f * (to.yaw - from.yaw)});
      EXPECT_FALSE(collisions->inCollision()) << "segment " << i << " at " << f;
    }
  }
}

TEST_F(KitchenMotion, TheBasePlansAroundTheCounter) {
  kinematics.setBase({-0.5, 0.0, 0.0});
  kinematics.setArm(kinematics.restPosture());
  collisions->refreshWorld();
  MotionPlanner planner(kinematics, *collisions, settings.planning);
  const BasePath path = planner.planBase({0.45, 0.9, 1.57}, BaseBounds{-2, 2, -2, 2.5});
  ASSERT_EQ(path.status, PlanStatus::Solved) << path.detail;
  EXPECT_NEAR(path.waypoints.back().x, 0.45, 1e-6);
  EXPECT_NEAR(path.waypoints.back().yaw, 1.57, 1e-6);
  EXPECT_EQ(planner.planBase({1.2, 0.0, 0.0}, BaseBounds{}).status, PlanStatus::GoalInCollision);  // inside the counter
}

// A pot too wide to span is held by its rim, each candidate a different
// hand, come down on from straight above whatever its lean.
TEST(Grasps, AWideVesselIsHeldByItsRimWithDistinctDownwardHands) {
  core::ObjectEvidence pot;
  pot.position = {1.2, -0.6, 1.0};
  pot.extents.length = pot.extents.width = core::Quantity{0.22, 0.001};
  pot.extents.height = core::Quantity{0.16, 0.001};
  pot.cavity.opening = core::Quantity{0.212, 0.001};
  const std::vector<Grasp> grasps = graspsFor(pot, Eigen::Vector2d(0.5, -0.6), GraspSettings{});
  ASSERT_FALSE(grasps.empty());
  for (size_t i = 0; i < grasps.size(); ++i) {
    const Eigen::Vector3d at = grasps[i].hand.translation();
    EXPECT_NEAR(std::hypot(at.x() - 1.2, at.y() + 0.6), 0.108, 0.002) << "candidate " << i << " is not on the rim";
    EXPECT_LT(grasps[i].hand.linear().col(0).z(), 0.0) << "candidate " << i << " does not come down";
    const Eigen::Vector3d way_in = grasps[i].hand.translation() - grasps[i].pregrasp.translation();
    EXPECT_TRUE(way_in.isApprox(Eigen::Vector3d(0, 0, -GraspSettings{}.approach), 1e-9)) << "candidate " << i << ": " << way_in.transpose();
    EXPECT_TRUE(grasps[i].pregrasp.linear().isApprox(grasps[i].hand.linear())) << "candidate " << i << " turns on the way in";
    for (size_t j = 0; j < i; ++j)
      EXPECT_FALSE(grasps[i].hand.isApprox(grasps[j].hand, 1e-6)) << "candidates " << j << " and " << i << " are one hand";
  }
}

// Held near the robot's end and leaning away from the robot, a stick turned
// end down has the hand above it, pointing down towards the free end.
TEST(Grasps, AStickIsHeldFirstNearTheRobotsEndLeaningTowardsTheOther) {
  core::ObjectEvidence spoon;
  spoon.position = {0.8, -0.5, 0.63};
  spoon.yaw = 0.3;  // mostly pointing away from the robot
  spoon.extents.length = core::Quantity{0.16, 0.001};
  spoon.extents.width = core::Quantity{0.02, 0.001};
  spoon.extents.height = core::Quantity{0.012, 0.001};
  const Eigen::Vector2d robot(0.2, -0.5);
  const std::vector<Grasp> grasps = graspsFor(spoon, robot, GraspSettings{});
  ASSERT_FALSE(grasps.empty());
  const Eigen::Vector3d along(std::cos(spoon.yaw), std::sin(spoon.yaw), 0.0);
  const Eigen::Vector3d first = grasps.front().hand.translation() - Eigen::Vector3d(0.8, -0.5, 0.63);
  EXPECT_LT(first.dot(along), -0.04) << "the first grasp is not near the robot's end";
  EXPECT_GT(grasps.front().hand.linear().col(0).dot(along), 0.3) << "the first grasp does not lean towards the far end";
}

// A compact object's top grasps close across its yaw whichever side the
// robot comes from; only the lean follows that side.
TEST(Grasps, ACompactObjectsFingersCloseAcrossItsYawFromEitherSide) {
  core::ObjectEvidence cup;
  cup.position = {1.0, 0.0, 0.95};
  cup.yaw = 0.4;
  cup.extents.length = cup.extents.width = core::Quantity{0.07, 0.001};
  cup.extents.height = core::Quantity{0.1, 0.001};
  const Eigen::Vector3d across(-std::sin(cup.yaw), std::cos(cup.yaw), 0.0);
  for (const Eigen::Vector2d& robot : {Eigen::Vector2d(0.3, 0.0), Eigen::Vector2d(1.7, 0.0)}) {
    const std::vector<Grasp> grasps = graspsFor(cup, robot, GraspSettings{});
    ASSERT_GT(grasps.size(), 1u);
    for (size_t i = 1; i < grasps.size(); ++i) {  // the first is the side grasp
      const Eigen::Matrix3d& hand = grasps[i].hand.linear();
      EXPECT_GT(hand.col(1).dot(across), 0.99) << "from " << robot.transpose() << ", candidate " << i;
      const Eigen::Vector3d towards_cup(cup.position[0] - robot.x(), cup.position[1] - robot.y(), 0.0);
      EXPECT_GE(hand.col(0).dot(towards_cup), -1e-9) << "from " << robot.transpose() << ", candidate " << i << " leans back";
    }
  }
}

core::ObjectEvidence lyingPart(double length, double width, double height) {
  core::ObjectEvidence part;
  part.position = {0.8, -0.5, 0.63};
  part.yaw = 0.3;
  part.extents.length = core::Quantity{length, 0.001};
  part.extents.width = core::Quantity{width, 0.001};
  part.extents.height = core::Quantity{height, 0.001};
  return part;
}

TEST(Grasps, AShortStickIsHeldOnItselfNotPastItsEnds) {
  const core::ObjectEvidence screw = lyingPart(0.027, 0.005, 0.008);
  const Eigen::Vector3d along(std::cos(screw.yaw), std::sin(screw.yaw), 0.0);
  const std::vector<Grasp> grasps = graspsFor(screw, Eigen::Vector2d(0.2, -0.5), GraspSettings{});
  ASSERT_FALSE(grasps.empty());
  for (size_t i = 0; i < grasps.size(); ++i)
    EXPECT_LE(std::abs((grasps[i].hand.translation() - Eigen::Vector3d(0.8, -0.5, 0.63)).dot(along)), 0.027 / 4 + 1e-9)
        << "candidate " << i;
}

TEST(Grasps, APartIsHeldFirstAtItsThickEndStraightDownUprightOnceItsThinEndPointsDown) {
  core::ObjectEvidence driver = lyingPart(0.2, 0.06, 0.06);
  const Eigen::Vector3d along(std::cos(driver.yaw), std::sin(driver.yaw), 0.0);
  driver.thin_end = {-0.1 * along.x(), -0.1 * along.y(), 0.0};  // the shaft points back at the robot
  const std::vector<Grasp> grasps = graspsFor(driver, Eigen::Vector2d(0.2, -0.5), GraspSettings{});
  ASSERT_FALSE(grasps.empty());
  const Eigen::Isometry3d& first = grasps.front().hand;
  EXPECT_GT((first.translation() - Eigen::Vector3d(0.8, -0.5, 0.63)).dot(along), 0.05) << "not near the thick end";
  EXPECT_NEAR(first.linear().col(0).z(), -1.0, 1e-9) << "not straight down";
  EXPECT_NEAR(first.linear().col(2).dot(along), 1.0, 1e-9) << "the hand's up, once the shaft points down, is not towards the handle";
}

TEST(TimeParameterization, StaysWithinTheLimitsAndStopsAtEveryWaypoint) {
  const std::vector<Eigen::VectorXd> waypoints{Eigen::Vector2d(0, 0), Eigen::Vector2d(1.0, -0.5), Eigen::Vector2d(1.05, 0.2)};
  const double v = 1.0, a = 2.0, step = 0.005;
  const auto points = timeParameterize(waypoints, v, a, step);
  ASSERT_GT(points.size(), 10u);
  EXPECT_TRUE(points.front().positions.isApprox(waypoints.front()));
  EXPECT_TRUE(points.back().positions.isApprox(waypoints.back()));
  EXPECT_NEAR(points.back().time, restToRestDuration(1.0, v, a) + restToRestDuration(0.7, v, a), 1e-9);
  std::vector<double> speeds;
  for (size_t i = 1; i < points.size(); ++i) {
    const double dt = points[i].time - points[i - 1].time;
    ASSERT_GT(dt, 0.0);
    const double speed = (points[i].positions - points[i - 1].positions).cwiseAbs().maxCoeff() / dt;
    EXPECT_LE(speed, v * 1.02) << "at t = " << points[i].time;
    speeds.push_back(speed);
  }
  for (size_t i = 1; i < speeds.size(); ++i) {
    const double dt = points[i + 1].time - points[i].time;
    if (dt > 0.5 * step) {
      EXPECT_LE(std::abs(speeds[i] - speeds[i - 1]) / dt, a * 1.5) << "at t = " << points[i].time;
    }
  }
  EXPECT_THROW(timeParameterize(waypoints, 0, a, step), MotionError);
}

TEST(TimeParameterization, ShortMovesAreTriangular) {
  EXPECT_NEAR(restToRestDuration(0.1, 1.0, 2.0), 2 * std::sqrt(0.1 / 2.0), 1e-12);
  EXPECT_NEAR(restToRestDuration(2.0, 1.0, 2.0), 2.0 + 0.5, 1e-12);
}

TEST(MotionSettings, BadFilesNameTheFieldAndProblem) {
  auto document = core::loadDocument(GRAB_TAMP_CONFIG_DIR "/motion.yaml");
  document["planning"]["planner"] = "FMT";
  document["robot"]["rest_posture"] = {0.0, 1.0};
  document["limits"]["max_velocity"] = -1;
  try {
    MotionSettings::fromDocument(document, "motion.yaml");
    FAIL() << "accepted a broken file";
  } catch (const core::InputError& error) {
    const std::string message = error.what();
    for (const char* expected : {"planning.planner: unknown planner 'FMT'", "robot.rest_posture: must be a list of 7 numbers",
                                 "limits.max_velocity: must be in"})
      EXPECT_NE(message.find(expected), std::string::npos) << expected << " in\n" << message;
  }
}

TEST(KinematicModel, AModelWithoutTheArmIsAClearError) {
  auto settings = MotionSettings::load(GRAB_TAMP_CONFIG_DIR "/motion.yaml");
  settings.robot.arm_joints[2] = "elbow_twist";
  sim::SimWorld world(GRAB_TAMP_SCENES_DIR, "kitchen", "k01_counter_and_d1", 1);
  try {
    KinematicModel kinematics(world.model(), settings.robot);
    FAIL();
  } catch (const MotionError& error) {
    EXPECT_NE(std::string(error.what()).find("no joint 'elbow_twist'"), std::string::npos);
  }
}

}  // namespace
}  // namespace grab_tamp::motion
