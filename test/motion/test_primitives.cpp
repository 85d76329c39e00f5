// The action primitives in the simulated Kitchen, on what perception made
// of the rendered views; the process model (the evaluator's) decides whether
// a pour or a stir happened, and the goal checker whether a dish is served.
#include <gtest/gtest.h>

#include "grab_tamp/motion/motion_error.h"
#include "grab_tamp/sim/goal_checker.h"
#include "motion/sim_controller.h"

namespace grab_tamp::motion {
namespace {

const std::vector<std::string> kKitchenLabels{"cup", "mug", "bowl", "spoon", "stirrer", "coffee jar", "pitcher", "pot"};

// The perceived id of the object nearest the given point, as a plan names it.
std::string perceivedNear(const Belief& belief, const std::string& label, double x, double y) {
  std::string best;
  double distance = 0.1;
  for (const auto& [id, object] : belief.objects)
    if (object.label == label && std::hypot(object.position[0] - x, object.position[1] - y) < distance)
      distance = std::hypot(object.position[0] - x, object.position[1] - y), best = id;
  EXPECT_FALSE(best.empty()) << "perception saw no " << label << " near (" << x << ", " << y << ")";
  return best;
}

class KitchenPrimitives : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { ompl::RNG::setSeed(11); }  // before the first planner: the same motions every run

  KitchenPrimitives()
      : world(GRAB_TAMP_SCENES_DIR, "kitchen", "k01_counter_and_d1", 2),
        process(world, sim::ProcessSettings::load(GRAB_TAMP_SCENES_DIR "/process.yaml")), controller(world, &process),
        primitives(PrimitiveSettings::load(GRAB_TAMP_CONFIG_DIR "/primitives.yaml")),
        manipulator(world.model(), MotionSettings::load(GRAB_TAMP_CONFIG_DIR "/motion.yaml"), controller, 3) {
    world.openRegion("D1");  // inspected, as the coordinator leaves it
  }

  Belief perceived() { return test::perceivedBelief(world, kKitchenLabels, 5); }
  ActionExecutor executor(Belief belief) { return ActionExecutor(manipulator, std::move(belief), primitives, "kitchen"); }
  ActionExecutor executor() { return executor(perceived()); }

