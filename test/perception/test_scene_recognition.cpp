// Perception on rendered scenes: what depth cannot resolve (a screw's 4 mm
// shank, a hole) is recognised, and decides FITS_IN either way; what the
// views cannot see whole is bounded, not measured short.
#include <gtest/gtest.h>

#include "core/test_support.h"
#include "grab_tamp/perception/observation.h"
#include "grab_tamp/sim/sim_world.h"
#include "perception/sim_sensor_frames.h"

namespace grab_tamp::perception {
namespace {

// Every object of the variant, each region opened, as the three scene views see it.
std::map<std::string, core::ObjectEvidence> observedByLabel(const std::string& variant) {
  // At twice the scene cameras' resolution, as a closer look sees a 4 mm screw.
  sim::SimWorld world(GRAB_TAMP_SCENES_DIR, "workshop", variant, 0, 1280, 960);
  for (const auto& region : world.domain().regions) world.openRegion(region.id);
  const auto settings = PerceptionSettings::load(GRAB_TAMP_CONFIG_DIR "/perception.yaml");
  ObservationPipeline pipeline(settings, makeDetector(settings, 0));
  std::mt19937 noise(0);
  std::map<std::string, core::ObjectEvidence> by_label;
  for (auto& object : pipeline.observe(test::sensorFrames(world, 0.001, noise), {"screw", "workpiece"}))
    by_label[object.label] = object;
  return by_label;
}

core::Truth fitsIn(const core::ObjectEvidence& screw, const core::ObjectEvidence& workpiece) {
  const auto& registry = grab_tamp::test::configuredPredicates();
  return registry.evaluate(*registry.find("FITS_IN"), {&screw, &workpiece}, registry.thresholds("FITS_IN", {})).truth;
}

// Within 3 sigma of the size the part is made to.
void expectNominal(const core::ObjectEvidence& object, double truth) {
  ASSERT_TRUE(object.nominal_size) << object.label;
  EXPECT_NEAR(object.nominal_size->value, truth, 3 * object.nominal_size->stddev) << object.label;
}

TEST(SceneRecognition, AScrewAndAHoleHaveTheirNominalSizesAndATooThinScrewFailsFitsIn) {
  auto fitting = observedByLabel("w04_hammer_distractor");  // a 4 mm shank for the 4.5 mm hole
  ASSERT_TRUE(fitting.count("screw") && fitting.count("workpiece"));
  expectNominal(fitting["screw"], 0.004);
  expectNominal(fitting["workpiece"], 0.0045);
  // One observation's recognition noise leaves the 0.5 mm margins satisfied or too close to call, never violated.
  EXPECT_NE(fitsIn(fitting["screw"], fitting["workpiece"]), core::Truth::Violated);
  auto thin = observedByLabel("w10_no_screw");  // its only screw, 2.8 mm, is too thin for the hole
  ASSERT_TRUE(thin.count("screw") && thin.count("workpiece"));
  expectNominal(thin["screw"], 0.0028);
  EXPECT_EQ(fitsIn(thin["screw"], thin["workpiece"]), core::Truth::Violated);
}

// The stirrer lying in the Kitchen's bin B1: the scene cameras see it over
// the bin's walls, which hide one end. Its length is bounded around its
// true 20 cm, not measured short with a small sigma.
TEST(SceneRecognition, AStirrerHalfHiddenInTheBinIsBoundedAroundItsLength) {
  sim::SimWorld world(GRAB_TAMP_SCENES_DIR, "kitchen", "k06_stirrer_in_bin", 0);
  world.openRegion("B1");
  const auto settings = PerceptionSettings::load(GRAB_TAMP_CONFIG_DIR "/perception.yaml");
  ObservationPipeline pipeline(settings, makeDetector(settings, 3));
  std::mt19937 noise(3);
  const auto seen = pipeline.observe(test::sensorFrames(world, 0.001, noise), {"stirrer"});
  ASSERT_EQ(seen.size(), 1u);
  const core::Quantity length = *seen.front().extents.length;
  EXPECT_GT(length.stddev, 0.01) << "one end is hidden, yet the length is " << length.value << " m";
  EXPECT_NEAR(length.value, 0.2, 3 * length.stddev);
}

// The coffee jar and the pitcher on the Kitchen counter, their floors seen
// through their openings from the cameras above: the depth reaches the floor,
// not the outer wall's foot that a rim fitted on the near lip puts inside.
TEST(SceneRecognition, AVesselsInnerDepthEndsAtTheFloorSeenThroughItsOpening) {
  const auto settings = PerceptionSettings::load(GRAB_TAMP_CONFIG_DIR "/perception.yaml");
  for (const int seed : {0, 1, 2}) {
    sim::SimWorld world(GRAB_TAMP_SCENES_DIR, "kitchen", "k01_counter_and_d1", seed);
    ObservationPipeline pipeline(settings, makeDetector(settings, seed));
    std::mt19937 noise(seed);
    std::map<std::string, core::ObjectEvidence> by_label;
    for (auto& object : pipeline.observe(test::sensorFrames(world, 0.001, noise), {"coffee jar", "pitcher"}))
      by_label[object.label] = object;
    for (const auto& [label, depth] : {std::pair<std::string, double>{"coffee jar", 0.13}, {"pitcher", 0.18}}) {
      ASSERT_TRUE(by_label.count(label) && by_label[label].cavity.inner_depth) << label << ", seed " << seed;
      const core::Quantity measured = *by_label[label].cavity.inner_depth;
      EXPECT_NEAR(measured.value, depth, 3 * measured.stddev) << label << ", seed " << seed;
    }
  }
}

// The screwdriver lying on the tool cabinet's shelf, seen by the front
// camera from the side: the top band of its handle curves like the arc of
// a rim, but what lies below that arc is the handle's near side, seen from
// outside the circle, not through an opening. It is no vessel, and its
// width is not widened to that circle's.
TEST(SceneRecognition, AScrewdriverLyingOnAShelfIsNoVessel) {
  const auto settings = PerceptionSettings::load(GRAB_TAMP_CONFIG_DIR "/perception.yaml");
  for (const int seed : {0, 2}) {
    sim::SimWorld world(GRAB_TAMP_SCENES_DIR, "workshop", "w05_screw_choice", seed);
    world.openRegion("tool_cabinet");
    ObservationPipeline pipeline(settings, makeDetector(settings, 3));
    std::mt19937 noise(3);
    const auto seen = pipeline.observe(test::sensorFrames(world, 0.001, noise), {"screwdriver"});
    ASSERT_EQ(seen.size(), 1u) << "seed " << seed;
    EXPECT_FALSE(seen.front().cavity.opening) << "seed " << seed << ": a rim " << seen.front().cavity.opening->value << " m wide";
    EXPECT_LT(seen.front().grasp_width->value, 0.05) << "seed " << seed;
  }
}

}  // namespace
}  // namespace grab_tamp::perception
