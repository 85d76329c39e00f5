#include <gtest/gtest.h>

#include <algorithm>

#include "test_support.h"

namespace grab_tamp::test {
namespace {

// The paper's Fig. 1: a narrow spoon fits both a small and a wide bowl, a
// large serving spoon only the wide one.
const char* kSoupSpec = R"(
roles:
  - {id: bowl, categories: [bowl], cardinality: 2, unary: [OPEN_CAVITY]}
  - {id: spoon, categories: [spoon], cardinality: 2, unary: [ELONGATED_OBJECT]}
relations:
  - {role_a: spoon, role_b: bowl, predicate: INSERTABLE_IN, pairing: per_instance}
)";

std::vector<ObjectEvidence> soupScene() {
  return {Evidence("bowl_small", "bowl", 0.9).cavity(0.12, 0.05), Evidence("bowl_wide", "bowl", 0.8).cavity(0.18, 0.07),
          Evidence("spoon_large", "spoon", 0.95).extents(0.36, 0.115), Evidence("spoon_narrow", "spoon", 0.7).extents(0.15, 0.035)};
}

// Each role instance, in order, takes the most confident verified candidate
// not yet used, with no regard for the other roles: the per-role choice the
// paper argues against. Returns whether that assignment is valid.
bool greedyPerRoleSucceeds(const TaskSpec& spec, const ObservedGraph& graph) {
  const ExpandedTask task = expandRoles(spec);
  const Verification v = verifyCandidates(spec, graph, configuredPredicates(), VerificationLevel::Binary, {});
  std::vector<int> objects;
  for (const auto& instance : task.instances) {
    int best = -1;
    for (int o : v.roles[instance.role].verified) {
      const bool used = std::find(objects.begin(), objects.end(), o) != objects.end();
      if (!used && (best < 0 || graph.objects()[o].score > graph.objects()[best].score)) best = o;
    }
    if (best < 0) return false;
    objects.push_back(best);
  }
  return satisfiesAll({spec, task, v, graph, configuredPredicates()}, objects);
}

TEST(Grounding, Fig1JointAssignmentSucceedsWhereGreedyFails) {
  const TaskSpec spec = specFromYaml(kSoupSpec);
  const ObservedGraph graph = graphOf(soupScene());
  EXPECT_FALSE(greedyPerRoleSucceeds(spec, graph));
  const GroundingOutcome outcome = ground(spec, graph);
  ASSERT_TRUE(outcome.sufficient) << outcome.reason.text();
  EXPECT_EQ(outcome.count, 2U);  // the two bowl instances may swap
  for (const auto& grounding : outcome.all_groundings) {
    for (int k : {1, 2}) {
      std::string bowl, spoon;
      for (const auto& [instance, object] : grounding) {
        if (instance == "bowl#" + std::to_string(k)) bowl = object;
        if (instance == "spoon#" + std::to_string(k)) spoon = object;
      }
      EXPECT_EQ(spoon == "spoon_large", bowl == "bowl_wide") << bowl << " with " << spoon;
    }
  }
}

TEST(Grounding, Fig1SelectionPrefersConfidenceThenIdOrder) {
  const GroundingOutcome outcome = ground(specFromYaml(kSoupSpec), graphOf(soupScene()));
  ASSERT_TRUE(outcome.sufficient);
  // Both groundings use the same objects, so scores tie and the id order decides: bowl#1 = bowl_small.
  EXPECT_EQ(assigned(outcome, "bowl#1"), "bowl_small");
  EXPECT_EQ(assigned(outcome, "spoon#1"), "spoon_narrow");
}

TEST(Grounding, BinaryChecksRunOnlyOnUnarySurvivorsAndAtMostOncePerPair) {
  std::vector<ObjectEvidence> objects = soupScene();
  objects.push_back(Evidence("bowl_flat", "bowl").cavity(0.20, 0.01));  // fails OPEN_CAVITY
  const GroundingOutcome outcome = ground(specFromYaml(kSoupSpec), graphOf(objects));
  // 2 verified spoons x 2 verified bowls, although two per-instance relations use the pair table.
  EXPECT_EQ(outcome.checks.binary, 4U);
  EXPECT_EQ(outcome.checks.unary, 5U);
  EXPECT_EQ(outcome.checks.semantic, 10U);
}

TEST(Grounding, VerificationLevelsForTheAblation) {
  std::vector<ObjectEvidence> objects{Evidence("bowl_small", "bowl").cavity(0.12, 0.05),
                                      Evidence("bowl_flat", "bowl").cavity(0.20, 0.01),
                                      Evidence("spoon_large", "spoon").extents(0.36, 0.115),
                                      Evidence("spoon_large_2", "spoon").extents(0.34, 0.11)};
  const TaskSpec spec = specFromYaml(kSoupSpec);
  const ObservedGraph graph = graphOf(objects);
  EXPECT_TRUE(ground(spec, graph, VerificationLevel::Semantic).sufficient);  // labels alone look fine
  const GroundingOutcome unary = ground(spec, graph, VerificationLevel::Unary);
  EXPECT_FALSE(unary.sufficient);  // bowl_flat is no cavity
  EXPECT_EQ(unary.checks.binary, 0U);
  const GroundingOutcome binary = ground(spec, graph, VerificationLevel::Binary);
  EXPECT_FALSE(binary.sufficient);
}

TEST(Grounding, Fig3OneStirrerReusedForBothCups) {
  const TaskSpec spec = specFromYaml(R"(
roles:
  - {id: cup, categories: [cup], cardinality: 2}
  - {id: stirrer, categories: [stirrer]}
relations:
  - {role_a: stirrer, role_b: cup, predicate: REACHES_BOTTOM, pairing: all_instances})");
  const ObservedGraph graph = graphOf({Evidence("cup_tall", "cup").cavity(0.08, 0.12), Evidence("cup_low", "cup").cavity(0.08, 0.06),
                                       Evidence("stirrer_short", "stirrer").extents(0.12, 0.01),
                                       Evidence("stirrer_long", "stirrer").extents(0.18, 0.01)});
  const GroundingOutcome outcome = ground(spec, graph);
  ASSERT_TRUE(outcome.sufficient);
  EXPECT_EQ(assigned(outcome, "stirrer"), "stirrer_long");  // the short one cannot serve the tall cup
  EXPECT_EQ(outcome.count, 2U);
}

TEST(Grounding, ReuseForcesOneObjectAcrossInstances) {
  const TaskSpec spec = specFromYaml(R"(
roles:
  - {id: cup, categories: [cup], cardinality: 2}
  - {id: stirrer, categories: [stirrer], cardinality: 2}
relations:
  - {role_a: stirrer, role_b: cup, predicate: REACHES_BOTTOM, pairing: per_instance}
constraints:
  - {kind: reuse, roles: [stirrer]})");
  const ObservedGraph graph = graphOf({Evidence("cup_tall", "cup").cavity(0.08, 0.12), Evidence("cup_low", "cup").cavity(0.08, 0.06),
                                       Evidence("stirrer_short", "stirrer").extents(0.12, 0.01),
                                       Evidence("stirrer_long", "stirrer").extents(0.18, 0.01)});
  const GroundingOutcome outcome = ground(spec, graph);
  ASSERT_TRUE(outcome.sufficient);
  EXPECT_EQ(outcome.count, 2U);
  EXPECT_EQ(assigned(outcome, "stirrer#1"), "stirrer_long");
  EXPECT_EQ(assigned(outcome, "stirrer#2"), "stirrer_long");
}

TEST(Grounding, DistinctIsTheDefaultAndMayShareLiftsIt) {
  const char* roles = R"(
roles:
  - {id: plate_support, categories: [table]}
  - {id: remote_support, categories: [table]}
)";
  const ObservedGraph one_table = graphOf({Evidence("coffee_table", "table").support(0.45, 1.0, 0.6, 0.5)});
  const GroundingOutcome distinct = ground(specFromYaml(roles), one_table);
  EXPECT_FALSE(distinct.sufficient);
  ASSERT_FALSE(distinct.reason.items.empty());
  EXPECT_EQ(distinct.reason.items.back().kind, ReasonKind::AssignmentConflict);
  EXPECT_NE(distinct.reason.text().find("distinct(plate_support, remote_support)"), std::string::npos)
      << distinct.reason.text();
  const GroundingOutcome shared =
      ground(specFromYaml(std::string(roles) + "constraints:\n  - {kind: may_share, roles: [plate_support, remote_support]}"),
             one_table);
  ASSERT_TRUE(shared.sufficient);
  EXPECT_EQ(assigned(shared, "plate_support"), "coffee_table");
  EXPECT_EQ(assigned(shared, "remote_support"), "coffee_table");
}

