// The closer look in the simulated Living Room: the robot stands near a
// perceived cup and aims its head camera at it, and the head camera's
// image, perceived, measures the cup's rim from above.
#include <gtest/gtest.h>

#include "grab_tamp/motion/look.h"
#include "grab_tamp/perception/observation.h"
#include "grab_tamp/sim/robot_links.h"
#include "motion/sim_controller.h"

namespace grab_tamp::motion {
namespace {

using test::SimController;

perception::PerceptionSettings perceptionSettings() {
  return perception::PerceptionSettings::load(GRAB_TAMP_CONFIG_DIR "/perception.yaml");
}

MotionSettings motionSettings() { return MotionSettings::load(GRAB_TAMP_CONFIG_DIR "/motion.yaml"); }

std::vector<core::ObjectEvidence> seenByTheSceneCameras(sim::SimWorld& world, const std::vector<std::string>& labels) {
  const auto settings = perceptionSettings();
  perception::ObservationPipeline pipeline(settings, perception::makeDetector(settings, 3));
  std::mt19937 noise(3);
  return pipeline.observe(test::sensorFrames(world, 0.001, noise), labels);
}

// The distance from `point` to the camera's optical axis (its -z), and how far ahead along it the point lies.
std::pair<double, double> offAxis(const Eigen::Isometry3d& camera, const Eigen::Vector3d& point) {
  const Eigen::Vector3d axis = -camera.linear().col(2), to = point - camera.translation();
  return {(to - to.dot(axis) * axis).norm(), to.dot(axis)};
}

TEST(HeadAim, PutsTheTargetOnTheOpticalAxisAndRefusesWhatTheTiltCannotReach) {
  sim::SimWorld world(GRAB_TAMP_SCENES_DIR, "kitchen", "k01_counter_and_d1", 0);
  HeadAim aim(world.model(), motionSettings());
  const BasePose base{0.2, -0.3, 0.4};
  for (const Eigen::Vector3d& target : {Eigen::Vector3d(1.2, 0.5, 0.6), Eigen::Vector3d(0.6, 0.6, 0.9), Eigen::Vector3d(0.9, -0.6, 1.4)}) {
    const auto angles = aim.at(base, target);
    ASSERT_TRUE(angles) << target.transpose();
    const auto [off, ahead] = offAxis(aim.cameraPose(base, *angles), target);
    EXPECT_LT(off, 1e-3) << target.transpose();
    EXPECT_GT(ahead, 0) << target.transpose();
  }
  EXPECT_FALSE(aim.at(base, Eigen::Vector3d(0.25, -0.3, 3.0)));  // straight above the head
}

TEST(Look, StandsNearAPerceivedCupAndItsImageMeasuresTheCup) {
  ompl::RNG::setSeed(11);
  sim::SimWorld world(GRAB_TAMP_SCENES_DIR, "living_room", "l06_remote_on_side_table", 0);
  const auto settings = perceptionSettings();
  perception::ObservationPipeline pipeline(settings, perception::makeDetector(settings, 3));
  std::mt19937 noise(3);
  const auto seen = pipeline.observe(test::sensorFrames(world, 0.001, noise), {"cup"});
  // The cup behind another, which the fewest scene cameras see.
  ASSERT_FALSE(seen.empty());
  const core::ObjectEvidence cup = *std::min_element(seen.begin(), seen.end(), [](const auto& a, const auto& b) {
    return a.views.size() < b.views.size();
  });
  const Eigen::Vector3d target(cup.position[0], cup.position[1], cup.position[2]);

  SimController controller(world);
  Manipulator manipulator(world.model(), motionSettings(), controller, 5);
  Looker looker(world.model(), motionSettings(), manipulator, controller);
  const LookOutcome look = looker.look(target, 0.5);
  ASSERT_TRUE(look.outcome) << toString(look.outcome.failure) << ": " << look.outcome.detail;
  EXPECT_TRUE(look.base_moved);
  EXPECT_NEAR(std::hypot(look.stand.x - target.x(), look.stand.y - target.y()), 0.5, 0.05);

  const sim::Pose optical = world.opticalFrame(sim::kHeadCamera);  // REP-103: it looks along +z
  const Eigen::Isometry3d camera = Eigen::Translation3d(optical.position[0], optical.position[1], optical.position[2]) *
                                   Eigen::Quaterniond(optical.quaternion[0], optical.quaternion[1], optical.quaternion[2],
                                                      optical.quaternion[3]) *
                                   Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX());
  EXPECT_LT(offAxis(camera, target).first, 0.03) << "the head camera does not look at the cup";

