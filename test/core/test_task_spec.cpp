#include <gtest/gtest.h>

#include <fstream>

#include "test_support.h"

namespace grab_tamp::test {
namespace {

// Runs `yaml` through validation and returns the error text ("" when valid).
std::string specErrors(const std::string& yaml) {
  try {
    specFromYaml(yaml);
    return "";
  } catch (const InputError& error) {
    return error.what();
  }
}

const char* kTwoRoles = R"(
roles:
  - {id: cup, categories: [cup], cardinality: 2, unary: [OPEN_CAVITY]}
  - {id: stirrer, categories: [stirrer]}
)";

TEST(TaskSpec, KitchenSpecLoadsFromYaml) {
  const TaskSpec spec = loadTaskSpec(std::string(GRAB_TAMP_CONFIG_DIR) + "/specs/kitchen.yaml", configuredPredicates());
  EXPECT_EQ(spec.roles.size(), 7U);
  EXPECT_EQ(spec.findRole("coffee_cup")->cardinality, 2);
  EXPECT_EQ(spec.relations.size(), 4U);
  EXPECT_EQ(spec.relations[0].pairing, Pairing::AllInstances);
  EXPECT_EQ(spec.findRole("soup_bowl")->requirements[0].params.at("min_opening"), 0.10);
  EXPECT_EQ(spec.region_order.front(), "D1");
}

TEST(TaskSpec, AnInstanceIdNamesItsRole) {
  EXPECT_EQ(roleOfInstance(instanceId("cup", 2, 2)), "cup");
  EXPECT_EQ(roleOfInstance(instanceId("stirrer", 1, 1)), "stirrer");
  EXPECT_EQ(roleOfInstance("drink_cup#10"), "drink_cup");
}

TEST(TaskSpec, JsonAndYamlGiveTheSameSpec) {
  const TaskSpec from_yaml = loadTaskSpec(std::string(GRAB_TAMP_CONFIG_DIR) + "/specs/kitchen.yaml", configuredPredicates());
  const std::string path = ::testing::TempDir() + "kitchen_spec.json";
  std::ofstream(path) << taskSpecToJson(from_yaml).dump();
  const TaskSpec from_json = loadTaskSpec(path, configuredPredicates());
  EXPECT_EQ(taskSpecToJson(from_json), taskSpecToJson(from_yaml));
}

TEST(TaskSpec, VocabularyDefaultsToTheRoleCategories) {
  const TaskSpec spec = specFromYaml(kTwoRoles);
  EXPECT_EQ(spec.vocabulary, (std::vector<std::string>{"cup", "stirrer"}));
}

TEST(TaskSpec, UnknownRoleInARelationIsNamedWithItsPath) {
  const std::string errors = specErrors(std::string(kTwoRoles) + R"(
relations:
  - {role_a: spoon, role_b: cup, predicate: INSERTABLE_IN})");
  EXPECT_NE(errors.find("test.yaml: relations[0].role_a: unknown role 'spoon'"), std::string::npos) << errors;
}

TEST(TaskSpec, UnknownRoleOrConstantInAGoal) {
  const std::string errors = specErrors(std::string(kTwoRoles) + R"(
constants: [coffee]
goals:
  - {predicate: stirred, args: [cup#2]}
  - {predicate: contains, args: [cup#3, coffee]}
  - {predicate: contains, args: [cup, milk]})");
  EXPECT_EQ(errors.find("goals[0]"), std::string::npos) << errors;
  EXPECT_NE(errors.find("goals[1].args[0]: unknown role, role instance or constant 'cup#3'"), std::string::npos) << errors;
  EXPECT_NE(errors.find("goals[2].args[1]: unknown role, role instance or constant 'milk'"), std::string::npos) << errors;
}

TEST(TaskSpec, UnknownPredicateListsTheVocabulary) {
  const std::string errors = specErrors(R"(
roles:
  - {id: cup, categories: [cup], unary: [HOLDS_LIQUID]})");
  EXPECT_NE(errors.find("roles[0].unary[0]: unknown predicate 'HOLDS_LIQUID' (vocabulary: OPEN_CAVITY"),
            std::string::npos) << errors;
}

TEST(TaskSpec, PredicateOfTheWrongArity) {
  const std::string errors = specErrors(std::string(kTwoRoles) + R"(
relations:
  - {role_a: stirrer, role_b: cup, predicate: OPEN_CAVITY})");
  EXPECT_NE(errors.find("relations[0].predicate: predicate 'OPEN_CAVITY' is unary, but a binary predicate is needed"),
            std::string::npos) << errors;
}

TEST(TaskSpec, CardinalityBelowOne) {
  const std::string errors = specErrors("roles:\n  - {id: cup, categories: [cup], cardinality: 0}");
  EXPECT_NE(errors.find("roles[0].cardinality: must be in [1, 32] (got 0)"), std::string::npos) << errors;
}

TEST(TaskSpec, DuplicateIds) {
  const std::string errors = specErrors(R"(
roles:
  - {id: cup, categories: [cup]}
  - {id: cup, categories: [mug]}
region_order: [D1, D1])");
  EXPECT_NE(errors.find("roles[1].id: duplicate role id 'cup'"), std::string::npos) << errors;
  EXPECT_NE(errors.find("region_order: duplicate region 'D1'"), std::string::npos) << errors;
}

TEST(TaskSpec, DistinctAndReuseOnTheSameRolesContradict) {
  const std::string errors = specErrors(std::string(kTwoRoles) + R"(
constraints:
  - {kind: distinct, roles: [cup]}
  - {kind: reuse, roles: [cup, stirrer]})");
  EXPECT_NE(errors.find("constraints[0]: contradicts constraints[1]: the same role instances are both distinct and reuse"),
            std::string::npos) << errors;
}

TEST(TaskSpec, DistinctAndSharingOnDisjointRolesIsNoContradiction) {
  EXPECT_EQ(specErrors(R"(
roles:
  - {id: cup, categories: [cup], cardinality: 2}
  - {id: plate_table, categories: [table]}
  - {id: remote_table, categories: [table]}
constraints:
  - {kind: distinct, roles: [cup]}
  - {kind: may_share, roles: [plate_table, remote_table]})"), "");
}

TEST(TaskSpec, PerInstancePairingNeedsMatchingCardinalities) {
  const std::string errors = specErrors(R"(
roles:
  - {id: bowl, categories: [bowl], cardinality: 2}
  - {id: spoon, categories: [spoon], cardinality: 3}
relations:
  - {role_a: spoon, role_b: bowl, predicate: INSERTABLE_IN})");
  EXPECT_NE(errors.find("relations[0].pairing: roles of cardinality 3 and 2 cannot be paired instance by instance"),
            std::string::npos) << errors;
}

TEST(TaskSpec, MisspelledFieldAndBadTypes) {
  const std::string errors = specErrors(R"(
roles:
  - {id: cup, categoires: [cup], cardinality: two})");
  EXPECT_NE(errors.find("roles[0].categoires: unknown field"), std::string::npos) << errors;
  EXPECT_NE(errors.find("roles[0].categories: required field is missing"), std::string::npos) << errors;
  EXPECT_NE(errors.find("roles[0].cardinality: expected an integer, got string"), std::string::npos) << errors;
}

TEST(TaskSpec, UnknownThresholdOverride) {
  const std::string errors = specErrors(R"(
roles:
  - id: cup
    categories: [cup]
    unary: [{predicate: OPEN_CAVITY, params: {min_volume: 0.2}}])");
  EXPECT_NE(errors.find("roles[0].unary[0].params.min_volume: unknown field (known fields: min_opening, min_inner_depth)"),
            std::string::npos) << errors;
}

TEST(TaskSpec, SyntaxErrorsNameFileAndLine) {
  try {
    parseYamlText("roles:\n  - {id: cup\n", "broken.yaml");
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("broken.yaml:"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("invalid YAML"), std::string::npos) << error.what();
  }
  EXPECT_THROW(parseJsonText("{\"roles\": [", "broken.json"), InputError);
  EXPECT_THROW(loadTaskSpec("/nonexistent/spec.yaml", configuredPredicates()), InputError);
}

TEST(RoleExpansion, InstancesCarryRelationsConstraintsAndGoals) {
  const TaskSpec spec = specFromYaml(R"(
roles:
  - {id: cup, categories: [cup], cardinality: 2}
  - {id: bowl, categories: [bowl], cardinality: 2}
  - {id: spoon, categories: [spoon], cardinality: 2}
  - {id: stirrer, categories: [stirrer]}
relations:
  - {role_a: stirrer, role_b: cup, predicate: INSERTABLE_IN, pairing: all_instances}
  - {role_a: spoon, role_b: bowl, predicate: INSERTABLE_IN, pairing: per_instance}
constants: [soup]
goals:
  - {predicate: utensil_in, args: [spoon, bowl]}
  - {predicate: contains, args: [bowl, soup]}
  - {predicate: stirred, args: [cup#1]})");
  const ExpandedTask task = expandRoles(spec);
  ASSERT_EQ(task.instances.size(), 7U);
  EXPECT_EQ(task.instances[0].id, "cup#1");
  EXPECT_EQ(task.instances[6].id, "stirrer");
  // stirrer with both cups, each spoon with its own bowl
  ASSERT_EQ(task.relations.size(), 4U);
  const int stirrer = task.findInstance("stirrer");
  EXPECT_EQ(task.relations[0].a, stirrer);
  EXPECT_EQ(task.relations[1].a, stirrer);
  EXPECT_EQ(task.relations[2].a, task.findInstance("spoon#1"));
  EXPECT_EQ(task.relations[2].b, task.findInstance("bowl#1"));
  EXPECT_EQ(task.relations[3].b, task.findInstance("bowl#2"));
  // instances of one role are distinct by default
  EXPECT_EQ(task.share[task.findInstance("cup#1")][task.findInstance("cup#2")], ShareRule::Distinct);
  ASSERT_EQ(task.goals.size(), 5U);
  EXPECT_EQ(task.goals[0].args, (std::vector<std::string>{"spoon#1", "bowl#1"}));
  EXPECT_EQ(task.goals[1].args, (std::vector<std::string>{"spoon#2", "bowl#2"}));
  EXPECT_EQ(task.goals[2].args, (std::vector<std::string>{"bowl#1", "soup"}));
  EXPECT_EQ(task.goals[3].args, (std::vector<std::string>{"bowl#2", "soup"}));
  EXPECT_EQ(task.goals[4].args, (std::vector<std::string>{"cup#1"}));
}

TEST(RoleExpansion, SharingRulesAndSetConstraints) {
  const TaskSpec spec = specFromYaml(R"(
roles:
  - {id: table, categories: [table]}
  - {id: side_table, categories: [table], cardinality: 2}
  - {id: plate, categories: [plate], cardinality: 2}
  - {id: remote, categories: [remote]}
  - {id: stirrer, categories: [stirrer], cardinality: 2}
constraints:
  - {kind: may_share, roles: [table, side_table]}
  - {kind: reuse, roles: [stirrer]}
  - {kind: set_level, roles: [side_table, plate], predicate: FITS_SET_ON}
  - {kind: set_level, roles: [table, remote, plate], predicate: FITS_SET_ON})");
  const ExpandedTask task = expandRoles(spec);
  const int table = task.findInstance("table"), side1 = task.findInstance("side_table#1");
  EXPECT_EQ(task.share[table][side1], ShareRule::MayShare);
  EXPECT_EQ(task.share[side1][task.findInstance("side_table#2")], ShareRule::MayShare);
  EXPECT_EQ(task.share[task.findInstance("stirrer#1")][task.findInstance("stirrer#2")], ShareRule::MustShare);
  EXPECT_EQ(task.share[table][task.findInstance("remote")], ShareRule::Distinct);
  // two side tables: one set each; one shared table: one set with every item instance
  ASSERT_EQ(task.set_constraints.size(), 3U);
  EXPECT_EQ(task.set_constraints[0].instances, (std::vector<int>{side1, task.findInstance("plate#1")}));
  EXPECT_EQ(task.set_constraints[2].instances.size(), 4U);
}

}  // namespace
}  // namespace grab_tamp::test