TEST(Grounding, SetLevelConstraintOnASharedSupport) {
  const std::string spec_text = R"(
roles:
  - {id: table, categories: [table], unary: [PLANAR_SUPPORT]}
  - {id: bowl, categories: [bowl], cardinality: 2}
  - {id: remote, categories: [remote]}
constraints:
  - {kind: set_level, roles: [table, bowl, remote], predicate: FITS_SET_ON})";
  const std::vector<ObjectEvidence> items{Evidence("bowl_1", "bowl").extents(0.2, 0.2), Evidence("bowl_2", "bowl").extents(0.2, 0.2),
                                          Evidence("remote_1", "remote").extents(0.18, 0.05)};
  std::vector<ObjectEvidence> small_table = items, large_table = items;
  small_table.push_back(Evidence("side_table", "table").support(0.5, 0.5, 0.4, 0.12));
  large_table.push_back(Evidence("side_table", "table").support(0.5, 0.5, 0.4, 0.12));
  large_table.push_back(Evidence("coffee_table", "table").support(0.45, 1.2, 0.6, 0.7));
  const GroundingOutcome small = ground(specFromYaml(spec_text), graphOf(small_table));
  EXPECT_FALSE(small.sufficient);
  EXPECT_NE(small.reason.text().find("FITS_SET_ON(table, bowl#1, bowl#2, remote)"), std::string::npos)
      << small.reason.text();
  const GroundingOutcome large = ground(specFromYaml(spec_text), graphOf(large_table));
  ASSERT_TRUE(large.sufficient);
  EXPECT_EQ(assigned(large, "table"), "coffee_table");
  EXPECT_GT(large.checks.set_level, 0U);
}