  auto images = world.render(sim::kHeadCamera);
  sim::addDepthNoise(images, 0.001, noise);
  const auto closer = pipeline.observe({test::sensorFrame(world, sim::kHeadCamera, images)}, {"cup"});
  const auto same = std::find_if(closer.begin(), closer.end(), [&](const core::ObjectEvidence& e) {
    return std::hypot(e.position[0] - cup.position[0], e.position[1] - cup.position[1]) < 0.05;
  });
  ASSERT_NE(same, closer.end()) << "the head camera's image shows no cup where the look aimed";
  EXPECT_TRUE(same->cavity.opening) << "the cup's rim is not measured from above";
}

// The stirrer lying in the bin: the scene cameras see it over the bin's
// near wall, which hides one end, so its length is only bounded. A look
// from across its length sees both ends.
TEST(Look, AStickHalfHiddenInTheBinIsSeenWholeFromAcrossItsLength) {
  ompl::RNG::setSeed(11);
  sim::SimWorld world(GRAB_TAMP_SCENES_DIR, "kitchen", "k06_stirrer_in_bin", 0);
  world.openRegion("B1");
  const auto settings = perceptionSettings();
  perception::ObservationPipeline pipeline(settings, perception::makeDetector(settings, 3));
  std::mt19937 noise(3);
  const auto scene = pipeline.observe(test::sensorFrames(world, 0.001, noise), {"stirrer"});
  ASSERT_EQ(scene.size(), 1u);
  core::ObjectEvidence stirrer = scene.front();
  const core::Quantity bounded = *stirrer.extents.length;
  EXPECT_GT(bounded.stddev, 0.01) << "one end is hidden, yet the length is " << bounded.value << " m";
  EXPECT_NEAR(bounded.value, 0.2, 3 * bounded.stddev);

  SimController controller(world);
  Manipulator manipulator(world.model(), motionSettings(), controller, 5);
  Looker looker(world.model(), motionSettings(), manipulator, controller);
  const Eigen::Vector3d target(stirrer.position[0], stirrer.position[1], stirrer.position[2]);
  // Asked from 0.5 m, the stand steps out until the head, within max_tilt, sees over the bin's wall.
  const LookOutcome look = looker.look(target, 0.5, {stirrer.yaw + M_PI / 2, stirrer.yaw - M_PI / 2});
  ASSERT_TRUE(look.outcome) << toString(look.outcome.failure) << ": " << look.outcome.detail;
  const double bearing = std::atan2(look.stand.y - target.y(), look.stand.x - target.x());
  EXPECT_NEAR(std::abs(std::remainder(bearing - stirrer.yaw, M_PI)), M_PI / 2, 0.3) << "the stand is not across the stick";

  auto images = world.render(sim::kHeadCamera);
  sim::addDepthNoise(images, 0.001, noise);
  const auto closer = pipeline.observe({test::sensorFrame(world, sim::kHeadCamera, images)}, {"stirrer"});
  ASSERT_EQ(closer.size(), 1u) << "the head camera's image shows no stirrer";
  core::refineEvidence(stirrer, closer.front());
  EXPECT_NEAR(stirrer.extents.length->value, 0.2, 0.015);
  EXPECT_LT(stirrer.extents.length->stddev, 0.005);
}

// Asked to look from 0.3 m at the pot at the back of the counter, every
// stand that near stands in the counter: the look steps back along a
// direction until the base stands free, rather than giving it up.
TEST(Look, ANearStandInsideTheCounterGivesWayToAFreeOneFartherOut) {
  ompl::RNG::setSeed(11);
  sim::SimWorld world(GRAB_TAMP_SCENES_DIR, "kitchen", "k01_counter_and_d1", 2);
  const auto seen = seenByTheSceneCameras(world, {"pot"});
  ASSERT_EQ(seen.size(), 1u);
  const Eigen::Vector3d pot(seen.front().position[0], seen.front().position[1], seen.front().position[2]);

  SimController controller(world);
  Manipulator manipulator(world.model(), motionSettings(), controller, 5);
  Looker looker(world.model(), motionSettings(), manipulator, controller);
  const LookOutcome look = looker.look(pot, 0.3);
  ASSERT_TRUE(look.outcome) << toString(look.outcome.failure) << ": " << look.outcome.detail;
  EXPECT_GT(std::hypot(look.stand.x - pot.x(), look.stand.y - pot.y()), 0.35);
}

// A look into the open drawer leaves the head turned aside and down, where
// the arm's tucked posture passes; faced ahead again, it leaves the arm the
// reach it had: the pot on the counter is picked.
TEST(Look, FacedAheadAfterALookTheHeadLeavesTheArmItsReach) {
  ompl::RNG::setSeed(11);
  sim::SimWorld world(GRAB_TAMP_SCENES_DIR, "kitchen", "k01_counter_and_d1", 2);
  world.openRegion("D1");
  const auto seen = seenByTheSceneCameras(world, {"spoon", "pot"});
  const auto labelled = [&](const std::string& label) {
    return std::find_if(seen.begin(), seen.end(), [&](const core::ObjectEvidence& e) { return e.label == label; });
  };
  ASSERT_NE(labelled("spoon"), seen.end());
  ASSERT_NE(labelled("pot"), seen.end());
  const core::ObjectEvidence& spoon = *labelled("spoon");

  SimController controller(world);
  Manipulator manipulator(world.model(), motionSettings(), controller, 5);
  Looker looker(world.model(), motionSettings(), manipulator, controller);
  const LookOutcome look = looker.look(Eigen::Vector3d(spoon.position[0], spoon.position[1], spoon.position[2]), 0.5);
  ASSERT_TRUE(look.outcome) << toString(look.outcome.failure) << ": " << look.outcome.detail;
  EXPECT_GT(std::abs(look.head.pan), 0.5) << "the look turns the head aside, off the arm";

  looker.faceAhead();
  const HeadAngles ahead = HeadAim(world.model(), motionSettings()).anglesIn(controller.worldState());
  EXPECT_NEAR(ahead.pan, 0.0, 0.02);
  EXPECT_NEAR(ahead.tilt, 0.0, 0.02);
  const Outcome picked = manipulator.pick(*labelled("pot"));
  EXPECT_TRUE(picked) << toString(picked.failure) << ": " << picked.detail;
}

}  // namespace
}  // namespace grab_tamp::motion