  sim::SimWorld world;
  sim::ProcessModel process;
  test::SimController controller;
  PrimitiveSettings primitives;
  Manipulator manipulator;
};

void expectSucceeded(const Outcome& outcome) { EXPECT_TRUE(outcome) << toString(outcome.failure) << ": " << outcome.detail; }

TEST_F(KitchenPrimitives, PouringThePitcherIntoTheCupGivesTheCupWater) {
  ActionExecutor run = executor();
  const std::string pitcher = perceivedNear(run.belief(), "pitcher", 1.0, 0.55);
  const std::string cup = perceivedNear(run.belief(), "cup", 1.0, -0.7);
  expectSucceeded(run.execute("pour", {pitcher, "water", cup, "countertop", "countertop"}));
  EXPECT_TRUE(process.state("cup_a").contents.count("water"));
  EXPECT_FALSE(process.state("mug_b").contents.count("water")) << "it poured into the mug as well";
  EXPECT_TRUE(world.held().empty());
}

// The coffee jar stands 25 cm beside the wide bowl: the pot, carried to the
// pour and tilted there, passes it with the planning margin, not at a hair's
// distance the arm's tracking error closes.
TEST_F(KitchenPrimitives, PouringThePotIntoTheWideBowlLeavesTheJarBesideItWhereItWas) {
  ActionExecutor run = executor();
  const std::string pot = perceivedNear(run.belief(), "pot", 1.2, -0.6);
  const std::string bowl = perceivedNear(run.belief(), "bowl", 1.0, 0.05);
  const int jar = mj_name2id(world.model(), mjOBJ_BODY, "coffee_jar_1");
  const Eigen::Vector3d jar_before = Eigen::Map<const Eigen::Vector3d>(world.data()->xpos + 3 * jar);
  expectSucceeded(run.execute("pour", {pot, "soup", bowl, "countertop", "countertop"}));
  EXPECT_TRUE(process.state("bowl_wide").contents.count("soup"));
  const Eigen::Vector3d jar_after = Eigen::Map<const Eigen::Vector3d>(world.data()->xpos + 3 * jar);
  EXPECT_LT((jar_after - jar_before).norm(), 0.005) << "the jar moved to " << jar_after.transpose();
}

TEST_F(KitchenPrimitives, StirringTheCupWithTheStirrerFromTheDrawerStirsIt) {
  ActionExecutor run = executor();
  const std::string stirrer = perceivedNear(run.belief(), "stirrer", 0.79, -0.5);
  const std::string cup = perceivedNear(run.belief(), "cup", 1.0, -0.7);
  expectSucceeded(run.execute("stir", {stirrer, cup, "d1", "countertop"}));
  EXPECT_TRUE(process.state("cup_a").stirred);
  EXPECT_TRUE(world.held().empty());
}

// Depth seen from a few views is uncertain, as in a trial's mug (7.1 +- 2.1
// cm of a true 8.5): a stroke to the floor as measured stops above the true one.
TEST_F(KitchenPrimitives, AStirReachesTheFloorThatAnUncertainDepthUnderestimates) {
  Belief belief = perceived();
  const std::string stirrer = perceivedNear(belief, "stirrer", 0.79, -0.5);
  const std::string cup = perceivedNear(belief, "cup", 1.0, -0.7);
  belief.object(cup)->cavity.inner_depth = core::Quantity{0.07, 0.021};  // the cup's is 0.09
  ActionExecutor run = executor(belief);
  expectSucceeded(run.execute("stir", {stirrer, cup, "d1", "countertop"}));
  EXPECT_TRUE(process.state("cup_a").stirred);
}

TEST_F(KitchenPrimitives, AServedBowlWithItsSpoonMeetsTheGoalAtItsPlace) {
  ActionExecutor run = executor();
  const std::string bowl = perceivedNear(run.belief(), "bowl", 1.0, -0.2);
  const std::string spoon = perceivedNear(run.belief(), "spoon", 0.65, -0.5);
  expectSucceeded(run.execute("serve", {bowl, "person_1", "countertop", "place_1"}));
  expectSucceeded(run.execute("insert-utensil", {spoon, bowl, "d1", "place_1"}));
  world.step(1.0);
  const auto goals = sim::checkGoals(world, process, 0.6);
  ASSERT_EQ(goals.size(), 4u);
  // Goal 3: a bowl with a utensil that fits at place_1; it holds no soup yet.
  EXPECT_NE(goals[2].detail.find("no object"), std::string::npos);
  EXPECT_FALSE(goals[2].satisfied);
  // The bowl rests on place_1's area with the spoon in it, as the evaluator
  // sees it: on the robot's side, leaving room for the cup.
  const int body = mj_name2id(world.model(), mjOBJ_BODY, "bowl_small");
  const double* site = world.data()->site_xpos + 3 * mj_name2id(world.model(), mjOBJ_SITE, "region_place_1");
  const auto& area = world.domain().findRegion("place_1")->area;
  EXPECT_LE(std::abs(world.data()->xpos[3 * body] - site[0]), area[0]);
  EXPECT_LE(std::abs(world.data()->xpos[3 * body + 1] - site[1]), area[1]);
  EXPECT_GT(std::abs(world.data()->xpos[3 * body + 1] - site[1]), 0.05);
}

// A place no stand reaches (the region's floor believed 3 m up): the serve's
// motion fails before the bowl is let go, and is recovered from and run
// again until step_attempts runs have failed.
TEST_F(KitchenPrimitives, AMotionFailureBeforeAnythingIsLetGoIsTriedAgainUpToStepAttempts) {
  Belief belief = perceived();
  const std::string bowl = perceivedNear(belief, "bowl", 1.0, -0.2);
  for (auto& [id, region] : belief.regions)
    if (id == "place_1") region.floor.z() = 3.0;
  std::vector<std::string> recoveries;
  manipulator.onPhase([&](const std::string& phase) {
    if (phase.rfind("recover", 0) == 0) recoveries.push_back(phase);
  });
  ActionExecutor run = executor(belief);
  const Outcome served = run.execute("serve", {bowl, "person_1", "countertop", "place_1"});
  EXPECT_EQ(served.failure, Failure::IkFailure) << served.detail;
  ASSERT_EQ(recoveries.size(), 2u);
  EXPECT_NE(recoveries[0].find("attempt 2 of 3 after IK failure: no standing pose reaches the place for"), std::string::npos)
      << recoveries[0];
  EXPECT_NE(recoveries[1].find("attempt 3 of 3"), std::string::npos) << recoveries[1];
  EXPECT_EQ(world.held(), "bowl_small") << "a failed place lets go of nothing";
}

// The tool cabinet closed, as the coordinator leaves a region it needs
// nothing from: its door stands before its floor's front, so the robot goes
// to a stand that reaches just before the front, and opens it from there.
TEST(WorkshopPrimitives, TheRobotGoesToTheClosedToolCabinetAndOpensIt) {
  ompl::RNG::setSeed(11);
  sim::SimWorld world(GRAB_TAMP_SCENES_DIR, "workshop", "w06_all_on_bench", 1);
  test::SimController controller(world);
  Manipulator manipulator(world.model(), MotionSettings::load(GRAB_TAMP_CONFIG_DIR "/motion.yaml"), controller, 3);
  ActionExecutor run(manipulator, test::perceivedBelief(world, {"screwdriver", "screw", "workpiece"}, 5),
                     PrimitiveSettings::load(GRAB_TAMP_CONFIG_DIR "/primitives.yaml"), "workshop");
  ASSERT_FALSE(world.isOpen("tool_cabinet"));
  expectSucceeded(run.execute("navigate", {"home", "tool_cabinet"}));
  expectSucceeded(run.execute("open-region", {"tool_cabinet"}));
  EXPECT_TRUE(world.isOpen("tool_cabinet"));
}

TEST(Primitives, BadBindingsAreNamedByPath) {
  const auto bad = core::Json::parse(R"({"motion": {"pour_tilt": 1.5, "pour_ready_tilt": 1.6, "pour_clearance": 0.03, "stir_strokes": 2,
      "stir_above_floor": 0.004, "hover": 0.05, "insert_depth": 0.03, "fasten_turn": 1.5, "step_attempts": 0},
      "domains": {"kitchen": {"pour": {"primitive": "pour", "object": 0},
                              "serve": {"primitive": "teleport", "object": 0}},
                  "living_room": {"navigate": {"primitive": "navigate", "region": 1, "toward": ["seat"]},
                                  "place-on-support": {"primitive": "place", "object": 0, "target": 1, "toward": ["seat"]}}}})");
  try {
    PrimitiveSettings::fromDocument(bad, "primitives.yaml");
    FAIL() << "bad bindings were accepted";
  } catch (const core::InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("domains.kitchen.pour: primitive pour needs a target position"), std::string::npos) << message;
    EXPECT_NE(message.find("domains.kitchen.serve.primitive: unknown primitive 'teleport'"), std::string::npos) << message;
    EXPECT_NE(message.find("motion.pour_ready_tilt"), std::string::npos) << "beyond pour_tilt: " << message;
    EXPECT_NE(message.find("motion.step_attempts"), std::string::npos) << "a step runs at least once: " << message;
    EXPECT_NE(message.find("domains.living_room.navigate.toward: only a place chooses its spot toward something"),
              std::string::npos) << message;
    EXPECT_NE(message.find("domains.living_room.place-on-support.within"), std::string::npos) << "toward needs a reach: " << message;
  }
}

TEST_F(KitchenPrimitives, UnknownActionsAndObjectsArePreconditionFailures) {
  ActionExecutor run = executor(Belief{{}, test::regionsOf(world)});
  const Outcome unbound = run.execute("juggle", {"cup_1"});
  EXPECT_EQ(unbound.failure, Failure::PreconditionNotMet);
  EXPECT_NE(unbound.detail.find("no primitive executes action 'juggle'"), std::string::npos);
  const Outcome unknown = run.execute("serve", {"cup_7", "person_1", "countertop", "place_1"});
  EXPECT_EQ(unknown.failure, Failure::PreconditionNotMet);
  EXPECT_NE(unknown.detail.find("object cup_7 is not in the belief"), std::string::npos) << unknown.detail;
  EXPECT_THROW(ActionExecutor(manipulator, Belief{}, primitives, "garden"), MotionError);
}

}  // namespace
}  // namespace grab_tamp::motion