TEST(Grounding, SearchModesFirstAllCount) {
  const TaskSpec spec = specFromYaml("roles:\n  - {id: cup, categories: [cup], cardinality: 2}");
  const ObservedGraph graph = graphOf({Evidence("a", "cup"), Evidence("b", "cup"), Evidence("c", "cup")});
  const ExpandedTask task = expandRoles(spec);
  const Verification v = verifyCandidates(spec, graph, configuredPredicates(), VerificationLevel::Binary, {});
  const GroundingProblem problem{spec, task, v, graph, configuredPredicates()};
  EXPECT_EQ(groundRoles(problem, SearchMode::First).solutions.size(), 1U);
  EXPECT_EQ(groundRoles(problem, SearchMode::All).solutions.size(), 6U);  // ordered pairs of 3 distinct cups
  const GroundingSearch counted = groundRoles(problem, SearchMode::Count);
  EXPECT_EQ(counted.count, 6U);
  EXPECT_TRUE(counted.solutions.empty());
  const GroundingSearch limited = groundRoles(problem, SearchMode::Count, {4});
  EXPECT_EQ(limited.count, 4U);
  EXPECT_FALSE(limited.complete);
}

TEST(FailureReason, MissingRoleMayStillBeHidden) {
  ObservedGraph graph;
  graph.addRegion({"counter", "surface", true, {}});
  graph.addRegion({"D1", "drawer", false, {}});
  graph.update({Evidence("bowl_small", "bowl").cavity(0.12, 0.05).region("counter")});
  const GroundingOutcome outcome = ground(specFromYaml(kSoupSpec), graph);
  ASSERT_FALSE(outcome.sufficient);
  EXPECT_EQ(outcome.reason.items[0].kind, ReasonKind::NoSemanticCandidate);
  EXPECT_EQ(outcome.reason.items[0].roles, (std::vector<std::string>{"spoon"}));
  EXPECT_NE(outcome.reason.text().find("role 'spoon': no observed object is a spoon; it may still be hidden in an "
                                       "uninspected region (D1)"),
            std::string::npos) << outcome.reason.text();
}

