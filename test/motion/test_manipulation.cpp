// Manipulation in the simulated Kitchen: the objects are known only from
// perception (the sim detector and the geometry on rendered depth), the
// motions are planned by the motion library and executed by MuJoCo's
// position actuators. Only the final check reads the simulator.
#include <gtest/gtest.h>

#include "grab_tamp/motion/manipulator.h"
#include "grab_tamp/perception/observation.h"
#include "motion/sim_controller.h"

namespace grab_tamp::motion {
namespace {

using test::SimController;

core::ObjectEvidence observed(sim::SimWorld& world, const std::string& label) {
  const auto settings = perception::PerceptionSettings::load(GRAB_TAMP_CONFIG_DIR "/perception.yaml");
  perception::ObservationPipeline pipeline(settings, perception::makeDetector(settings, 5));
  std::mt19937 noise(5);
  for (const auto& object : pipeline.observe(test::sensorFrames(world, 0.001, noise), {label}))
    if (object.label == label) return object;
  ADD_FAILURE() << "perception saw no " << label;
  return {};
}

TEST(Manipulation, PicksTheCupAndPlacesItUprightOnAFreeSpotOfTheCounter) {
  ompl::RNG::setSeed(7);  // before the process's first planner: the same motions every run
  sim::SimWorld world(GRAB_TAMP_SCENES_DIR, "kitchen", "k01_counter_and_d1", 2);
  const core::ObjectEvidence cup = observed(world, "cup");  // 8 cm: the fingers open to 9
  ASSERT_TRUE(cup.extents.height);
  SimController controller(world);
  Manipulator manipulator(world.model(), MotionSettings::load(GRAB_TAMP_CONFIG_DIR "/motion.yaml"), controller, 3);
  std::vector<std::string> phases;
  manipulator.onPhase([&](const std::string& phase) { phases.push_back(phase); });
  const Outcome picked = manipulator.pick(cup);
  ASSERT_TRUE(picked) << toString(picked.failure) << ": " << picked.detail;
  EXPECT_EQ(manipulator.held(), "cup_a");
  // 9 cm along the counter, between where the cup stood and the mug.
  const Eigen::Vector3d target(1.0, -0.6, cup.position[2] - cup.extents.height->value / 2);
  const Outcome placed = manipulator.place(target);
  ASSERT_TRUE(placed) << toString(placed.failure) << ": " << placed.detail;
  EXPECT_EQ(phases, (std::vector<std::string>{"approach", "grasp", "lift", "transport", "lower", "release", "retreat"}));
  world.step(1.0);
  // The evaluator's view: the cup rests upright on the counter at the target.
  const int body = mj_name2id(world.model(), mjOBJ_BODY, "cup_a");
  const double* p = world.data()->xpos + 3 * body;
  const double* z_axis_z = world.data()->xmat + 9 * body + 8;
  EXPECT_NEAR(p[0], target.x(), 0.03);
  EXPECT_NEAR(p[1], target.y(), 0.03);
  EXPECT_GT(*z_axis_z, 0.98) << "the cup is not upright";
  EXPECT_TRUE(world.held().empty());
  const double* velocity = world.data()->cvel + 6 * body;
  EXPECT_LT(std::hypot(velocity[3], std::hypot(velocity[4], velocity[5])), 0.01) << "the cup is still moving";
}

// Perception's `label`, picked by a manipulator of its own: the hand holds `body`.
void pickSeen(sim::SimWorld& world, const std::string& label, const std::string& body) {
  const core::ObjectEvidence object = observed(world, label);
  SimController controller(world);
  Manipulator manipulator(world.model(), MotionSettings::load(GRAB_TAMP_CONFIG_DIR "/motion.yaml"), controller, 3);
  const Outcome picked = manipulator.pick(object);
  ASSERT_TRUE(picked) << toString(picked.failure) << ": " << picked.detail;
  ASSERT_EQ(manipulator.held(), body);
  ASSERT_EQ(world.held(), body);
}

// The stirrer on the floor of the Kitchen's bin, 0.4 m up on its stand: the
// arm reaches down into the bin and lifts it out over the walls.
TEST(Manipulation, PicksTheStirrerOffTheBinsFloor) {
  ompl::RNG::setSeed(7);
  sim::SimWorld world(GRAB_TAMP_SCENES_DIR, "kitchen", "k06_stirrer_in_bin", 1);
  world.openRegion("B1");
  ASSERT_NO_FATAL_FAILURE(pickSeen(world, "stirrer", "stirrer_1"));
  const double* p = world.data()->xpos + 3 * mj_name2id(world.model(), mjOBJ_BODY, "stirrer_1");
  EXPECT_GT(p[2], 0.45) << "the stirrer was not lifted off the bin's floor";
}

// The pose of `body` in the hand's frame: position and rotation angle.
std::pair<Eigen::Vector3d, Eigen::Quaterniond> inHand(const sim::SimWorld& world, const char* body) {
  const mjData* d = world.data();
  const int hand = mj_name2id(world.model(), mjOBJ_BODY, sim::kHandBody), object = mj_name2id(world.model(), mjOBJ_BODY, body);
  const Eigen::Quaterniond hand_turn(d->xquat[4 * hand], d->xquat[4 * hand + 1], d->xquat[4 * hand + 2], d->xquat[4 * hand + 3]);
  const Eigen::Quaterniond object_turn(d->xquat[4 * object], d->xquat[4 * object + 1], d->xquat[4 * object + 2], d->xquat[4 * object + 3]);
  const Eigen::Vector3d offset = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * object) - Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * hand);
  return {hand_turn.conjugate() * offset, hand_turn.conjugate() * object_turn};
}

