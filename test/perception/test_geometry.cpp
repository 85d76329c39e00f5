#include <gtest/gtest.h>

#include <cmath>

#include "grab_tamp/perception/association.h"
#include "grab_tamp/perception/observation.h"
#include "perception/synthetic_shapes.h"

namespace grab_tamp::perception {
namespace {

using test::ShapeSampler;

constexpr double kSpacing = 0.003;

// Three cameras high over the shapes, as the scene cameras are: they see into a vessel.
const std::vector<Eigen::Vector3d> kOverhead = {{0, 0, 2.0}, {0.5, 0.5, 2.0}, {0.5, -0.5, 2.0}};

PerceptionSettings settings() { return PerceptionSettings::load(GRAB_TAMP_CONFIG_DIR "/perception.yaml"); }

ObjectGeometry measured(const Cloud& raw, std::optional<double> standing_on = 0.0) {
  const auto s = settings();
  const auto cloud = filteredCloud(raw, s.geometry);
  auto geometry = measureGeometry(*cloud, kOverhead, kSpacing, standing_on, s.geometry);
  EXPECT_TRUE(geometry.has_value());
  return geometry.value_or(ObjectGeometry{});
}

class CupGeometry : public ::testing::TestWithParam<double> {};

TEST_P(CupGeometry, MeasuresTheBoxTheOpeningAndTheInnerDepth) {
  ShapeSampler sampler(kSpacing, GetParam(), 7);
  sampler.cup(0.5, -0.2, 0.04, 0.10, 0.09, 0.004, true);
  const ObjectGeometry g = measured(sampler.cloud());
  const double tolerance = 0.003 + 3 * GetParam();
  EXPECT_NEAR(g.extents.length->value, 0.08, tolerance);
  EXPECT_NEAR(g.extents.width->value, 0.08, tolerance);
  EXPECT_NEAR(g.extents.height->value, 0.10, tolerance);
  EXPECT_NEAR(g.position[0], 0.5, 0.003);
  EXPECT_NEAR(g.position[1], -0.2, 0.003);
  ASSERT_TRUE(g.cavity.opening && g.cavity.inner_depth);
  EXPECT_NEAR(g.cavity.opening->value, 0.072, tolerance);
  EXPECT_NEAR(g.cavity.inner_depth->value, 0.09, tolerance);
  EXPECT_LT(g.cavity.inner_depth->stddev, 0.005);  // the floor was seen: the depth is known
  EXPECT_NEAR(g.grasp_width->value, 0.08, tolerance);
  EXPECT_FALSE(g.support.height) << "a rim is no table top";
}

INSTANTIATE_TEST_SUITE_P(WithAndWithoutNoise, CupGeometry, ::testing::Values(0.0, 0.001));

// Seen at a grazing angle: the inner wall down to 5 cm below the rim, no floor.
TEST(Geometry, AFloorNoCameraSawBoundsTheInnerDepthByWhatWasSeenAndTheHeight) {
  ShapeSampler sampler(kSpacing, 0.0, 1);
  sampler.cup(0, 0, 0.04, 0.10, 0.09, 0.004, false);
  Cloud upper_inside;
  for (const auto& p : sampler.cloud())
    if (std::hypot(p.x, p.y) > 0.037 || p.z > 0.05) upper_inside.push_back(p);
  const ObjectGeometry g = measured(upper_inside);
  ASSERT_TRUE(g.cavity.inner_depth);
  const core::Quantity depth = *g.cavity.inner_depth;
  EXPECT_GT(depth.stddev, 0.01);
  EXPECT_NEAR(depth.value - 2 * depth.stddev, 0.05, 0.004) << "at least what was seen";
  EXPECT_NEAR(depth.value + 2 * depth.stddev, 0.10, 0.004) << "at most the vessel's height";
}

// A camera low on one side (-x) sees the near half of the outer wall, the
// near half of the rim and a strip of the inner wall over it: a box much
// shallower than the cup and centred in front of it, but a circle of the rim.
TEST(Geometry, ACupSeenFromOneSideIsAsWideAsItsRim) {
  ShapeSampler sampler(kSpacing, 0.0, 2);
  sampler.cup(0, 0, 0.04, 0.10, 0.09, 0.004, false);
  Cloud one_side;
  for (const auto& p : sampler.cloud()) {
    const bool outer = std::hypot(p.x, p.y) > 0.0385, rim = p.z > 0.097;
    if (rim ? p.x < 0.005 : (outer ? p.x < 0 : p.x > 0 && p.x < 0.015)) one_side.push_back(p);
  }
  const ObjectGeometry g = measured(one_side);
  EXPECT_NEAR(g.extents.width->value, 0.08, 0.004);
  EXPECT_NEAR(g.extents.length->value, 0.08, 0.004);
  EXPECT_NEAR(g.grasp_width->value, 0.08, 0.004);
  EXPECT_NEAR(g.position[0], 0.0, 0.003) << "the body's centre, not the visible half's";
  EXPECT_NEAR(g.position[1], 0.0, 0.003);
}

// A tall, small table: its legs hold most of the points, its top spans its box.
TEST(Geometry, ATallSlenderTableStillHasItsTop) {
  ShapeSampler sampler(kSpacing, 0.001, 6);
  sampler.table(0.0, 0.0, 0.2, 0.2, 1.3);
  const ObjectGeometry g = measured(sampler.cloud());
  ASSERT_TRUE(g.support.height);
  EXPECT_NEAR(g.support.height->value, 1.3, 0.004);
  EXPECT_NEAR(g.support.length->value, 0.2, 0.02);  // voxels of 2-3 cm on so tall a table
  EXPECT_FALSE(g.cavity.opening) << "legs under a filled top make no cavity";
  ShapeSampler low(kSpacing, 0.001, 7);
  low.table(0.0, 0.0, 0.2, 0.2, 0.5);
  const ObjectGeometry small = measured(low.cloud());
  EXPECT_FALSE(small.cavity.opening) << "legs under a filled top make no cavity";
  EXPECT_TRUE(small.support.height);
}

// The mask of a table with a cup on it takes a few of the cup's points.
TEST(Geometry, WhatStandsOnATableLeavesItsTopAndHeight) {
  ShapeSampler sampler(kSpacing, 0.001, 4);
  sampler.table(1.0, 0.5, 0.6, 0.4, 0.45);
  Cloud cloud = sampler.cloud();
  const size_t bled = cloud.size() / 50;
  for (size_t i = 0; i < bled; ++i) cloud.push_back(pcl::PointXYZ(1.0f + 0.04f * std::cos(i), 0.5f + 0.04f * std::sin(i), 0.46f + 0.1f * (i % 10) / 10));
  const ObjectGeometry g = measured(cloud);
  ASSERT_TRUE(g.support.height);
  EXPECT_NEAR(g.support.height->value, 0.45, 0.004);
  EXPECT_NEAR(g.extents.height->value, 0.45, 0.005);
  EXPECT_FALSE(g.cavity.opening);
}

TEST(Geometry, ATableHasAPlanarSupportTopAndNoCavity) {
  for (double noise : {0.0, 0.001}) {
    ShapeSampler sampler(kSpacing, noise, 3);
    sampler.table(1.0, 0.5, 0.6, 0.4, 0.45);
    const ObjectGeometry g = measured(sampler.cloud());
    ASSERT_TRUE(g.support.height) << "noise " << noise;
    EXPECT_NEAR(g.support.height->value, 0.45, 0.004);
    EXPECT_NEAR(g.support.length->value, 0.6, 0.015);
    EXPECT_NEAR(g.support.width->value, 0.4, 0.015);
    EXPECT_NEAR(g.support.area->value, 0.24, 0.015);
    EXPECT_NEAR(g.extents.height->value, 0.45, 0.005);
    EXPECT_FALSE(g.cavity.opening);
  }
}

TEST(Geometry, ACapsuleSpoonIsLongAndSlenderWithItsYaw) {
  for (double noise : {0.0, 0.001}) {
    ShapeSampler sampler(0.002, noise, 5);
    sampler.capsule(0.2, 0.1, 0.6, 0.16, 0.01);
    const ObjectGeometry g = measured(sampler.cloud());
    EXPECT_NEAR(g.extents.length->value, 0.16, 0.006) << "noise " << noise;
    EXPECT_NEAR(g.extents.width->value, 0.02, 0.004);
    EXPECT_GT(g.extents.length->value / g.extents.width->value, 3.0);
    EXPECT_NEAR(g.yaw, 0.6, 0.05);
    EXPECT_FALSE(g.cavity.opening);
    EXPECT_FALSE(g.thin_end) << "its two ends look alike";
  }
}

TEST(Geometry, APartWithAThickAndAThinEndPointsToTheThinEndOnItsAxis) {
  for (double yaw : {0.4, 2.8}) {
    ShapeSampler sampler(0.002, 0.001, 3);
    sampler.lyingPart(0.1, 0.2, yaw, 0.09, 0.03, 0.11, 0.004);  // a driver: the handle, then the shaft
    const ObjectGeometry g = measured(sampler.cloud());
    ASSERT_TRUE(g.thin_end) << "yaw " << yaw;
    const Eigen::Vector3d to_thin((*g.thin_end)[0], (*g.thin_end)[1], (*g.thin_end)[2]);
    EXPECT_GT(to_thin.dot(Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0)), 0.09) << "along the shaft, past the centre";
    EXPECT_NEAR(to_thin.head<2>().norm(), 0.1, 0.01) << "half its length";
    EXPECT_NEAR(g.position[2] + to_thin.z(), 0.03, 0.004) << "on the handle's axis";
  }
}

// Seen from one side, a round handle shows its near half: the box lies off
// the part's axis, towards the camera, and the thin shaft does not.
TEST(Geometry, TheThinEndLiesAmidItsOwnPointsNotOnTheBoxsCentreLine) {
  const double yaw = 0.4;
  ShapeSampler sampler(0.002, 0.0005, 5);
  sampler.lyingPart(0.1, 0.2, yaw, 0.09, 0.03, 0.11, 0.004, M_PI / 2);
  const ObjectGeometry g = measured(sampler.cloud());
  ASSERT_TRUE(g.thin_end);
  const Eigen::Vector2d across(-std::sin(yaw), std::cos(yaw)), axis_point(0.1, 0.2);
  const Eigen::Vector2d centre(g.position[0], g.position[1]), thin = centre + Eigen::Vector2d((*g.thin_end)[0], (*g.thin_end)[1]);
  EXPECT_GT((centre - axis_point).dot(across), 0.008) << "the box, towards the seen side";
  EXPECT_NEAR((thin - axis_point).dot(across), 0.0, 0.003) << "the thin end, on the shaft; box at " << centre.transpose() << ", yaw " << g.yaw << ", thin end at " << thin.transpose();
}

TEST(Geometry, StandingOnAKnownSurfaceGivesTheFullHeightWhenTheFootIsHidden) {
  ShapeSampler sampler(kSpacing, 0.0, 1);
  sampler.cup(0, 0, 0.04, 0.10, 0.09, 0.004, true);
  Cloud upper;  // the lowest 2 cm hidden behind something in front
  for (const auto& p : sampler.cloud())
    if (p.z > 0.02) upper.push_back(p);
  EXPECT_NEAR(measured(upper, 0.0).extents.height->value, 0.10, 0.003);
  EXPECT_NEAR(measured(upper, std::nullopt).extents.height->value, 0.08, 0.005);
}

// A mask dilated past the top of a pot on a counter reaches the floor far
// behind: those points are background, not the pot's foot.
TEST(Geometry, TheLowestObjectPointIgnoresBackgroundPastADepthEdge) {
  ShapeSampler sampler(kSpacing, 0.0, 1);
  sampler.cup(0, 0, 0.11, 0.16, 0.14, 0.004, false);
  Cloud masked;
  for (const auto& p : sampler.cloud()) masked.push_back(pcl::PointXYZ(p.x, p.y, p.z + 0.92f));
  for (double y = -0.1; y <= 0.1; y += 0.005) masked.push_back(pcl::PointXYZ(1.8f, static_cast<float>(y), 0.0f));
  const auto lowest = lowestObjectPoint(masked, settings().geometry);
  ASSERT_TRUE(lowest.has_value());
  EXPECT_NEAR(*lowest, 0.92, 0.005);  // a voxel centroid
  EXPECT_FALSE(lowestObjectPoint(Cloud{}, settings().geometry).has_value());
}

TEST(Geometry, TooFewPointsGiveNoGeometry) {
  Cloud few;
  for (int i = 0; i < 5; ++i) few.push_back(pcl::PointXYZ(0.01f * i, 0, 0));
  EXPECT_FALSE(measureGeometry(few, {kOverhead[0]}, kSpacing, std::nullopt, settings().geometry));
}

TEST(Geometry, MoreNoiseMeansLargerStandardDeviations) {
  auto stddev_at = [](double noise) {
    auto s = settings().geometry;
    s.depth_noise = noise;
    ShapeSampler sampler(kSpacing, noise, 9);
    sampler.cup(0, 0, 0.04, 0.1, 0.09, 0.004, true);
    return measureGeometry(*filteredCloud(sampler.cloud(), s), {kOverhead[0]}, kSpacing, 0.0, s)->extents.length->stddev;
  };
  EXPECT_LT(stddev_at(0.0005), stddev_at(0.004));
}

// A camera 1 m above the floor looking straight down, 5 mm per pixel there;
// the pixel columns over x in [0.05, 0.15] show something 0.3 m tall.
SensorFrame floorSeenFromAboveWithAWall(bool wall) {
  SensorFrame frame;
  frame.view = "above";
  frame.camera = {200, 200, 200, 200, 100, 100};
  Eigen::Matrix3d axes;
  axes.col(0) = Eigen::Vector3d::UnitX();
  axes.col(1) = -Eigen::Vector3d::UnitY();
  axes.col(2) = -Eigen::Vector3d::UnitZ();
  frame.world_from_camera = Eigen::Translation3d(0, 0, 1) * Eigen::Quaterniond(axes);
  frame.depth = cv::Mat(200, 200, CV_32FC1, cv::Scalar(1.0f));
  if (wall) frame.depth.colRange(110, 131).setTo(0.7f);
  return frame;
}

// 25 cm long from x = -0.10, of which the 15 cm up to the wall were measured.
ObjectGeometry stickUpToTheWall() {
  ObjectGeometry stick;
  stick.position = {-0.025, 0, 0.002};
  stick.extents.length = core::Quantity{0.15, 0.001};
  stick.extents.width = core::Quantity{0.01, 0.001};
  stick.extents.height = core::Quantity{0.004, 0.001};
  return stick;
}

TEST(Occlusion, AnEndBehindSomethingNearerCouldGoOnAsFarAsTheHiddenSpaceReaches) {
  const auto s = settings().geometry;
  const ObjectGeometry stick = stickUpToTheWall();
  const SensorFrame frame = floorSeenFromAboveWithAWall(true);
  const std::vector<ViewOfObject> views{{&frame, cv::Rect(), cv::Mat()}};
  EXPECT_NEAR(hiddenExtension(stick, {0.05, 0, 0.002}, Eigen::Vector3d::UnitX(), views, MaskPastEnd::MayBeObject, s), 0.10, 2 * s.occlusion_step);
  EXPECT_EQ(hiddenExtension(stick, {-0.10, 0, 0.002}, -Eigen::Vector3d::UnitX(), views, MaskPastEnd::MayBeObject, s), 0.0);  // the floor shows past it
  // A second view that sees the floor there bounds it.
  const SensorFrame clear = floorSeenFromAboveWithAWall(false);
  const std::vector<ViewOfObject> both{{&frame, cv::Rect(), cv::Mat()}, {&clear, cv::Rect(), cv::Mat()}};
  EXPECT_EQ(hiddenExtension(stick, {0.05, 0, 0.002}, Eigen::Vector3d::UnitX(), both, MaskPastEnd::MayBeObject, s), 0.0);
}

// A stick a pixel wide whose points up to x = -0.10 fell to the filters
// still shows in its mask, at the floor's depth, as far as x = -0.15.
TEST(Occlusion, AMaskThatReachesPastTheMeasuredPointsCouldBeTheObject) {
  const auto s = settings().geometry;
  const ObjectGeometry stick = stickUpToTheWall();
  const SensorFrame frame = floorSeenFromAboveWithAWall(false);
  const cv::Rect box(60, 98, 30, 5);  // u = 200 x + 100 from x = -0.20 to -0.05
  cv::Mat mask = cv::Mat::zeros(box.size(), CV_8UC1);
  mask.colRange(10, 30).setTo(255);  // x from -0.15
  const std::vector<ViewOfObject> masked{{&frame, box, mask}};
  EXPECT_NEAR(hiddenExtension(stick, {-0.10, 0, 0.002}, -Eigen::Vector3d::UnitX(), masked, MaskPastEnd::MayBeObject, s), 0.05,
              2 * s.occlusion_step);
  // Across an object the mask past its points is its ragged edge over the floor.
  EXPECT_EQ(hiddenExtension(stick, {-0.10, 0, 0.002}, -Eigen::Vector3d::UnitX(), masked, MaskPastEnd::IsItsEdge, s), 0.0);
}

// A screw seen from above whose mask, dilated by the detector, runs a pixel
// past its sides: its width and grasp width stay as measured.
TEST(Occlusion, AMaskRunningPastAnObjectsSidesDoesNotWidenIt) {
  const auto s = settings().geometry;
  ObjectGeometry screw;
  screw.position = {0, 0, 0.002};
  screw.extents.length = core::Quantity{0.03, 0.001};
  screw.extents.width = core::Quantity{0.004, 0.001};
  screw.extents.height = core::Quantity{0.004, 0.001};
  screw.grasp_width = screw.extents.width;
  const SensorFrame frame = floorSeenFromAboveWithAWall(false);
  const cv::Rect box(95, 97, 10, 6);  // 5 x 3 cm around the screw: u = 200 x + 100, v = 100 - 200 y
  const cv::Mat mask(box.size(), CV_8UC1, cv::Scalar(255));
  boundOccludedExtents(screw, {{&frame, box, mask}}, s);
  EXPECT_DOUBLE_EQ(screw.extents.width->value, 0.004);
  EXPECT_DOUBLE_EQ(screw.grasp_width->value, 0.004);
}

TEST(Occlusion, AStickHalfBehindAWallIsBoundedAroundItsTrueLengthAndAWholeOneIsNot) {
  const auto s = settings().geometry;
  ObjectGeometry stick = stickUpToTheWall();
  const SensorFrame frame = floorSeenFromAboveWithAWall(true);
  boundOccludedExtents(stick, {{&frame, cv::Rect(), cv::Mat()}}, s);
  EXPECT_GT(stick.extents.length->value, 0.15);
  EXPECT_NEAR(stick.extents.length->value, 0.25, 2 * stick.extents.length->stddev);
  EXPECT_GT(stick.extents.length->stddev, 0.02);
  EXPECT_DOUBLE_EQ(stick.extents.width->value, 0.01);  // its sides show the floor
  const SensorFrame clear = floorSeenFromAboveWithAWall(false);
  ObjectGeometry whole = stickUpToTheWall();
  boundOccludedExtents(whole, {{&clear, cv::Rect(), cv::Mat()}}, s);
  EXPECT_DOUBLE_EQ(whole.extents.length->value, 0.15);
  EXPECT_DOUBLE_EQ(whole.extents.length->stddev, 0.001);
}

TEST(FreeArea, ObjectsStandingOnATopTakeTheirFootprint) {
  core::ObjectEvidence table, plate, elsewhere;
  table.position = {1, 0, 0.225};
  table.support.height = core::Quantity{0.45, 0.001};
  table.support.length = core::Quantity{0.6, 0.002};
  table.support.width = core::Quantity{0.4, 0.002};
  table.support.area = core::Quantity{0.24, 0.002};
  plate.position = {1.1, 0.05, 0.46};
  plate.extents = {core::Quantity{0.2, 0.002}, core::Quantity{0.2, 0.002}, core::Quantity{0.02, 0.002}};
  elsewhere = plate;
  elsewhere.position = {3, 0, 0.46};
  std::vector<core::ObjectEvidence> objects{table, plate, elsewhere};
  computeFreeAreas(objects);
  ASSERT_TRUE(objects[0].support.free_area);
  EXPECT_NEAR(objects[0].support.free_area->value, 0.24 - 0.04, 1e-9);
  EXPECT_GT(objects[0].support.free_area->stddev, objects[0].support.area->stddev);
}

TEST(Association, MatchesClosestCompatiblePairsOneToOne) {
  const auto s = settings().association;
  const std::vector<Track> known{Track::around("cup", 0, 0, 0.04, 0.04), Track::around("bowl", 0.3, 0, 0.06, 0.06)};
  const std::vector<Track> seen{Track::around("bowl", 0.31, 0.01, 0.06, 0.06), Track::around("mug", 0.02, 0, 0.04, 0.04),
                                Track::around("cup", 0.01, 0.0, 0.04, 0.04), Track::around("spoon", 0.0, 0.0, 0.02, 0.02)};
  const auto match = associate(known, seen, s);
  EXPECT_EQ(match, (std::vector<int>{1, -1, 0, -1}));  // the mug loses the cup to a closer cup; a spoon is no cup
}

TEST(Association, OverlappingFootprintsMatchEvenWithDistantCentres) {
  auto s = settings().association;
  // One camera saw a table's near half, another its far half.
  const Track near_half = Track::around("table", 0.0, -0.15, 0.3, 0.15), far_half = Track::around("table", 0.0, 0.1, 0.3, 0.2);
  EXPECT_EQ(associate({near_half}, {far_half}, s), std::vector<int>{0});
  s.min_overlap = 0.9;
  EXPECT_EQ(associate({near_half}, {far_half}, s), std::vector<int>{-1});
}

core::ObjectEvidence observation(const std::string& label, double x, double y, double z) {
  core::ObjectEvidence evidence;
  evidence.label = label;
  evidence.score = 0.8;
  evidence.position = {x, y, z};
  evidence.extents = {core::Quantity{0.08, 0.002}, core::Quantity{0.08, 0.002}, core::Quantity{0.1, 0.002}};
  return evidence;
}

// A look at one object: which of the view's observations is it again.
TEST(Association, AnObjectLookedAtIsTheObservationItMatches) {
  const auto s = settings().association;
  core::ObjectEvidence known = observation("cup", 0.5, 0.0, 0.9);
  const std::vector<core::ObjectEvidence> seen{observation("bowl", 0.5, 0.0, 0.9), observation("cup", 0.9, 0.0, 0.9),
                                               observation("cup", 0.52, 0.01, 0.9)};
  EXPECT_EQ(observationOf(known, seen, s), std::optional<size_t>(2));  // pushed 2 cm; the bowl is no cup, the other cup too far
  known.position = {2.0, 0.0, 0.9};
  EXPECT_FALSE(observationOf(known, seen, s));
}

TEST(UpdateGraph, KeepsIdsAcrossStepsAssignsRegionsAndMarksTheInspectedOne) {
  const auto s = settings().association;
  const std::vector<core::RegionVolume> regions{{"countertop", {1, 0, 0.9}, 0.2, 0.8, 0.25},
                                                {"D1", {0.7, -0.5, 0.6}, 0.2, 0.18, 0.15}};
  core::ObservedGraph graph;
  graph.addRegion({"countertop", "surface", true, {}});
  graph.addRegion({"D1", "drawer", false, {}});
  const auto first = updateGraph(graph, {observation("cup", 1.0, -0.6, 0.95), observation("cup", 1.0, 0.2, 0.95)}, regions, "", s);
  EXPECT_EQ(first, (std::vector<std::string>{"cup_1", "cup_2"}));
  EXPECT_EQ(graph.findObject("cup_1")->region, "countertop");
  // Seen again from a little off, plus a spoon in the drawer just opened.
  const auto second = updateGraph(graph, {observation("spoon", 0.7, -0.5, 0.62), observation("mug", 1.01, -0.59, 0.95)},
                                  regions, "D1", s);
  EXPECT_EQ(second, (std::vector<std::string>{"spoon_1", "cup_1"}));
  EXPECT_EQ(graph.objects().size(), 3u);
  EXPECT_EQ(graph.findObject("spoon_1")->region, "D1");
  EXPECT_TRUE(graph.findRegion("D1")->inspected);
  EXPECT_TRUE(graph.findRegion("D1")->open);
  EXPECT_EQ(graph.findRegion("D1")->contains, std::vector<std::string>{"spoon_1"});
  EXPECT_EQ(graph.step(), 2);
}

TEST(UpdateGraph, AnObjectLooksInARowSawNothingOfIsDismissedWithItsPlaceInItsRegion) {
  const auto s = settings().association;
  ASSERT_EQ(s.looks_to_dismiss, 2);
  const std::vector<core::RegionVolume> regions{{"countertop", {1, 0, 0.9}, 0.2, 0.8, 0.25}};
  core::ObservedGraph graph;
  graph.addRegion({"countertop", "surface", true, {}});
  updateGraph(graph, {observation("cup", 1.0, -0.6, 0.95), observation("cup", 1.0, 0.2, 0.95)}, regions, "", s);
  LookMisses misses(s.looks_to_dismiss);
  // A look aimed at both sees cup_1 again, and nothing where cup_2 was: a miss the detector may have made.
  auto matched = updateGraph(graph, {observation("cup", 1.01, -0.6, 0.95)}, regions, "", s);
  auto look = misses.record(graph, {"cup_1", "cup_2", "cup_9"}, matched);
  EXPECT_EQ(look.unseen, std::vector<std::string>{"cup_2"});
  EXPECT_TRUE(look.dismissed.empty());
  ASSERT_NE(graph.findObject("cup_2"), nullptr);
  // Seen by the next look, it starts over; two looks in a row that see nothing dismiss it.
  matched = updateGraph(graph, {observation("cup", 1.0, 0.2, 0.95)}, regions, "", s);
  EXPECT_TRUE(misses.record(graph, {"cup_2"}, matched).unseen.empty());
  EXPECT_TRUE(misses.record(graph, {"cup_2"}, updateGraph(graph, {}, regions, "", s)).dismissed.empty());
  look = misses.record(graph, {"cup_2"}, updateGraph(graph, {}, regions, "", s));
  EXPECT_EQ(look.dismissed, std::vector<std::string>{"cup_2"});
  EXPECT_EQ(graph.findObject("cup_2"), nullptr);
  ASSERT_NE(graph.findObject("cup_1"), nullptr);
  EXPECT_EQ(graph.findRegion("countertop")->contains, std::vector<std::string>{"cup_1"});
}

TEST(UpdateGraph, AnObjectInNoRegionStandingOnAnothersTopIsOnIt) {
  const auto s = settings().association;
  core::ObservedGraph graph;
  core::ObjectEvidence table = observation("coffee table", 2.0, 0.0, 0.225);
  table.extents = {core::Quantity{1.0, 0.002}, core::Quantity{0.6, 0.002}, core::Quantity{0.45, 0.002}};
  table.support.height = core::Quantity{0.45, 0.002};
  table.support.length = core::Quantity{1.0, 0.002};
  table.support.width = core::Quantity{0.6, 0.002};
  const auto cup = observation("cup", 1.8, 0.15, 0.5), beside = observation("cup", 2.9, 0.0, 0.05);
  updateGraph(graph, {table, cup, beside}, {}, "", s);
  updateGraph(graph, {table, cup}, {}, "", s);  // seen again: the relation is kept once
  ASSERT_EQ(graph.relations().size(), 1u);
  EXPECT_EQ(graph.relations()[0].predicate, core::kStandsOnRelation);
  EXPECT_EQ(graph.relations()[0].subject, "cup_1");
  EXPECT_EQ(graph.relations()[0].object, "coffee_table_1");
}

// The workbench, seen as an object under its region's top, is named as the region.
TEST(UpdateGraph, AFixtureSeenUnderItsRegionTakesTheRegionsId) {
  core::ObservedGraph graph;
  core::RegionVolume top{"workbench", {1.1, 0.0, 0.9}, 0.25, 0.7};
  top.fixture = "workbench";
  core::ObjectEvidence bench = observation("workbench", 1.2, 0.0, 0.45);
  bench.extents = {core::Quantity{1.6, 0.002}, core::Quantity{0.7, 0.002}, core::Quantity{0.9, 0.002}};
  const auto elsewhere = observation("workbench", 3.0, 0.0, 0.45);
  EXPECT_EQ(updateGraph(graph, {bench, elsewhere}, {top}, "", settings().association),
            (std::vector<std::string>{"workbench", "workbench_1"}));
}

TEST(PerceptionSettings, BadFilesNameTheFieldAndProblem) {
  auto document = core::loadDocument(GRAB_TAMP_CONFIG_DIR "/perception.yaml");
  document["detector"] = "lidar";
  document["geometry"]["voxel_leaf"] = -1;
  document["association"]["compatible_labels"][0] = "cup";
  document["sim_detector"].erase("recall");
  document["sim_detector"]["recal"] = 0.9;
  try {
    PerceptionSettings::fromDocument(document, "broken.yaml");
    FAIL() << "accepted a broken file";
  } catch (const core::InputError& error) {
    const std::string message = error.what();
    for (const char* expected : {"broken.yaml", "detector: unknown detector 'lidar'", "geometry.voxel_leaf: must be in",
                                 "association.compatible_labels[0]: must be a list", "sim_detector.recall: required field",
                                 "sim_detector.recal: unknown field"})
      EXPECT_NE(message.find(expected), std::string::npos) << expected << " in\n" << message;
  }
}

}  // namespace
}  // namespace grab_tamp::perception