TEST(FailureReason, UnaryFailuresSayWhichPredicateAndByHowMuch) {
  const GroundingOutcome outcome =
      ground(specFromYaml(kSoupSpec), graphOf({Evidence("plate", "bowl").cavity(0.2, 0.01), Evidence("s1", "spoon").extents(0.2, 0.02),
                                               Evidence("s2", "spoon").extents(0.2, 0.02)}));
  ASSERT_FALSE(outcome.sufficient);
  EXPECT_EQ(outcome.reason.items[0].kind, ReasonKind::UnaryCheckFailed);
  EXPECT_NE(outcome.reason.text().find("plate: OPEN_CAVITY violated: inner depth = 0.01 vs 0.03 m (needs >=, off by 0.02 m)"),
            std::string::npos) << outcome.reason.text();
}

TEST(FailureReason, ACandidateInNoRegionAndOnNothingIsNowhereAPlanCanReach) {
  ObservedGraph graph = graphOf({Evidence("bowl_1", "bowl").cavity(0.18, 0.07), Evidence("bowl_2", "bowl").cavity(0.18, 0.07),
                                 Evidence("s1", "spoon").extents(0.2, 0.02), Evidence("s2", "spoon").extents(0.2, 0.02).region(""),
                                 Evidence("s3", "spoon").extents(0.2, 0.02).region("")});
  graph.addRelation({kStandsOnRelation, "s3", "bowl_1"});  // on an object: it is placed
  GroundingOutcome outcome = ground(specFromYaml(kSoupSpec), graph);
  ASSERT_TRUE(outcome.sufficient) << outcome.reason.text();
  const RoleCandidates& spoons = outcome.verification.roles[1];
  EXPECT_EQ(spoons.semantic.size(), 3U);
  EXPECT_EQ(spoons.verified.size(), 2U);
  ASSERT_EQ(spoons.rejections.size(), 1U);
  EXPECT_EQ(spoons.rejections[0].objects, std::vector<std::string>{"s2"});
  EXPECT_EQ(spoons.rejections[0].predicate, kPlacedCheck);
  outcome = ground(specFromYaml(kSoupSpec),
                   graphOf({Evidence("bowl_1", "bowl").cavity(0.18, 0.07), Evidence("bowl_2", "bowl").cavity(0.18, 0.07),
                            Evidence("s1", "spoon").extents(0.2, 0.02).region(""), Evidence("s2", "spoon").extents(0.2, 0.02).region("")}));
  ASSERT_FALSE(outcome.sufficient);
  EXPECT_NE(outcome.reason.text().find("s2: PLACED violated: seen in no region of the map and on no object"), std::string::npos)
      << outcome.reason.text();
}

