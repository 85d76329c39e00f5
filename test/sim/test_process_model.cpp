// The process model on scripted physical states: objects are posed by hand
// (no physics step), and the rules decide what that earns.
#include <gtest/gtest.h>

#include <cmath>

#include "grab_tamp/sim/goal_checker.h"
#include "grab_tamp/sim/process_model.h"

namespace grab_tamp::test {
namespace {

using namespace grab_tamp::sim;

const std::string kScenes = GRAB_TAMP_SCENES_DIR;

ProcessSettings settings() { return ProcessSettings::load(kScenes + "/process.yaml"); }

// Poses a free object: position and a rotation of `angle` about `axis`.
void pose(SimWorld& world, const std::string& object, const mjtNum position[3], const mjtNum axis[3] = nullptr,
          double angle = 0) {
  const int body = requireId(world.model(), mjOBJ_BODY, object);
  mjtNum* qpos = world.data()->qpos + world.model()->jnt_qposadr[world.model()->body_jntadr[body]];
  mju_copy3(qpos, position);
  const mjtNum up[3] = {0, 0, 1};
  mju_axisAngle2Quat(qpos + 3, axis ? axis : up, angle);
  mj_forward(world.model(), world.data());
}

mjtNum openingOf(SimWorld& world, const std::string& vessel, int k) {
  mjtNum rim[3];
  ObjectFrames::opening(world, *world.variant().findObject(vessel), rim);
  return rim[k];
}

class KitchenProcess : public ::testing::Test {
 protected:
  SimWorld world{kScenes, "kitchen", "k01_counter_and_d1", 1};
  ProcessModel process{world, settings()};

