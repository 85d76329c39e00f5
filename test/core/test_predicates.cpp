#include <gtest/gtest.h>

#include "test_support.h"

namespace grab_tamp::test {
namespace {

CheckResult check(const std::string& name, const std::vector<ObjectEvidence>& objects, const Params& overrides = {}) {
  const auto& registry = configuredPredicates();
  EvidenceList args;
  for (const auto& object : objects) args.push_back(&object);
  return registry.evaluate(*registry.find(name), args, registry.thresholds(name, overrides));
}

Truth truthOf(const std::string& name, const std::vector<ObjectEvidence>& objects, const Params& overrides = {}) {
  return check(name, objects, overrides).truth;
}

// Thresholds in config/predicates.yaml, restated so each test shows the boundary it probes.
constexpr double kMinOpening = 0.04, kMinInnerDepth = 0.03;

TEST(Predicates, RegistryHoldsTheTwelveVocabularyPredicates) {
  const auto names = configuredPredicates().names();
  const std::vector<std::string> expected{"OPEN_CAVITY", "ELONGATED_OBJECT", "PLANAR_SUPPORT", "GRASPABLE",
                                          "INSERTABLE_IN", "REACHES_BOTTOM", "FITS_ON", "NEAR_SEAT",
                                          "FITS_TOOL_HEAD", "FITS_IN", "NEAR_WORKPIECE", "FITS_SET_ON"};
  EXPECT_EQ(names, expected);
  EXPECT_EQ(configuredPredicates().find("FITS_SET_ON")->arity, PredicateArity::Set);
  EXPECT_EQ(configuredPredicates().find("GRASPABLE")->arity, PredicateArity::Unary);
  EXPECT_EQ(configuredPredicates().find("FITS_IN")->arity, PredicateArity::Binary);
}

TEST(Predicates, OpenCavityAtAndAroundItsThresholds) {
  EXPECT_EQ(truthOf("OPEN_CAVITY", {Evidence("c", "cup").cavity(kMinOpening, kMinInnerDepth)}), Truth::Satisfied);
  EXPECT_EQ(truthOf("OPEN_CAVITY", {Evidence("c", "cup").cavity(kMinOpening - 1e-4, 0.05)}), Truth::Violated);
  EXPECT_EQ(truthOf("OPEN_CAVITY", {Evidence("c", "cup").cavity(0.05, kMinInnerDepth - 1e-4)}), Truth::Violated);
  EXPECT_EQ(truthOf("OPEN_CAVITY", {Evidence("c", "cup")}), Truth::Unknown);
  EXPECT_EQ(truthOf("OPEN_CAVITY", {Evidence("c", "cup").cavity(0.05, 0.05)}, {{"min_opening", 0.06}}),
            Truth::Violated);
}

TEST(Predicates, UncertainEvidenceNearTheThresholdIsUnknownNotViolated) {
  ObjectEvidence cup = Evidence("c", "cup").cavity(0.039, 0.05);
  cup.cavity.opening->stddev = 0.002;  // 1 mm short, 2 mm stddev: cannot decide at z = 2
  const CheckResult near = check("OPEN_CAVITY", {cup});
  EXPECT_EQ(near.truth, Truth::Unknown);
  EXPECT_NE(near.detail.find("too uncertain"), std::string::npos) << near.detail;
  cup.cavity.opening->value = 0.030;   // 10 mm short: decided despite the noise
  EXPECT_EQ(truthOf("OPEN_CAVITY", {cup}), Truth::Violated);
}

TEST(Predicates, ViolationDetailSaysByHowMuch) {
  const CheckResult result = check("OPEN_CAVITY", {Evidence("c", "cup").cavity(0.031, 0.05)});
  EXPECT_EQ(result.truth, Truth::Violated);
  EXPECT_NE(result.detail.find("opening = 0.031 vs 0.04 m"), std::string::npos) << result.detail;
  EXPECT_NE(result.detail.find("off by 0.009 m"), std::string::npos) << result.detail;
  EXPECT_LT(result.margin, 0.0);
}

TEST(Predicates, ElongatedObjectNeedsLengthAndRatio) {
  EXPECT_EQ(truthOf("ELONGATED_OBJECT", {Evidence("s", "spoon").extents(0.12, 0.04)}), Truth::Satisfied);  // ratio 3
  EXPECT_EQ(truthOf("ELONGATED_OBJECT", {Evidence("s", "spoon").extents(0.12, 0.0401)}), Truth::Violated);
  EXPECT_EQ(truthOf("ELONGATED_OBJECT", {Evidence("s", "spoon").extents(0.0999, 0.01)}), Truth::Violated);
  EXPECT_EQ(truthOf("ELONGATED_OBJECT", {Evidence("s", "spoon").extents(0.10, 0.01)}), Truth::Satisfied);
}

TEST(Predicates, PlanarSupportAreaAndHeightWindow) {
  EXPECT_EQ(truthOf("PLANAR_SUPPORT", {Evidence("t", "table").support(0.5, 0.2, 0.2, 0.04)}), Truth::Satisfied);
  EXPECT_EQ(truthOf("PLANAR_SUPPORT", {Evidence("t", "table").support(0.5, 0.19, 0.2, 0.03)}), Truth::Violated);
  EXPECT_EQ(truthOf("PLANAR_SUPPORT", {Evidence("t", "table").support(0.29, 0.5, 0.5, 0.2)}), Truth::Violated);
  EXPECT_EQ(truthOf("PLANAR_SUPPORT", {Evidence("t", "table").support(1.21, 0.5, 0.5, 0.2)}), Truth::Violated);
  EXPECT_EQ(truthOf("PLANAR_SUPPORT", {Evidence("t", "table").support(1.20, 0.5, 0.5, 0.2)}), Truth::Satisfied);
}

TEST(Predicates, GraspableWithinTheGripperStroke) {
  EXPECT_EQ(truthOf("GRASPABLE", {Evidence("d", "driver").graspWidth(0.085)}), Truth::Satisfied);
  EXPECT_EQ(truthOf("GRASPABLE", {Evidence("d", "driver").graspWidth(0.0851)}), Truth::Violated);
  EXPECT_EQ(truthOf("GRASPABLE", {Evidence("d", "driver").graspWidth(0.001)}), Truth::Satisfied);
  EXPECT_EQ(truthOf("GRASPABLE", {Evidence("d", "driver").graspWidth(0.0009)}), Truth::Violated);
  EXPECT_EQ(truthOf("GRASPABLE", {Evidence("d", "driver")}), Truth::Unknown);
}

TEST(Predicates, InsertableInComparesWidthPlusClearanceToOpening) {
  const ObjectEvidence bowl = Evidence("b", "bowl").cavity(0.12, 0.05);
  EXPECT_EQ(truthOf("INSERTABLE_IN", {Evidence("s", "spoon").extents(0.2, 0.11), bowl}), Truth::Satisfied);
  EXPECT_EQ(truthOf("INSERTABLE_IN", {Evidence("s", "spoon").extents(0.2, 0.1101), bowl}), Truth::Violated);
  EXPECT_EQ(truthOf("INSERTABLE_IN", {Evidence("s", "spoon").extents(0.2, 0.11), Evidence("b", "bowl")}),
            Truth::Unknown);
}

TEST(Predicates, ReachesBottomNeedsDepthPlusProtrusion) {
  const ObjectEvidence cup = Evidence("c", "cup").cavity(0.08, 0.09);
  EXPECT_EQ(truthOf("REACHES_BOTTOM", {Evidence("s", "stirrer").extents(0.13, 0.01), cup}), Truth::Satisfied);
  EXPECT_EQ(truthOf("REACHES_BOTTOM", {Evidence("s", "stirrer").extents(0.1299, 0.01), cup}), Truth::Violated);
}

TEST(Predicates, FitsOnChecksExtentsAndFreeArea) {
  const ObjectEvidence table = Evidence("t", "table").support(0.5, 0.40, 0.30, 0.05);
  EXPECT_EQ(truthOf("FITS_ON", {Evidence("p", "plate").extents(0.25, 0.20), table}), Truth::Satisfied);
  EXPECT_EQ(truthOf("FITS_ON", {Evidence("p", "plate").extents(0.39, 0.10), table}), Truth::Violated);  // edge margin
  EXPECT_EQ(truthOf("FITS_ON", {Evidence("p", "plate").extents(0.26, 0.20), table}), Truth::Violated);  // free area
}

TEST(Predicates, NearSeatAndNearWorkpieceUsePlanarDistance) {
  const ObjectEvidence seat = Evidence("s", "sofa").at(0.0, 0.0, 0.4);
  EXPECT_EQ(truthOf("NEAR_SEAT", {Evidence("t", "table").at(0.66, 0.88, 0.5), seat}), Truth::Satisfied);  // 1.1 m
  EXPECT_EQ(truthOf("NEAR_SEAT", {Evidence("t", "table").at(0.67, 0.88, 0.5), seat}), Truth::Violated);
  const ObjectEvidence work = Evidence("w", "workpiece").at(1.0, 1.0);
  EXPECT_EQ(truthOf("NEAR_WORKPIECE", {Evidence("d", "driver").at(1.5999, 1.0), work}), Truth::Satisfied);
  EXPECT_EQ(truthOf("NEAR_WORKPIECE", {Evidence("d", "driver").at(1.61, 1.0), work}), Truth::Violated);
}

TEST(Predicates, FitsToolHeadNeedsTypeAndSize) {
  const ObjectEvidence screw = Evidence("s", "screw").tip("phillips", 0.006, 3);
  EXPECT_EQ(truthOf("FITS_TOOL_HEAD", {Evidence("d", "driver").tip("phillips", 0.0065), screw}), Truth::Satisfied);
  EXPECT_EQ(truthOf("FITS_TOOL_HEAD", {Evidence("d", "driver").tip("phillips", 0.0066), screw}), Truth::Violated);
  EXPECT_EQ(truthOf("FITS_TOOL_HEAD", {Evidence("d", "driver").tip("flat", 0.006, 2), screw}), Truth::Violated);
  EXPECT_EQ(truthOf("FITS_TOOL_HEAD", {Evidence("d", "driver"), screw}), Truth::Unknown);
}

// A type read once may be a misreading: the mismatch asks for another look.
TEST(Predicates, ATipTypeNotSettledByItsReadingsDoesNotRefuteAFit) {
  const ObjectEvidence screw = Evidence("s", "screw").tip("phillips", 0.006, 3);
  const CheckResult once = check("FITS_TOOL_HEAD", {Evidence("d", "driver").tip("flat", 0.006), screw});
  EXPECT_EQ(once.truth, Truth::Unknown);
  EXPECT_NE(once.detail.find("'flat' vs 'phillips' differs, but one misreading may explain it"), std::string::npos)
      << once.detail;
  const Tip outvoted_by_one{"flat", core::Quantity{0.006, 0.0}, {{"flat", 2}, {"phillips", 1}}};
  EXPECT_EQ(truthOf("FITS_TOOL_HEAD", {Evidence("d", "driver").tip(outvoted_by_one), screw}), Truth::Unknown);
  EXPECT_EQ(truthOf("FITS_TOOL_HEAD", {Evidence("d", "driver").tip("flat", 0.006, 3), Evidence("s", "screw").tip("phillips", 0.006)}),
            Truth::Unknown)
      << "the screw's head was read once";
}

TEST(Predicates, FitsInAllowsLittlePlay) {
  const ObjectEvidence hole = Evidence("w", "workpiece").nominalSize(0.005);
  EXPECT_EQ(truthOf("FITS_IN", {Evidence("s", "screw").nominalSize(0.005), hole}), Truth::Satisfied);
  EXPECT_EQ(truthOf("FITS_IN", {Evidence("s", "screw").nominalSize(0.004), hole}), Truth::Satisfied);
  EXPECT_EQ(truthOf("FITS_IN", {Evidence("s", "screw").nominalSize(0.0039), hole}), Truth::Violated);
  EXPECT_EQ(truthOf("FITS_IN", {Evidence("s", "screw").nominalSize(0.0051), hole}), Truth::Violated);
  // A depth camera's box around the screw and a cavity in the block are no evidence for them.
  EXPECT_EQ(truthOf("FITS_IN", {Evidence("s", "screw").extents(0.03, 0.005), Evidence("w", "workpiece").cavity(0.005, 0.02)}),
            Truth::Unknown);
}

TEST(Predicates, FitsSetOnCountsEachObjectOnceAgainstTheFreeArea) {
  const ObjectEvidence table = Evidence("t", "table").support(0.5, 0.6, 0.4, 0.1);
  const ObjectEvidence plate = Evidence("p", "plate").extents(0.2, 0.2);  // 0.04 m^2
  const ObjectEvidence cup = Evidence("c", "cup").extents(0.1, 0.1);      // 0.01 m^2
  // (0.04 + 0.01) / 0.7 = 0.0714 <= 0.1
  EXPECT_EQ(truthOf("FITS_SET_ON", {table, plate, cup}), Truth::Satisfied);
  // Three copies of the plate's footprint would not fit, but one object shared by two roles is one plate.
  const auto& registry = configuredPredicates();
  const Params params = registry.thresholds("FITS_SET_ON", {});
  EXPECT_EQ(registry.evaluate(*registry.find("FITS_SET_ON"), {&table, &plate, &plate, &plate, &cup}, params).truth,
            Truth::Satisfied);
  EXPECT_EQ(truthOf("FITS_SET_ON", {table, plate, plate, plate, cup}), Truth::Violated);
  const ObjectEvidence tray = Evidence("tr", "tray").extents(0.3, 0.2);  // 0.06 m^2 -> 0.157 > 0.1
  EXPECT_EQ(truthOf("FITS_SET_ON", {table, plate, cup, tray}), Truth::Violated);
}

TEST(Predicates, ConfigWithAMissingThresholdNamesIt) {
  Json document = parseYamlText("uncertainty: {z: 2}\npredicates: {OPEN_CAVITY: {min_opening: 0.04}}", "p.yaml");
  try {
    PredicateRegistry::fromDocument(document, "p.yaml");
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    const std::string text = error.what();
    EXPECT_NE(text.find("p.yaml: predicates.OPEN_CAVITY.min_inner_depth: required threshold is missing"),
              std::string::npos) << text;
    EXPECT_NE(text.find("p.yaml: predicates.GRASPABLE: thresholds missing"), std::string::npos) << text;
  }
}

}  // namespace
}  // namespace grab_tamp::test