// The Workshop's w10: the only screw's grasp width is unknown at the
// camera's resolution, but it is too thin for the hole whatever it
// measures. The reason names FITS_IN, which no closer look changes.
TEST(FailureReason, ACandidateAnyRelationRefutesIsNamedForItNotForItsUnknownCheck) {
  const TaskSpec spec = specFromYaml(R"(
roles:
  - {id: screw, categories: [screw], unary: [GRASPABLE]}
  - {id: workpiece, categories: [workpiece]}
relations:
  - {role_a: screw, role_b: workpiece, predicate: FITS_IN}
)");
  ObjectEvidence screw = Evidence("screw_1", "screw").nominalSize(0.0028);
  screw.grasp_width = Quantity{0.003, 0.0012};
  const ObjectEvidence workpiece = Evidence("workpiece_1", "workpiece").nominalSize(0.0045);
  GroundingOutcome outcome = ground(spec, graphOf({screw, workpiece}));
  ASSERT_FALSE(outcome.sufficient);
  ASSERT_EQ(outcome.verification.roles[0].rejections.size(), 1U);
  const CheckRecord& rejection = outcome.verification.roles[0].rejections[0];
  EXPECT_EQ(rejection.predicate, "FITS_IN");
  EXPECT_EQ(rejection.result.truth, Truth::Violated);
  EXPECT_EQ(rejection.objects, (std::vector<std::string>{"screw_1", "workpiece_1"}));
  EXPECT_NE(outcome.reason.text().find("screw_1 with workpiece_1: FITS_IN violated"), std::string::npos) << outcome.reason.text();
  EXPECT_NE(outcome.reason.text().find("its GRASPABLE is unknown"), std::string::npos) << outcome.reason.text();

  const auto standsUnknown = [](const GroundingOutcome& outcome) {
    ASSERT_EQ(outcome.verification.roles[0].rejections.size(), 1U);
    EXPECT_EQ(outcome.verification.roles[0].rejections[0].predicate, "GRASPABLE");
    EXPECT_EQ(outcome.verification.roles[0].rejections[0].result.truth, Truth::Unknown);
  };
  ObjectEvidence fitting = Evidence("screw_1", "screw").nominalSize(0.004);  // fits: its unknown check stands
  fitting.grasp_width = screw.grasp_width;
  standsUnknown(ground(spec, graphOf({fitting, workpiece})));
  // A second workpiece, itself unknown (its grasp width unmeasured), may yet take the thin screw.
  const TaskSpec graspable_workpieces = specFromYaml(R"(
roles:
  - {id: screw, categories: [screw], unary: [GRASPABLE]}
  - {id: workpiece, categories: [workpiece], unary: [GRASPABLE]}
relations:
  - {role_a: screw, role_b: workpiece, predicate: FITS_IN}
)");
  const ObjectEvidence held = Evidence("workpiece_1", "workpiece").nominalSize(0.0045).graspWidth(0.03);
  const ObjectEvidence unmeasured = Evidence("workpiece_2", "workpiece").nominalSize(0.003);
  standsUnknown(ground(graspable_workpieces, graphOf({screw, held, unmeasured})));
}

TEST(FailureReason, RelationNoPairSatisfiesNamesTheClosestPair) {
  const GroundingOutcome outcome =
      ground(specFromYaml(kSoupSpec), graphOf({Evidence("b1", "bowl").cavity(0.08, 0.05), Evidence("b2", "bowl").cavity(0.09, 0.05),
                                               Evidence("s1", "spoon").extents(0.36, 0.115), Evidence("s2", "spoon").extents(0.35, 0.11)}));
  ASSERT_FALSE(outcome.sufficient);
  const std::string text = outcome.reason.text();
  EXPECT_NE(text.find("relation INSERTABLE_IN(spoon, bowl): no candidate pair satisfies it (4 pairs: 4 violated, 0 unknown)"),
            std::string::npos) << text;
  EXPECT_NE(text.find("closest: s2 with b2"), std::string::npos) << text;
}

// Only the narrow spoon fits the small bowls, and each bowl needs its own
// spoon. The roles list comes last so that a test can append roles to it.
const char* kSpoonPerBowl = R"(
relations:
  - {role_a: spoon, role_b: bowl, predicate: INSERTABLE_IN, pairing: per_instance}
roles:
  - {id: bowl, categories: [bowl], cardinality: 2}
  - {id: spoon, categories: [spoon], cardinality: 2}
)";

std::vector<ObjectEvidence> smallBowlsScene() {
  return {Evidence("b1", "bowl").cavity(0.06, 0.04), Evidence("b2", "bowl").cavity(0.06, 0.04),
          Evidence("narrow", "spoon").extents(0.15, 0.03), Evidence("wide", "spoon").extents(0.3, 0.1)};
}