// A heavy pot held by its rim stays where the hand holds it: the weld, not
// the squeezing fingers, holds it, and it does not rattle in the hand.
TEST(Manipulation, APotHeldByItsRimStaysPutInTheHand) {
  ompl::RNG::setSeed(7);
  sim::SimWorld world(GRAB_TAMP_SCENES_DIR, "kitchen", "k01_counter_and_d1", 2);
  ASSERT_NO_FATAL_FAILURE(pickSeen(world, "pot", "soup_pot_1"));
  const auto [offset, turn] = inHand(world, "soup_pot_1");
  double moved = 0, turned = 0;
  for (int sample = 0; sample < 50; ++sample) {
    world.step(0.02);
    const auto [now_offset, now_turn] = inHand(world, "soup_pot_1");
    moved = std::max(moved, (now_offset - offset).norm());
    turned = std::max(turned, now_turn.angularDistance(turn));
  }
  EXPECT_LT(moved, 0.003) << "metres the pot moved in the hand";
  EXPECT_LT(turned, 0.02) << "radians the pot turned in the hand";
}

// An object the detector might have reported, standing on the counter.
core::ObjectEvidence phantomCup(double x, double y, double z = 0.97) {
  core::ObjectEvidence cup;
  cup.id = "cup_9";
  cup.label = "cup";
  cup.position = {x, y, z};
  cup.extents = {core::Quantity{0.08, 0.002}, core::Quantity{0.08, 0.002}, core::Quantity{0.1, 0.002}};
  return cup;
}

class ManipulationFailures : public ::testing::Test {
 protected:
  ManipulationFailures()
      : world(GRAB_TAMP_SCENES_DIR, "kitchen", "k01_counter_and_d1", 2), controller(world),
        settings(MotionSettings::load(GRAB_TAMP_CONFIG_DIR "/motion.yaml")) {}

  sim::SimWorld world;
  SimController controller;
  MotionSettings settings;
};

TEST_F(ManipulationFailures, PlacingWithAnEmptyHandIsAPreconditionFailure) {
  Manipulator manipulator(world.model(), settings, controller, 3);
  EXPECT_EQ(manipulator.place(Eigen::Vector3d(1.2, -0.3, 0.92)).failure, Failure::PreconditionNotMet);
}

TEST_F(ManipulationFailures, ClosingOnAnObjectThatIsNotThereLosesTheGrasp) {
  Manipulator manipulator(world.model(), settings, controller, 3);
  const Outcome picked = manipulator.pick(phantomCup(1.0, -0.6));  // a free spot of the counter
  EXPECT_EQ(picked.failure, Failure::GraspLost) << picked.detail;
  EXPECT_TRUE(manipulator.held().empty());
}

TEST_F(ManipulationFailures, AnObjectOutOfReachIsAnIkFailure) {
  Manipulator manipulator(world.model(), settings, controller, 3);
  const Outcome picked = manipulator.pick(phantomCup(1.32, -0.5, 1.86));  // on top of wall cabinet C1
  EXPECT_EQ(picked.failure, Failure::IkFailure) << picked.detail;
  // The reason tells what the search for a stand met: where to look next.
  EXPECT_NE(picked.detail.find("no standing pose reaches a grasp of"), std::string::npos) << picked.detail;
  EXPECT_NE(picked.detail.find("stands drawn, "), std::string::npos) << picked.detail;
  EXPECT_NE(picked.detail.find(" free of the world in the driving posture, "), std::string::npos) << picked.detail;
  const StandTally& tally = manipulator.lastStandSearch();
  EXPECT_GT(tally.drawn, 0);
  EXPECT_GE(tally.drawn, tally.free);
  EXPECT_GE(tally.free, tally.in_reach);
}

