// The closer look's choice of what to look at, on hand-made graphs and grounding states.
#include <gtest/gtest.h>

#include <cmath>

#include "grab_tamp/coordinator/closer_look.h"

namespace grab_tamp::coordinator {
namespace {

core::ObjectEvidence object(const std::string& id, const std::string& region, std::array<double, 3> at, double size) {
  core::ObjectEvidence evidence;
  evidence.id = id;
  evidence.label = "cup";
  evidence.region = region;
  evidence.position = at;
  evidence.extents.length = core::Quantity{size, 0.003};
  evidence.extents.height = core::Quantity{size / 2, 0.003};
  return evidence;
}

core::ObservedGraph sideboardWithTwoCups() {
  core::ObservedGraph graph;
  graph.addRegion({"sideboard", "surface", true, {}, true});
  graph.update({object("cup_1", "sideboard", {1.0, 0.2, 0.9}, 0.08), object("cup_2", "sideboard", {1.2, 0.4, 0.9}, 0.08)});
  return graph;
}

RoleState cupsWithOneUnknown() {
  RoleState role;
  role.role = "drink_cup";
  role.candidates = {"cup_1", "cup_2"};
  role.unknown = {{"cup_2", "OPEN_CAVITY"}};
  role.in_reason = true;
  role.short_of_candidates = true;
  return role;
}

LookSettings settings() {
  LookSettings s;
  s.budget = 3;
  s.min_distance = 0.5;
  s.max_distance = 0.9;
  s.focal_pixels = 400;
  s.target_pixels = 100;
  s.view_pixels = 480;
  return s;
}

TEST(CloserLook, LooksAtTheCandidateWhoseCheckIsUnknownFromNearEnoughToSeeIt) {
  const auto look = nextLook(sideboardWithTwoCups(), {cupsWithOneUnknown()}, {}, {}, true, settings());
  ASSERT_TRUE(look);
  EXPECT_EQ(look->kind, Look::Kind::Object);
  EXPECT_EQ(look->subject, "cup_2");
  EXPECT_EQ(look->role, "drink_cup");
  EXPECT_EQ(look->unknown_predicates, std::vector<std::string>{"OPEN_CAVITY"});
  EXPECT_EQ(look->target, (std::array<double, 3>{1.2, 0.4, 0.9}));
  EXPECT_DOUBLE_EQ(look->distance, 0.5);  // 0.08 m over 100 px at f = 400 px is 0.32 m: the nearest stand
  EXPECT_NE(look->why.find("OPEN_CAVITY unknown for cup_2"), std::string::npos);
  EXPECT_TRUE(look->whole_in_view);  // 64 px of 480: seeing nothing there would mean it is not there
}

TEST(CloserLook, AStickIsLookedAtFromAcrossItsLengthAndACupFromAnywhere) {
  core::ObservedGraph graph;
  graph.addRegion({"B1", "bin", true, {}, true});
  core::ObjectEvidence stirrer = object("stirrer_1", "B1", {0.75, -0.9, 0.02}, 0.1);
  stirrer.label = "stirrer";
  stirrer.yaw = 1.5;
  stirrer.extents.width = core::Quantity{0.01, 0.003};
  graph.update({stirrer});
  RoleState role{"stirrer", {"stirrer_1"}, {{"stirrer_1", "REACHES_BOTTOM"}}, {}, true, false};
  const auto look = nextLook(graph, {role}, {}, {}, true, settings());
  ASSERT_TRUE(look);
  ASSERT_EQ(look->around.size(), 2u);
  EXPECT_NEAR(std::abs(std::remainder(look->around[0] - 1.5, 2 * M_PI)), M_PI / 2, 1e-9);
  EXPECT_NEAR(std::abs(std::remainder(look->around[1] - look->around[0], 2 * M_PI)), M_PI, 1e-9);
  const auto at_cup = nextLook(sideboardWithTwoCups(), {cupsWithOneUnknown()}, {}, {}, true, settings());
  ASSERT_TRUE(at_cup);
  EXPECT_TRUE(at_cup->around.empty());  // no width measured: no stick
}

// An unknown relation names two objects: the look goes to the one whose
// evidence is less certain, whichever role comes first.
TEST(CloserLook, OfAnUnknownPairTheLessCertainObjectIsLookedAt) {
  core::ObservedGraph graph;
  graph.addRegion({"B1", "bin", true, {}, true});
  core::ObjectEvidence cup = object("cup_1", "B1", {0.5, -0.9, 0.9}, 0.08);
  core::ObjectEvidence stirrer = object("stirrer_1", "B1", {0.75, -0.9, 0.02}, 0.15);
  stirrer.extents.length = core::Quantity{0.15, 0.04};  // one end hidden
  graph.update({cup, stirrer});
  RoleState cups{"coffee_cup", {"cup_1"}, {{"cup_1", "REACHES_BOTTOM"}}, {}, true, true};
  RoleState stirrers{"stirrer", {"stirrer_1"}, {{"stirrer_1", "REACHES_BOTTOM"}}, {}, true, true};
  const auto look = nextLook(graph, {cups, stirrers}, {}, {}, true, settings());
  ASSERT_TRUE(look);
  EXPECT_EQ(look->subject, "stirrer_1");
  EXPECT_EQ(look->role, "stirrer");
  EXPECT_EQ(look->unknown_predicates, std::vector<std::string>{"REACHES_BOTTOM"});
}

// A driver whose tip type was read once, against a screw read the same way
// three times: the driver's reading is the one a look may overturn.
TEST(CloserLook, OfAPairWhoseTypesDifferTheOneReadLessSurelyIsLookedAt) {
  core::ObservedGraph graph;
  graph.addRegion({"workbench", "surface", true, {}, true});
  core::ObjectEvidence driver = object("driver_1", "workbench", {0.5, 0.9, 0.9}, 0.2);
  driver.tip = {"flat", core::Quantity{0.002, 0.0001}, {}};
  core::ObjectEvidence screw = object("screw_1", "workbench", {0.6, 0.9, 0.9}, 0.03);
  screw.extents.length = core::Quantity{0.03, 0.01};  // much less certain in size
  screw.tip = {"phillips", core::Quantity{0.002, 0.0001}, {{"phillips", 3}}};
  graph.update({driver, screw});
  RoleState screws{"screw", {"screw_1"}, {{"screw_1", "FITS_TOOL_HEAD"}}, {}, true, true};
  RoleState drivers{"driver", {"driver_1"}, {{"driver_1", "FITS_TOOL_HEAD"}}, {}, true, true};
  const auto look = nextLook(graph, {screws, drivers}, {}, {}, true, settings());
  ASSERT_TRUE(look);
  EXPECT_EQ(look->subject, "driver_1");
}

TEST(CloserLook, ALargeObjectIsLookedAtFromFartherAway) {
  core::ObservedGraph graph;
  graph.update({object("table_1", "", {2, 0, 0.3}, 0.2)});
  RoleState role;
  role.role = "table";
  role.candidates = {"table_1"};
  role.unknown = {{"table_1", "PLANAR_SUPPORT"}};
  role.in_reason = true;
  const auto look = nextLook(graph, {role}, {}, {}, true, settings());
  ASSERT_TRUE(look);
  EXPECT_DOUBLE_EQ(look->distance, 0.8);  // 0.2 m * 400 / 100
  EXPECT_TRUE(look->whole_in_view);
  // A 1.6 m bench from the farthest stand spans 711 px: a view cut by its edges is no sign of absence.
  graph.update({object("bench_1", "", {2, 1, 0.4}, 1.6)});
  role.candidates = {"bench_1"};
  role.unknown = {{"bench_1", "PLANAR_SUPPORT"}};
  const auto bench = nextLook(graph, {role}, {}, {}, true, settings());
  ASSERT_TRUE(bench);
  EXPECT_DOUBLE_EQ(bench->distance, 0.9);
  EXPECT_FALSE(bench->whole_in_view);
}

TEST(CloserLook, OnlyRolesTheReasonNamesAreLookedFor) {
  RoleState role = cupsWithOneUnknown();
  role.in_reason = false;
  EXPECT_FALSE(nextLook(sideboardWithTwoCups(), {role}, {}, {}, false, settings()));
}

TEST(CloserLook, EachObjectIsLookedAtOnceAndTheBudgetBinds) {
  const auto graph = sideboardWithTwoCups();
  const auto first = nextLook(graph, {cupsWithOneUnknown()}, {}, {}, true, settings());
  ASSERT_TRUE(first);
  EXPECT_FALSE(nextLook(graph, {cupsWithOneUnknown()}, {}, {*first}, true, settings()));
  LookSettings none = settings();
  none.budget = 0;
  EXPECT_FALSE(nextLook(graph, {cupsWithOneUnknown()}, {}, {}, true, none));
}

TEST(CloserLook, APlaceIsLookedOverForMoreCandidatesOnlyOnceNoRegionIsLeft) {
  const auto graph = sideboardWithTwoCups();
  RoleState role = cupsWithOneUnknown();
  role.unknown.clear();
  EXPECT_FALSE(nextLook(graph, {role}, {}, {}, true, settings()));
  const auto look = nextLook(graph, {role}, {}, {}, false, settings());
  ASSERT_TRUE(look);
  EXPECT_EQ(look->kind, Look::Kind::Place);
  EXPECT_EQ(look->subject, "sideboard");
  EXPECT_NEAR(look->target[0], 1.1, 1e-12);  // the centre of the candidates standing there
  EXPECT_NEAR(look->target[1], 0.3, 1e-12);
  EXPECT_DOUBLE_EQ(look->distance, 0.9);
  EXPECT_FALSE(nextLook(graph, {role}, {}, {*look}, false, settings()));
  role.short_of_candidates = false;
  EXPECT_FALSE(nextLook(graph, {role}, {}, {}, false, settings()));
}

TEST(CloserLook, ARoleWithNoCandidateLooksIntoTheInspectedRegionsFromNearEmptiestFirst) {
  core::ObservedGraph graph;
  graph.addRegion({"left_drawer", "drawer", true, {}, true});
  graph.addRegion({"right_drawer", "drawer", true, {}, true});
  graph.addRegion({"tool_cabinet", "cabinet", true, {}, true});
  graph.update({object("driver_1", "tool_cabinet", {0.6, 0.0, 0.9}, 0.15)});
  RoleState screw;
  screw.role = "screw";
  screw.in_reason = true;
  const std::vector<RegionPoint> inspected{
      {"tool_cabinet", {0.6, 0.0, 0.9}}, {"left_drawer", {0.5, 0.2, 0.6}}, {"right_drawer", {0.5, -0.2, 0.6}}};
  EXPECT_FALSE(nextLook(graph, {screw}, inspected, {}, true, settings()));  // inspect what is left first
  const auto first = nextLook(graph, {screw}, inspected, {}, false, settings());
  ASSERT_TRUE(first);
  EXPECT_EQ(first->kind, Look::Kind::Place);
  EXPECT_EQ(first->subject, "left_drawer");
  EXPECT_EQ(first->target, inspected[1].floor);
  EXPECT_DOUBLE_EQ(first->distance, 0.5);
  const auto second = nextLook(graph, {screw}, inspected, {*first}, false, settings());
  ASSERT_TRUE(second);
  EXPECT_EQ(second->subject, "right_drawer");
  const auto third = nextLook(graph, {screw}, inspected, {*first, *second}, false, settings());
  ASSERT_TRUE(third);
  EXPECT_EQ(third->subject, "tool_cabinet");  // where something was seen, last
  EXPECT_FALSE(nextLook(graph, {screw}, inspected, {*first, *second, *third}, false, settings()));
}

TEST(CloserLook, ChecksAfterTellWhatTheLookResolved) {
  const auto look = nextLook(sideboardWithTwoCups(), {cupsWithOneUnknown()}, {}, {}, true, settings());
  ASSERT_TRUE(look);
  RoleState after = cupsWithOneUnknown();
  using Checks = std::vector<std::pair<std::string, std::string>>;
  EXPECT_EQ(checksAfter(*look, {after}), (Checks{{"OPEN_CAVITY", "unknown"}}));
  after.unknown.clear();
  EXPECT_EQ(checksAfter(*look, {after}), (Checks{{"OPEN_CAVITY", "satisfied"}}));
  after.violated = {{"cup_2", "OPEN_CAVITY"}};
  EXPECT_EQ(checksAfter(*look, {after}), (Checks{{"OPEN_CAVITY", "violated"}}));
}

}  // namespace
}  // namespace grab_tamp::coordinator