TEST(FailureReason, SmallestConflictingRoleSet) {
  const TaskSpec spec = specFromYaml(std::string(kSpoonPerBowl) + "  - {id: cup, categories: [cup], cardinality: 2}\n");
  std::vector<ObjectEvidence> objects = smallBowlsScene();
  objects.push_back(Evidence("c1", "cup"));
  objects.push_back(Evidence("c2", "cup"));
  const GroundingOutcome outcome = ground(spec, graphOf(objects));
  ASSERT_FALSE(outcome.sufficient);
  ASSERT_EQ(outcome.reason.items.size(), 1U) << outcome.reason.text();
  const ReasonItem& conflict = outcome.reason.items[0];
  EXPECT_EQ(conflict.kind, ReasonKind::AssignmentConflict);
  EXPECT_TRUE(outcome.reason.conflict_is_smallest);
  // The cups take no part in the conflict and are not named.
  EXPECT_EQ(conflict.roles, (std::vector<std::string>{"bowl#1", "bowl#2", "spoon#1", "spoon#2"}));
  EXPECT_NE(conflict.text.find("distinct(spoon#1, spoon#2)"), std::string::npos) << conflict.text;
  EXPECT_NE(conflict.text.find("INSERTABLE_IN(spoon#1, bowl#1)"), std::string::npos) << conflict.text;
}

TEST(FailureReason, IrreducibleCoreWhenTheBudgetIsExhausted) {
  const TaskSpec spec = specFromYaml(kSpoonPerBowl);
  const ObservedGraph graph = graphOf(smallBowlsScene());
  const ExpandedTask task = expandRoles(spec);
  const Verification v = verifyCandidates(spec, graph, configuredPredicates(), VerificationLevel::Binary, {});
  bool smallest = true;
  const std::vector<int> core = smallestConflict({spec, task, v, graph, configuredPredicates()}, 3, smallest);
  EXPECT_FALSE(smallest);
  EXPECT_EQ(core.size(), 4U);  // deletion leaves an irreducible core, here also the smallest
}

// Twelve cups from eleven: plain backtracking tries some 10^8 assignments
// before it rules it out. The budget stops it, and says so.
TEST(FailureReason, ASearchPastItsNodeBudgetStopsUndecidedAndSaysSo) {
  std::vector<ObjectEvidence> cups;
  for (int i = 0; i < 11; ++i) cups.push_back(Evidence("cup_" + std::to_string(i), "cup"));
  const TaskSpec spec = specFromYaml("roles:\n  - {id: cup, categories: [cup], cardinality: 12}");
  GroundingSettings settings = configuredSettings();
  settings.max_search_nodes = 10000;
  const GroundingOutcome outcome = groundTask(spec, graphOf(cups), configuredPredicates(), settings, VerificationLevel::Binary, false);
  EXPECT_FALSE(outcome.sufficient);
  EXPECT_FALSE(outcome.count_complete);
  EXPECT_EQ(outcome.search_nodes, 10000U);
  ASSERT_EQ(outcome.reason.items.size(), 1U) << outcome.reason.text();
  EXPECT_EQ(outcome.reason.items[0].kind, ReasonKind::SearchBudgetExhausted);
  EXPECT_EQ(outcome.reason.items[0].roles.size(), 12U);
  EXPECT_NE(outcome.reason.text().find("tried 10000 assignments, its budget (search.max_nodes)"), std::string::npos)
      << outcome.reason.text();
}

TEST(FailureReason, ASubsetSearchPastItsNodeBudgetIsNoConflict) {
  std::vector<ObjectEvidence> cups;
  for (int i = 0; i < 7; ++i) cups.push_back(Evidence("cup_" + std::to_string(i), "cup"));
  const TaskSpec spec = specFromYaml("roles:\n  - {id: cup, categories: [cup], cardinality: 8}");
  const ObservedGraph graph = graphOf(cups);
  const ExpandedTask task = expandRoles(spec);
  const Verification v = verifyCandidates(spec, graph, configuredPredicates(), VerificationLevel::Binary, {});
  bool smallest = true;
  EXPECT_EQ(smallestConflict({spec, task, v, graph, configuredPredicates()}, 1000, smallest).size(), 8U);
  EXPECT_TRUE(smallestConflict({spec, task, v, graph, configuredPredicates()}, 1000, smallest, 100).empty())
      << "a search that ran out is no proof that a set has no assignment";
}

}  // namespace
}  // namespace grab_tamp::test