TEST_F(ManipulationFailures, AGoalInsideTheCounterIsACollision) {
  Manipulator manipulator(world.model(), settings, controller, 3);
  ASSERT_TRUE(manipulator.driveBase({0.45, -0.3, 0.0}));
  const Outcome moved = manipulator.moveArmTo(Eigen::VectorXd::Zero(7));  // straight ahead at counter height
  EXPECT_EQ(moved.failure, Failure::Collision);
  EXPECT_NE(moved.detail.find("goal in collision"), std::string::npos) << moved.detail;
}

// Facing the counter 53 cm from it, the tucked hand is within the margin of
// its top: the base goes to the free pose next to the goal instead.
TEST_F(ManipulationFailures, ABaseGoalWithinTheMarginOfTheCounterEndsNextToIt) {
  const BasePose goal{0.53, 0.0, 0.0};
  KinematicModel kinematics(world.model(), settings.robot);
  kinematics.setWorldState(world.data()->qpos);
  CollisionWorld collisions(kinematics, settings.planning.collision_margin);
  kinematics.setBase(goal);
  collisions.refreshWorld();
  ASSERT_TRUE(collisions.armInCollision(kinematics.restPosture()));
  Manipulator manipulator(world.model(), settings, controller, 3);
  const Outcome driven = manipulator.driveBase(goal);
  ASSERT_TRUE(driven) << toString(driven.failure) << ": " << driven.detail;
  const double off = std::hypot(world.jointPosition("base_x") - goal.x, world.jointPosition("base_y") - goal.y);
  EXPECT_GT(off, 0.01);
  EXPECT_LT(off, 0.07);
}

// A hand pointing down over the counter, sent straight down into it: the
// wrist would follow the fingers in. Checked, nothing moves; until blocked,
// the hand stops while the wrist is still clear of the top.
TEST_F(ManipulationFailures, AStraightMotionThatWouldBringAnArmLinkIntoTheCounterIsACollision) {
  Manipulator manipulator(world.model(), settings, controller, 3);
  ASSERT_TRUE(manipulator.driveBase({0.45, -0.3, 0.0}));
  Eigen::Isometry3d over = Eigen::Isometry3d::Identity();
  over.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  over.translation() = Eigen::Vector3d(0.95, -0.3, 1.15);
  ASSERT_TRUE(manipulator.moveArmToPose(over));
  const int site = mj_name2id(world.model(), mjOBJ_SITE, "grasp_site");
  const auto handHeight = [&] { return world.data()->site_xpos[3 * site + 2]; };
  const double start = handHeight();
  Eigen::Isometry3d into = over;
  into.translation().z() = 0.8;  // 12 cm under the counter's top
  const Outcome blocked = manipulator.moveHandStraight(into);
  EXPECT_EQ(blocked.failure, Failure::Collision);
  EXPECT_NE(blocked.detail.find("would bring"), std::string::npos) << blocked.detail;
  EXPECT_NEAR(handHeight(), start, 0.005);
  const Outcome partway = manipulator.moveHandStraight(into, Manipulator::Way::UntilBlocked);
  ASSERT_TRUE(partway) << toString(partway.failure) << ": " << partway.detail;
  EXPECT_LT(handHeight(), start - 0.05);
  EXPECT_GT(handHeight(), 0.92);  // the counter's top
}

// A free arm configuration the straight joint-space line from `from` cannot reach.
Eigen::VectorXd goalBehindAnObstacle(sim::SimWorld& world, const MotionSettings& settings, const Eigen::VectorXd& from) {
  KinematicModel kinematics(world.model(), settings.robot);
  kinematics.setWorldState(world.data()->qpos);
  CollisionWorld collisions(kinematics, settings.planning.collision_margin);
  collisions.refreshWorld();
  std::mt19937 rng(5);
  for (;;) {
    const Eigen::VectorXd q = kinematics.randomArm(rng);
    if (collisions.armInCollision(q)) continue;
    for (double t = 0.05; t < 1.0; t += 0.05)
      if (collisions.armInCollision(from + t * (q - from))) return q;
  }
}

TEST_F(ManipulationFailures, NoPathWithinTheTimeLimitOrTheCheckBudgetIsAPlanningTimeout) {
  Eigen::VectorXd arm(7);
  for (int i = 0; i < 7; ++i) arm[i] = world.jointPosition(settings.robot.arm_joints[i]);
  const Eigen::VectorXd goal = goalBehindAnObstacle(world, settings, arm);
  for (const auto& [timeout, max_checks] : {std::pair{1e-4, 0L}, std::pair{60.0, 20L}}) {
    settings.planning.timeout = timeout;
    settings.planning.max_checks = max_checks;
    Manipulator manipulator(world.model(), settings, controller, 3);
    const Outcome moved = manipulator.moveArmTo(goal);
    EXPECT_EQ(moved.failure, Failure::PlanningTimeout) << "timeout " << timeout << " s, " << max_checks << " checks: " << moved.detail;
  }
}

}  // namespace
}  // namespace grab_tamp::motion