  // Holds `source` upside down 5 cm above the cup's rim (the source's rim is at its body's +z).
  void pourInto(const std::string& source, const std::string& target) {
    const double height = world.variant().findObject(source)->size.at("height");
    const mjtNum at[3] = {openingOf(world, target, 0), openingOf(world, target, 1), openingOf(world, target, 2) + 0.05 + height};
    const mjtNum axis[3] = {1, 0, 0};
    pose(world, source, at, axis, 3.14159);
    process.update(world);
  }
  // Stands the stirrer upright in the cup, its lower end `above_floor` over the inner floor.
  void stirIn(const std::string& stirrer, const std::string& cup, double above_floor) {
    const ObjectSpec& spec = *world.variant().findObject(cup);
    const double floor = openingOf(world, cup, 2) - spec.size.at("depth");
    const double half = world.variant().findObject(stirrer)->size.at("length") / 2;
    const mjtNum at[3] = {openingOf(world, cup, 0), openingOf(world, cup, 1), floor + above_floor + half};
    const mjtNum axis[3] = {0, 1, 0};
    pose(world, stirrer, at, axis, 3.14159 / 2);
    process.update(world);
  }
};

TEST_F(KitchenProcess, SourcesStartWithTheirContents) {
  EXPECT_EQ(process.state("pitcher_1").contents, (std::set<std::string>{"water"}));
  EXPECT_EQ(process.state("coffee_jar_1").contents, (std::set<std::string>{"coffee"}));
  EXPECT_TRUE(process.state("cup_a").contents.empty());
}

TEST_F(KitchenProcess, PouringNeedsTheTiltAndTheOpeningOverTheTarget) {
  // Upright above the cup: nothing flows.
  const mjtNum above[3] = {openingOf(world, "cup_a", 0), openingOf(world, "cup_a", 1), openingOf(world, "cup_a", 2) + 0.05};
  pose(world, "pitcher_1", above);
  process.update(world);
  EXPECT_TRUE(process.state("cup_a").contents.empty());
  // Tilted over, but above the other cup.
  pourInto("pitcher_1", "mug_b");
  EXPECT_TRUE(process.state("cup_a").contents.empty());
  EXPECT_EQ(process.state("mug_b").contents, (std::set<std::string>{"water"}));
  pourInto("coffee_jar_1", "cup_a");
  EXPECT_EQ(process.state("cup_a").contents, (std::set<std::string>{"coffee"}));
}

TEST_F(KitchenProcess, StirringCountsOnlyAtTheBottomAndAPourUndoesIt) {
  pourInto("coffee_jar_1", "cup_a");
  stirIn("stirrer_1", "cup_a", 0.03);  // inside, but 3 cm short of the floor
  EXPECT_FALSE(process.state("cup_a").stirred);
  stirIn("stirrer_1", "cup_a", 0.005);
  EXPECT_TRUE(process.state("cup_a").stirred);
  pourInto("pitcher_1", "cup_a");  // the stirrer still stands in it: no new stroke
  EXPECT_EQ(process.state("cup_a").contents, (std::set<std::string>{"coffee", "water"}));
  EXPECT_FALSE(process.state("cup_a").stirred);
  stirIn("stirrer_1", "cup_a", 0.03);
  stirIn("stirrer_1", "cup_a", 0.004);  // another stroke to the bottom
  EXPECT_TRUE(process.state("cup_a").stirred);
}

class WorkshopProcess : public ::testing::Test {
 protected:
  void fastenWith(SimWorld& world, ProcessModel& process, const std::string& screw, const std::string& driver) {
    const ObjectSpec& workpiece = *world.variant().findObject("workpiece_1");
    mjtNum hole[3];
    const mjtNum top[3] = {0, 0, workpiece.size.at("height")};
    ObjectFrames::point(world, "workpiece_1", top, hole);
    const double length = world.variant().findObject(screw)->size.at("length");
    const mjtNum screw_at[3] = {hole[0], hole[1], hole[2] - length + 0.004};  // the head just above the top
    pose(world, screw, screw_at);
    // The driver points straight down: a quarter turn about y takes its tip (body (L, 0, r)) to (r, 0, -L).
    const ObjectSpec& spec = *world.variant().findObject(driver);
    const mjtNum axis[3] = {0, 1, 0};
    const mjtNum driver_at[3] = {hole[0] - spec.size.at("handle_radius"), hole[1], screw_at[2] + length + spec.size.at("length")};
    pose(world, driver, driver_at, axis, 3.14159 / 2);
    process.update(world);
  }
};

TEST_F(WorkshopProcess, AFittingDriverOnAScrewInTheHoleFastensIt) {
  SimWorld world(kScenes, "workshop", "w03_flat_distractor", 1);
  ProcessModel process(world, settings());
  fastenWith(world, process, "screw_phillips_1", "driver_flat_1");
  EXPECT_FALSE(process.state("screw_phillips_1").fastened);  // a flat tip on a Phillips head
  fastenWith(world, process, "screw_phillips_1", "driver_phillips_1");
  EXPECT_TRUE(process.state("screw_phillips_1").fastened);
  EXPECT_TRUE(process.state("driver_phillips_1").used);
  EXPECT_FALSE(process.state("driver_flat_1").used);
}

TEST_F(WorkshopProcess, AScrewTooThinForTheHoleDoesNotHold) {
  SimWorld world(kScenes, "workshop", "w10_no_screw", 1);
  ProcessModel process(world, settings());
  fastenWith(world, process, "screw_thin_1", "driver_phillips_1");
  EXPECT_FALSE(process.state("screw_thin_1").fastened);
}

// Places an object upright on a region's floor (or a table top), offset by (dx, dy).
void placeAt(SimWorld& world, const std::string& object, const double base[3], double dx, double dy) {
  const mjtNum at[3] = {base[0] + dx, base[1] + dy, base[2] + 0.003};
  pose(world, object, at);
}

const double* siteOf(SimWorld& world, const std::string& region) {
  return world.data()->site_xpos + 3 * requireId(world.model(), mjOBJ_SITE, world.domain().findRegion(region)->site);
}

TEST_F(KitchenProcess, TheGoalCheckerCreditsOnlyWhatWasEarnedAndWhereItIs) {
  const auto satisfied = [&] {
    std::vector<bool> flags;
    for (const auto& result : checkGoals(world, process, 1.0)) flags.push_back(result.satisfied);
    return flags;
  };
  EXPECT_EQ(satisfied(), (std::vector<bool>{false, false, false, false}));
  pourInto("coffee_jar_1", "cup_a");
  pourInto("pitcher_1", "cup_a");
  stirIn("stirrer_1", "cup_a", 0.004);
  placeAt(world, "cup_a", siteOf(world, "place_1"), 0, 0);
  stirIn("stirrer_1", "mug_b", 0.05);  // out of cup_a, so it does not travel along
  EXPECT_EQ(satisfied(), (std::vector<bool>{true, false, false, false}));
  pourInto("soup_pot_1", "bowl_small");
  placeAt(world, "bowl_small", siteOf(world, "place_2"), 0, 0);
  const std::string missing_spoon = checkGoals(world, process, 1.0)[3].detail;
  EXPECT_NE(missing_spoon.find("bowl_small has no fitting utensil in it"), std::string::npos) << missing_spoon;
  EXPECT_NE(missing_spoon.find("bowl_wide is not in place_2"), std::string::npos) << missing_spoon;
  const std::string mug_elsewhere = checkGoals(world, process, 1.0)[1].detail;
  EXPECT_NE(mug_elsewhere.find("mug_b is not in place_2 (it is at "), std::string::npos) << mug_elsewhere;
  const ObjectSpec& bowl = *world.variant().findObject("bowl_small");
  const mjtNum spoon_at[3] = {siteOf(world, "place_2")[0], siteOf(world, "place_2")[1],
                              siteOf(world, "place_2")[2] + 0.01 + bowl.size.at("height") - bowl.size.at("depth") + 0.08};
  const mjtNum axis[3] = {0, 1, 0};
  pose(world, "spoon_narrow", spoon_at, axis, 1.2);
  process.update(world);
  const auto results = checkGoals(world, process, 1.0);
  EXPECT_TRUE(results[3].satisfied) << results[3].detail;
  EXPECT_EQ(results[3].detail, "bowl_small satisfies it");
}

TEST(GoalChecker, LivingRoomSettingsNearEachSeatAndTheRemoteBetweenThem) {
  SimWorld world(kScenes, "living_room", "l01_sideboard", 1);
  ProcessModel process(world, settings());
  EXPECT_FALSE(checkGoals(world, process, 1.0)[0].satisfied);
  const auto topOf = [&](const std::string& table) {
    const double* p = world.data()->xpos + 3 * requireId(world.model(), mjOBJ_BODY, table);
    return std::vector<double>{p[0], p[1], p[2] + world.variant().findObject(table)->size.at("height")};
  };
  const auto left = topOf("left_side_table"), right = topOf("right_side_table"), shared = topOf("coffee_table");
  placeAt(world, "cup_1", left.data(), -0.1, 0);
  placeAt(world, "plate_1", left.data(), 0.1, 0);
  placeAt(world, "cup_2", right.data(), -0.1, 0);
  placeAt(world, "plate_2", right.data(), 0.1, 0);
  placeAt(world, "remote_1", shared.data(), 0, 0);
  for (const auto& result : checkGoals(world, process, 1.0)) EXPECT_TRUE(result.satisfied) << result.goal;
  placeAt(world, "remote_1", left.data(), 0, 0.1);  // now out of reach of the right seat
  EXPECT_FALSE(checkGoals(world, process, 1.0)[4].satisfied);
}

TEST_F(WorkshopProcess, TheFasteningAndTheReturnedDriverAreCredited) {
  SimWorld world(kScenes, "workshop", "w01_driver_in_cabinet", 1);
  ProcessModel process(world, settings());
  process.setHeld("driver_phillips_1", true);
  fastenWith(world, process, "screw_phillips_1", "driver_phillips_1");
  auto results = checkGoals(world, process, 1.0);
  EXPECT_TRUE(results[0].satisfied) << results[0].detail;
  EXPECT_FALSE(results[1].satisfied);  // the robot still holds the driver
  placeAt(world, "driver_phillips_1", siteOf(world, "workbench"), 0, -0.4);
  process.setHeld("driver_phillips_1", false);
  results = checkGoals(world, process, 1.0);
  EXPECT_TRUE(results[1].satisfied) << results[1].detail;
}

// Stands the stirrer upright between the open pads, closes them on it and
// welds it to the hand; returns its body.
int holdUprightStirrer(SimWorld& world) {
  world.setJointTargets({"finger_left", "finger_right"}, {0.04, 0.04});
  world.step(0.5);
  const int site = requireId(world.model(), mjOBJ_SITE, "grasp_site");
  const mjtNum* grasp = world.data()->site_xpos + 3 * site;
  const mjtNum* frame = world.data()->site_xmat + 9 * site;  // row-major: column 0 is the approach
  const mjtNum approach[3] = {frame[0], frame[3], frame[6]};
  EXPECT_LT(approach[2], -0.9) << "the hand of the home posture points down";
  const mjtNum axis[3] = {0, 1, 0};
  const mjtNum at[3] = {grasp[0] - 0.03 * approach[0], grasp[1] - 0.03 * approach[1], grasp[2] - 0.03 * approach[2]};
  pose(world, "stirrer_1", at, axis, 3.14159 / 2);  // upright, along the approach
  world.setJointTargets({"finger_left", "finger_right"}, {0.0, 0.0});
  world.step(0.3);
  EXPECT_EQ(world.objectBetweenFingers(), "stirrer_1");
  world.attach("stirrer_1");
  return requireId(world.model(), mjOBJ_BODY, "stirrer_1");
}

TEST(Grasping, ClosedFingersOnAnObjectWeldItToTheHandUntilReleased) {
  SimWorld world(kScenes, "kitchen", "k01_counter_and_d1", 1);
  const int body = holdUprightStirrer(world);
  world.setJointTargets({"arm_4"}, {1.2});  // raise the forearm: the stirrer goes along
  const double before = world.data()->xpos[3 * body + 2];
  world.step(1.0);
  EXPECT_GT(world.data()->xpos[3 * body + 2], before + 0.05);
  EXPECT_EQ(world.held(), "stirrer_1");
  world.detach();
  world.setJointTargets({"finger_left", "finger_right"}, {0.045, 0.045});
  world.step(1.0);
  EXPECT_LT(world.data()->xpos[3 * body + 2], before);  // released, it falls
  EXPECT_TRUE(world.held().empty());
}

// Opening the hand lets go of the object only once neither pad touches it:
// until then the weld holds it where the squeezing pads would push it.
TEST(Grasping, AReleasedObjectIsLetGoOnceThePadsNoLongerTouchIt) {
  SimWorld world(kScenes, "kitchen", "k01_counter_and_d1", 1);
  const int body = holdUprightStirrer(world);
  const mjtNum start[3] = {world.data()->xpos[3 * body], world.data()->xpos[3 * body + 1], world.data()->xpos[3 * body + 2]};
  world.release(0.09);
  world.step(world.model()->opt.timestep);
  EXPECT_EQ(world.held(), "stirrer_1") << "let go while the pads still press on it";
  double moved_while_held = 0;
  const double deadline = world.data()->time + 1.0;
  while (!world.held().empty() && world.data()->time < deadline) {
    moved_while_held = std::max(moved_while_held, mju_dist3(start, world.data()->xpos + 3 * body));
    world.step(world.model()->opt.timestep);
  }
  EXPECT_TRUE(world.held().empty()) << "never let go";
  EXPECT_TRUE(world.objectBetweenFingers().empty());
  EXPECT_LT(moved_while_held, 0.002);
  world.step(0.5);
  EXPECT_LT(world.data()->xpos[3 * body + 2], start[2] - 0.01);  // let go, it falls
}

TEST(ProcessSettings, MissingThresholdsAreNamed) {
  core::Json document = core::loadDocument(kScenes + "/process.yaml");
  document.erase("stir_floor");
  document["pour_tilt"] = -1;
  try {
    ProcessSettings::fromDocument(document, "process.yaml");
    FAIL() << "no error";
  } catch (const core::InputError& error) {
    EXPECT_NE(std::string(error.what()).find("process.yaml: stir_floor: required threshold is missing"), std::string::npos);
    EXPECT_NE(std::string(error.what()).find("process.yaml: pour_tilt: must be > 0"), std::string::npos);
  }
}

// A screw let go upright a little above the hole, up to 6 mm off its axis,
// slides down the countersink into it and seats there by its head, on the
// axis, as the fastening needs it.
TEST(WorkshopPhysics, AScrewLetGoOffTheHolesAxisSlidesDownTheCountersinkAndSeats) {
  for (double off : {0.0, 0.003, 0.006}) {
    SimWorld world(kScenes, "workshop", "w01_driver_in_cabinet", 1);
    const mjtNum top_local[3] = {0, 0, world.variant().findObject("workpiece_1")->size.at("height")};
    mjtNum top[3];
    ObjectFrames::point(world, "workpiece_1", top_local, top);
    const mjtNum tip[3] = {top[0] + 0.8 * off, top[1] + 0.6 * off, top[2] + 0.003};
    pose(world, "screw_phillips_1", tip);
    world.step(2.0);
    const mjtNum head_local[3] = {0, 0, world.variant().findObject("screw_phillips_1")->size.at("length")};
    mjtNum head[3];
    ObjectFrames::point(world, "screw_phillips_1", head_local, head);
    EXPECT_LT(std::hypot(head[0] - top[0], head[1] - top[1]), 0.001) << "let go " << off << " m off the axis";
    EXPECT_NEAR(head[2] - top[2], -0.003, 0.0015) << "let go " << off << " m off the axis: the head does not seat on the countersink";
  }
}

}  // namespace
}  // namespace grab_tamp::test
