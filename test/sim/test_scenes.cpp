// Every variant composes, loads and renders; hidden objects stay unseen until
// their region is opened; poses are jittered reproducibly; bad variant files
// get messages that name the file and field; the world's joints follow
// trajectories without lagging them.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <set>

#include "core/test_support.h"
#include "grab_tamp/sim/joint_trajectory.h"
#include "grab_tamp/sim/sim_world.h"

namespace grab_tamp::test {
namespace {

using namespace grab_tamp::sim;

const std::string kScenes = GRAB_TAMP_SCENES_DIR;

// The objects with at least one pixel in any view.
std::set<std::string> seenObjects(SimWorld& world) {
  std::set<std::string> seen;
  for (const auto& view : world.renderViews())
    for (int geom : view.geom)
      if (geom >= 0) seen.insert(objectOfGeom(world.model(), geom));
  seen.erase("");
  return seen;
}

std::string variantName(const std::string& path) { return path.substr(path.rfind('/') + 1, path.size() - path.rfind('/') - 6); }

struct DomainVariant {
  std::string domain, variant;
};

class EveryVariant : public ::testing::TestWithParam<DomainVariant> {};

TEST_P(EveryVariant, DepthAlongEachCameraAxisMatchesARayCast) {
  SimWorld world(kScenes, GetParam().domain, GetParam().variant, 7);
  const auto views = world.renderViews();
  for (size_t i = 0; i < views.size(); ++i) {
    const int camera = requireId(world.model(), mjOBJ_CAMERA, world.domain().cameras[i]);
    const mjtNum* rotation = world.data()->cam_xmat + 9 * camera;
    const mjtNum axis[3] = {-rotation[2], -rotation[5], -rotation[8]};  // a MuJoCo camera looks along its -z
    int geom = -1;
    const mjtNum ray = mj_ray(world.model(), world.data(), world.data()->cam_xpos + 3 * camera, axis, nullptr, 1, -1, &geom);
    const auto& k = views[i].intrinsics;
    const size_t centre = static_cast<size_t>(k.height / 2) * k.width + k.width / 2;
    ASSERT_GE(geom, 0) << world.domain().cameras[i];
    EXPECT_NEAR(views[i].depth[centre], ray, 0.01 + 0.005 * ray) << world.domain().cameras[i];
  }
}

// Whether a body stands on a base at least a fifth as wide (half-width)
// as its centre of mass is high above it: a screw on its point does not,
// and topples as a real one would.
bool standsStably(const mjModel* model, int body) {
  double bottom = INFINITY, base = 0;
  for (int g = model->body_geomadr[body]; g < model->body_geomadr[body] + model->body_geomnum[body]; ++g) {
    const bool box = model->geom_type[g] == mjGEOM_BOX;
    const double low = model->geom_pos[3 * g + 2] - (box ? model->geom_size[3 * g + 2] : model->geom_size[3 * g + 1]);
    if (low >= bottom) continue;
    bottom = low;
    base = box ? std::min(model->geom_size[3 * g], model->geom_size[3 * g + 1]) : model->geom_size[3 * g];
  }
  return base >= 0.2 * (model->body_ipos[3 * body + 2] - bottom);
}

// Every object of the variant that can stand (each is composed upright,
// turned about the vertical only) still stands as it was placed once the
// scene has settled: no two overlap. And the physics stays finite while
// every region opens (MuJoCo resets an unstable simulation, time and all).
TEST_P(EveryVariant, SettlesStablyWithEveryObjectUpright) {
  for (unsigned seed = 0; seed < 3; ++seed) {
    SimWorld world(kScenes, GetParam().domain, GetParam().variant, seed);
    for (const auto& object : world.variant().objects) {
      const int body = requireId(world.model(), mjOBJ_BODY, object.id);
      if (!standsStably(world.model(), body)) continue;
      EXPECT_GT(world.data()->xmat[9 * body + 8], 0.95) << object.id << " has toppled at seed " << seed;
    }
    for (const auto& region : world.domain().regions) world.openRegion(region.id);
    world.step(1.0);
    EXPECT_EQ(world.data()->warning[mjWARN_BADQACC].number, 0) << "unstable at seed " << seed;
  }
}

// Once settled, nothing moves by itself while a trial goes on (a lying
// cylinder's jittering contact once walked a driver off the bench in a minute).
TEST_P(EveryVariant, NothingCreepsOnceSettled) {
  SimWorld world(kScenes, GetParam().domain, GetParam().variant, 0);
  std::vector<std::array<double, 3>> settled;
  for (const auto& object : world.variant().objects) {
    const double* at = world.data()->xpos + 3 * requireId(world.model(), mjOBJ_BODY, object.id);
    settled.push_back({at[0], at[1], at[2]});
  }
  world.step(20.0);
  for (size_t i = 0; i < settled.size(); ++i) {
    const double* at = world.data()->xpos + 3 * requireId(world.model(), mjOBJ_BODY, world.variant().objects[i].id);
    const double moved = std::hypot(at[0] - settled[i][0], at[1] - settled[i][1], at[2] - settled[i][2]);
    EXPECT_LT(moved, 0.005) << world.variant().objects[i].id << " moved by itself";
  }
}

TEST_P(EveryVariant, ShowsWhatIsOpenAndHidesWhatIsClosedUntilInspected) {
  SimWorld world(kScenes, GetParam().domain, GetParam().variant, 7);
  std::set<std::string> hidden_regions;
  for (const auto& object : world.variant().objects)
    if (!world.isOpen(object.region)) hidden_regions.insert(object.region);
  std::set<std::string> seen = seenObjects(world);
  for (const auto& object : world.variant().objects) {
    const bool hidden = hidden_regions.count(object.region) > 0;
    EXPECT_EQ(seen.count(object.id) > 0, !hidden) << object.id << " in " << object.region;
  }
  for (const auto& region : hidden_regions) world.openRegion(region);
  seen = seenObjects(world);
  for (const auto& object : world.variant().objects) EXPECT_TRUE(seen.count(object.id)) << object.id << " after opening";
  // Nothing fell out of its region while the regions opened.
  for (const auto& object : world.variant().objects) {
    const RegionSpec& region = *world.domain().findRegion(object.region);
    const double* site = world.data()->site_xpos + 3 * requireId(world.model(), mjOBJ_SITE, region.site);
    const double* at = world.data()->xpos + 3 * requireId(world.model(), mjOBJ_BODY, object.id);
    EXPECT_LT(std::abs(at[0] - site[0]), region.area[0] + 0.05) << object.id;
    EXPECT_LT(std::abs(at[1] - site[1]), region.area[1] + 0.05) << object.id;
    EXPECT_GT(at[2], site[2] - 0.02) << object.id;
  }
  // Closed again, as the scene began: the contents are hidden again and were carried back.
  for (const auto& region : hidden_regions) world.closeRegion(region);
  for (const auto& region : hidden_regions) EXPECT_FALSE(world.isOpen(region)) << region;
  seen = seenObjects(world);
  for (const auto& object : world.variant().objects)
    EXPECT_EQ(seen.count(object.id) > 0, hidden_regions.count(object.region) == 0) << object.id << " after closing";
}

const std::vector<std::string> kDomains{"kitchen", "living_room", "workshop"};

std::vector<DomainVariant> allVariants() {
  std::vector<DomainVariant> all;
  for (const auto& domain : kDomains)
    for (const auto& path : variantPaths(kScenes, domain)) all.push_back({domain, variantName(path)});
  return all;
}

INSTANTIATE_TEST_SUITE_P(Scenes, EveryVariant, ::testing::ValuesIn(allVariants()),
                         [](const auto& info) { return info.param.variant; });

// Table I of the paper: Kitchen 6 / 6, Living Room 6 / 4, Workshop 8 / 2.
TEST(Variants, ThirtyTwoVariantsWithTheirGroundTruth) {
  const std::map<std::string, std::pair<int, int>> expected{{"kitchen", {6, 6}}, {"living_room", {6, 4}}, {"workshop", {8, 2}}};
  for (const auto& [name, counts] : expected) {
    const SceneDomain domain = SceneDomain::load(kScenes, name);
    int feasible = 0, infeasible = 0;
    for (const auto& path : variantPaths(kScenes, name)) {
      const Variant variant = Variant::load(path, domain);
      (variant.feasible ? feasible : infeasible)++;
      EXPECT_EQ(variant.feasible, variant.reason.empty()) << path;
      // What its trial must end in, for scripts/sweep_plan.py and test_variant_outcomes.
      EXPECT_EQ(variant.feasible, variant.expected_outcome.empty()) << path;
      EXPECT_EQ(variant.feasible, variant.expected_names.empty()) << path;
      EXPECT_FALSE(variant.goals.empty()) << path;
    }
    EXPECT_EQ(std::make_pair(feasible, infeasible), counts) << name;
  }
}

// A region that is a fixture's top (the workbench) makes the fixture an
// instance of the segmentation, labelled as a detector would see it.
TEST(SimWorld, AFixtureARegionNamesIsASegmentedInstanceOfItsCategory) {
  SimWorld world(kScenes, "workshop", "w01_driver_in_cabinet", 1);
  const auto& labels = world.instanceLabels();
  ASSERT_EQ(labels.size(), world.variant().objects.size() + 1);
  EXPECT_EQ(labels.back().category, "workbench");
  const int workbench = static_cast<int>(labels.size()) - 1;
  size_t pixels = 0;
  for (const auto& view : world.renderViews())
    for (int instance : world.instanceImage(view)) pixels += instance == workbench;
  EXPECT_GT(pixels, 1000u);
}

TEST(Variants, TheSeedJittersPosesReproduciblyWithinBounds) {
  const auto position = [](unsigned seed) {
    SimWorld world(kScenes, "kitchen", "k01_counter_and_d1", seed);
    const int body = requireId(world.model(), mjOBJ_BODY, "cup_a");
    return std::vector<double>(world.data()->xpos + 3 * body, world.data()->xpos + 3 * body + 3);
  };
  const auto first = position(3), again = position(3), other = position(4);
  EXPECT_EQ(first, again);
  EXPECT_NE(first, other);
  EXPECT_NEAR(first[0], other[0], 0.021);  // jitter: 0.01 m each way
  EXPECT_NEAR(first[1], other[1], 0.021);
}

TEST(JointTrajectory, GoesStraightBetweenWaypointsFromWhereTheJointsWere) {
  const std::vector<Waypoint> waypoints{{1.0, {1.0, -2.0}}, {3.0, {2.0, -2.0}}};
  const JointTargets first = trajectoryAt({0.0, 0.0}, waypoints, 0.25);
  EXPECT_DOUBLE_EQ(first.positions[0], 0.25);
  EXPECT_DOUBLE_EQ(first.positions[1], -0.5);
  EXPECT_DOUBLE_EQ(first.velocities[0], 1.0);
  EXPECT_DOUBLE_EQ(first.velocities[1], -2.0);
  const JointTargets second = trajectoryAt({0.0, 0.0}, waypoints, 2.0);
  EXPECT_DOUBLE_EQ(second.positions[0], 1.5);
  EXPECT_DOUBLE_EQ(second.velocities[0], 0.5);
  EXPECT_DOUBLE_EQ(second.velocities[1], 0.0);
  const JointTargets after = trajectoryAt({0.0, 0.0}, waypoints, 5.0);
  EXPECT_EQ(after.positions, (std::vector<double>{2.0, -2.0}));
  EXPECT_EQ(after.velocities, (std::vector<double>{0.0, 0.0}));
}

// The largest gap between the base's yaw and its target while it turns at
// 0.5 rad/s, the motion limits' base speed, for 1.5 s.
double turningLag(SimWorld& world, bool with_velocity) {
  const double start = world.jointPosition("base_yaw"), speed = 0.5, period = 0.02;
  double lag = 0;
  for (double t = 0; t < 1.5; t += period) {
    world.setJointTargets({"base_yaw"}, {start + speed * t}, with_velocity ? std::vector<double>{speed} : std::vector<double>{});
    world.step(period);
    if (t > 0.5) lag = std::max(lag, std::abs(start + speed * (t + period) - world.jointPosition("base_yaw")));
  }
  return lag;
}

TEST(SimWorld, AJointMovingAtItsTargetsVelocityKeepsUpWithIt) {
  SimWorld world(kScenes, "kitchen", "k01_counter_and_d1", 1);
  const double lag_at_rest = turningLag(world, false), lag_moving = turningLag(world, true);
  EXPECT_GT(lag_at_rest, 0.015);  // the joint's damping against a bare position target: 0.025 rad
  // What is left is the target held for a control period: half its travel, 5 mrad.
  EXPECT_LT(lag_moving, 0.006) << "lag without the velocity: " << lag_at_rest;
}

TEST(Variants, BadFilesNameTheFileAndField) {
  const SceneDomain domain = SceneDomain::load(kScenes, "kitchen");
  const std::string path = ::testing::TempDir() + "broken_variant.yaml";
  std::ofstream(path) << "domain: kitchen\nfeasible: false\nobjects:\n"
                         "  - {id: cup_1, category: cup, shape: vessel, region: D9, size: {radius: 0.04, height: 0.1}}\n"
                         "  - {id: cup_1, category: cup, shape: vessel, region: D1, size: {radius: -1, height: 0.1, depth: 0.05}}\n"
                         "  - {id: pot_1, category: pot, shape: teapot, region: D1, size: {radius: 0.1}}\n"
                         "  - {id: cup_2, category: cup, shape: vessel, region: D1, size: {radius: 0.04, height: 0.1, depth: 0.09},"
                         " rgba: [red, 0, 0, 1]}\n";
  const std::string errors = inputErrorOf([&] { Variant::load(path, domain); });
  EXPECT_NE(errors.find(path + ": objects[0].region: region 'D9' does not exist in kitchen"), std::string::npos) << errors;
  EXPECT_NE(errors.find(path + ": objects[0].size.depth: is required for a vessel"), std::string::npos) << errors;
  EXPECT_NE(errors.find(path + ": objects[2].shape: unknown shape 'teapot'"), std::string::npos) << errors;
  EXPECT_NE(errors.find(path + ": objects[1].size.radius: must be a positive length"), std::string::npos) << errors;
  EXPECT_NE(errors.find(path + ": objects[1].id: duplicate object id 'cup_1'"), std::string::npos) << errors;
  EXPECT_NE(errors.find(path + ": infeasible: is required when feasible is false"), std::string::npos) << errors;
  // Found by the variant fuzz target: a colour that is no list of numbers aborted the reader.
  EXPECT_NE(errors.find(path + ": objects[3].rgba: must be [r, g, b, a], each in [0, 1]"), std::string::npos) << errors;
  EXPECT_NE(inputErrorOf([&] { SimWorld(kScenes, "kitchen", "k99_missing", 1); }).find("k99_missing.yaml: cannot open file"),
            std::string::npos);
  EXPECT_THROW(SimWorld(kScenes, "kitchen", "k01_counter_and_d1", 1).openRegion("D7"), SimError);
}

TEST(Variants, AnInfeasibleVariantsExpectationIsChecked) {
  const SceneDomain domain = SceneDomain::load(kScenes, "kitchen");
  const std::string path = ::testing::TempDir() + "bad_expectation.yaml";
  std::ofstream(path) << "domain: kitchen\nfeasible: false\n"
                         "infeasible: {kind: absent, reason: no cup, expect: {outcome: SUCCESS, because: x}}\n"
                         "goals: [{served: person_1, holds: {category: [cup]}}]\n";
  const std::string errors = inputErrorOf([&] { Variant::load(path, domain); });
  EXPECT_NE(errors.find(path + ": infeasible.expect.outcome: must be GROUNDING_FAILURE or PLANNING_FAILURE"), std::string::npos)
      << errors;
  EXPECT_NE(errors.find(path + ": infeasible.expect.names: "), std::string::npos) << errors;
  EXPECT_NE(errors.find("because"), std::string::npos) << errors;
}

}  // namespace
}  // namespace grab_tamp::test
