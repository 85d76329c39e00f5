#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "cli_runner.h"
#include "grab_tamp/core/text.h"
#include "test_support.h"

namespace grab_tamp::test {
namespace {

std::string graphErrors(const std::string& json) {
  try {
    graphFromJson(parseJsonText(json, "g.json"), "g.json");
    return "";
  } catch (const InputError& error) {
    return error.what();
  }
}

TEST(ObservedGraph, JsonRoundTripKeepsEvidenceAndRegions) {
  const ObservedGraph graph = loadObservedGraph(std::string(GRAB_TAMP_CONFIG_DIR) + "/examples/kitchen_after_d1.json");
  EXPECT_EQ(graph.objects().size(), 10U);
  EXPECT_EQ(graph.uninspectedRegions(), (std::vector<std::string>{"D2", "C1", "C2", "B1"}));
  EXPECT_EQ(graph.findRegion("D1")->contains.size(), 3U);
  const ObservedGraph again = graphFromJson(graphToJson(graph), "again");
  EXPECT_EQ(graphToJson(again), graphToJson(graph));
  EXPECT_DOUBLE_EQ(again.findObject("bowl_wide")->cavity.opening->value, 0.18);
  EXPECT_DOUBLE_EQ(again.findObject("bowl_wide")->cavity.opening->stddev, 0.002);
}

TEST(ObservedGraph, UpdatesKeepObjectsAndFuseRepeatedEvidence) {
  ObservedGraph graph;
  ObjectEvidence first = Evidence("cup_1", "cup", 0.6).region("counter");
  first.cavity.opening = Quantity{0.080, 0.004};
  graph.update({first});
  ObjectEvidence second = Evidence("cup_1", "mug", 0.9).region("counter");
  second.cavity.opening = Quantity{0.084, 0.004};
  second.views = {"left"};
  graph.update({second, Evidence("bowl_1", "bowl").region("D1")});
  ASSERT_EQ(graph.objects().size(), 2U);
  const ObjectEvidence& cup = *graph.findObject("cup_1");
  EXPECT_EQ(cup.label, "mug");  // the more confident detection names it
  EXPECT_NEAR(cup.cavity.opening->value, 0.082, 1e-12);
  EXPECT_NEAR(cup.cavity.opening->stddev, 0.004 / std::sqrt(2.0), 1e-12);
  EXPECT_EQ(graph.findRegion("D1")->contains, (std::vector<std::string>{"bowl_1"}));
  EXPECT_EQ(graph.step(), 2);
  graph.markInspected("D1");
  EXPECT_TRUE(graph.findRegion("D1")->inspected);
}

ObjectEvidence tableSeen(double x, double length, double width, double stddev, double area) {
  ObjectEvidence table = Evidence("table_1", "coffee table").region("floor");
  table.position = {x, 0.0, 0.27};
  table.extents = {Quantity{length, stddev}, Quantity{width, stddev}, Quantity{0.45, 0.002}};
  table.support.area = Quantity{area, 0.002};
  table.support.free_area = Quantity{area, 0.002};
  return table;
}

TEST(ObservedGraph, AViewThatSeesPartOfAnObjectNeitherMovesNorShrinksIt) {
  ObservedGraph graph;
  graph.update({tableSeen(2.00, 1.00, 0.60, 0.002, 0.58)});
  // Half of it hidden behind a seat: a shorter box, its centre at the part seen, a smaller top.
  graph.update({tableSeen(2.20, 0.55, 0.60, 0.002, 0.30)});
  const ObjectEvidence& table = *graph.findObject("table_1");
  EXPECT_DOUBLE_EQ(table.position[0], 2.00);
  EXPECT_DOUBLE_EQ(table.extents.length->value, 1.00);
  EXPECT_NEAR(table.extents.width->value, 0.60, 1e-12);
  EXPECT_DOUBLE_EQ(table.support.area->value, 0.58);
  EXPECT_DOUBLE_EQ(table.support.free_area->value, 0.58);
  // Seen whole where it had been seen in part, the whole view stands.
  graph.update({tableSeen(1.80, 1.40, 0.60, 0.002, 0.80)});
  EXPECT_DOUBLE_EQ(table.position[0], 1.80);
  EXPECT_DOUBLE_EQ(table.extents.length->value, 1.40);
  EXPECT_DOUBLE_EQ(table.support.area->value, 0.80);
}

TEST(ObservedGraph, ViewsThatAgreePlaceTheObjectByTheirPrecision) {
  ObservedGraph graph;
  graph.update({tableSeen(2.00, 1.00, 0.60, 0.002, 0.58)});
  // A bounded view: its hidden end leaves its length, and so its centre, uncertain.
  graph.update({tableSeen(2.10, 0.90, 0.60, 0.06, 0.58)});
  const ObjectEvidence& table = *graph.findObject("table_1");
  const double precise = 1 / (0.002 * 0.002 * 2), bounded = 1 / (0.06 * 0.06 * 2);
  EXPECT_NEAR(table.position[0], (precise * 2.00 + bounded * 2.10) / (precise + bounded), 1e-9);
  EXPECT_LT(table.position[0], 2.001);
}

// Recognition now and then reads another drive type than there is: one
// such reading neither replaces those before it nor, against one other, decides.
TEST(ObservedGraph, ATipTypeReadOnceOtherwiseIsOutvotedAndATieLeavesItUnknown) {
  ObservedGraph graph;
  graph.update({Evidence("driver_1", "screwdriver").tip("phillips", 0.006)});
  graph.update({Evidence("driver_1", "screwdriver").tip("flat", 0.006)});
  const ObjectEvidence& driver = *graph.findObject("driver_1");
  EXPECT_EQ(driver.tip.type, "") << "one phillips, one flat";
  graph.update({Evidence("driver_1", "screwdriver").tip("phillips", 0.006)});
  EXPECT_EQ(driver.tip.type, "phillips");
  graph.update({Evidence("driver_1", "screwdriver").tip("flat", 0.006)});
  EXPECT_EQ(driver.tip.type, "") << "two of each";
  ObjectEvidence unread = Evidence("driver_1", "screwdriver");
  graph.update({unread});
  EXPECT_EQ(driver.tip.type, "") << "a view that reads no type adds no reading";
  Tip seen_thrice;
  addTipReadings(seen_thrice, {{"flat", 1}, {"phillips", 2}});
  graph.update({Evidence("driver_1", "screwdriver").tip(seen_thrice)});
  EXPECT_EQ(driver.tip.type, "phillips") << "3 flat, 4 phillips";
  EXPECT_EQ(driver.tip.readings, (std::map<std::string, int>{{"flat", 3}, {"phillips", 4}}));
}

TEST(ObservedGraph, TipReadingsTravelInJsonAndMustAgreeWithTheType) {
  const ObservedGraph graph = loadObservedGraph(std::string(GRAB_TAMP_CONFIG_DIR) + "/examples/workshop_after_cabinet.json");
  EXPECT_EQ(graph.findObject("screw_phillips_4")->tip.readings, (std::map<std::string, int>{{"phillips", 2}}));
  EXPECT_EQ(graphToJson(graphFromJson(graphToJson(graph), "again")), graphToJson(graph));
  const std::string errors = graphErrors(R"({"objects": [
    {"id": "a", "label": "screw", "tip": {"type": "flat", "readings": {"phillips": 2, "flat": 1}}},
    {"id": "b", "label": "screw", "tip": {"type": "flat", "readings": {"flat": 0}}},
    {"id": "c", "label": "screw", "tip": {"type": "flat", "readings": ["flat"]}}]})");
  for (const char* expected : {"objects[0].tip.type: 'flat' is not the type its readings settle on ('phillips')",
                               "objects[1].tip.readings.flat: must be a positive count of readings",
                               "objects[2].tip.readings: expected a map from tip type to how often it was read"})
    EXPECT_NE(errors.find(expected), std::string::npos) << expected << "\n" << errors;
}

TEST(ObservedGraph, AThinEndTravelsInJsonAsThreeCoordinates) {
  const ObservedGraph graph = graphFromJson(parseJsonText(R"({"objects": [
    {"id": "screw_1", "label": "screw", "thin_end": [-0.012, 0.009, -0.002]}]})", "g.json"), "g.json");
  const auto& thin_end = graph.findObject("screw_1")->thin_end;
  ASSERT_TRUE(thin_end);
  EXPECT_DOUBLE_EQ((*thin_end)[0], -0.012);
  EXPECT_DOUBLE_EQ((*thin_end)[2], -0.002);
  EXPECT_EQ(graphToJson(graphFromJson(graphToJson(graph), "again")), graphToJson(graph));
  EXPECT_NE(graphErrors(R"({"objects": [{"id": "a", "label": "screw", "thin_end": [0.01, "up", 0]}]})")
                .find("objects[0].thin_end: expected [x, y, z] in metres from the centre"),
            std::string::npos);
}

TEST(ObservedGraph, PlacedMeansInARegionTheFixtureARegionIsNamedAfterOrOnAnObject) {
  ObservedGraph graph;
  graph.addRegion({"workbench", "surface", true, {}, true});
  graph.update({Evidence("cup_1", "cup"), Evidence("workbench", "workbench").region(""), Evidence("tray_1", "tray").region(""),
                Evidence("spoon_1", "spoon").region("")});
  graph.addRelation({kStandsOnRelation, "spoon_1", "tray_1"});
  EXPECT_TRUE(graph.isPlaced(*graph.findObject("cup_1")));
  EXPECT_TRUE(graph.isPlaced(*graph.findObject("workbench")));
  EXPECT_TRUE(graph.isPlaced(*graph.findObject("spoon_1")));
  EXPECT_FALSE(graph.isPlaced(*graph.findObject("tray_1")));
}

TEST(ObservedGraph, BadGraphsNameTheField) {
  EXPECT_NE(graphErrors(R"({"objects": [{"id": "a", "label": "cup", "score": 1.5}]})").find("objects[0].score: must lie in [0, 1]"),
            std::string::npos);
  EXPECT_NE(graphErrors(R"({"objects": [{"id": "a", "label": "cup"}, {"id": "a", "label": "cup"}]})")
                .find("objects[1].id: duplicate object id 'a'"),
            std::string::npos);
  EXPECT_NE(graphErrors(R"({"objects": [{"id": "a", "label": "cup", "region": "D9"}]})")
                .find("objects[0].region: unknown region 'D9'"),
            std::string::npos);
  EXPECT_NE(graphErrors(R"({"objects": [{"id": "a", "label": "cup", "cavity": {"opening": {"stddev": 1}}}]})")
                .find("objects[0].cavity.opening.value: required field is missing"),
            std::string::npos);
  EXPECT_NE(graphErrors(R"({"objects": [{"id": "a", "label": "cup", "position": [1, 2]}]})")
                .find("objects[0].position: expected [x, y, z] in metres"),
            std::string::npos);
  EXPECT_NE(graphErrors(R"([1, 2])").find("g.json: expected an object, got array"), std::string::npos);
  EXPECT_NE(graphErrors(R"({"regions": []})").find("g.json: objects: required field is missing"), std::string::npos);
}

TEST(ObservedGraph, AGraphOrAFilePastItsCapIsRefusedNamingTheCap) {
  Json many = Json::array();
  for (int i = 0; i < 1001; ++i) many.push_back({{"id", "o" + std::to_string(i)}, {"label", "cup"}});
  EXPECT_NE(graphErrors(Json{{"objects", many}}.dump()).find("g.json: objects: 1001 objects, more than the 1000 a graph may hold"),
            std::string::npos);
  const std::string path = ::testing::TempDir() + "/huge_graph.json";
  std::ofstream(path) << std::string((16 << 20) + 1, ' ');
  try {
    loadObservedGraph(path);
    ADD_FAILURE() << "a 16 MiB file was read";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find(path + ": 16777217 bytes, more than the 16777216 an input file may hold"),
              std::string::npos)
        << error.what();
  }
  std::remove(path.c_str());
}

TEST(TaskSpecSchema, SchemaAgreesWithTheParser) {
  const Json schema = loadDocument(std::string(GRAB_TAMP_CONFIG_DIR) + "/task_spec.schema.json");
  const Json& definitions = schema.at("$defs");
  std::vector<std::string> predicates;
  for (const auto& name : definitions.at("predicate").at("enum")) predicates.push_back(name.get<std::string>());
  EXPECT_EQ(predicates, configuredPredicates().names());
  const std::vector<std::string> kinds = definitions.at("constraint").at("properties").at("kind").at("enum");
  EXPECT_EQ(kinds, (std::vector<std::string>{"distinct", "may_share", "reuse", "set_level"}));
  const std::vector<std::string> pairings = definitions.at("relation").at("properties").at("pairing").at("enum");
  EXPECT_EQ(pairings, (std::vector<std::string>{"per_instance", "all_instances"}));
  // Every top-level property of the schema is one the parser reads, and the reverse.
  std::vector<std::string> properties;
  for (const auto& item : schema.at("properties").items()) properties.push_back(item.key());
  std::vector<std::string> written;
  const Json empty_spec = taskSpecToJson(TaskSpec{});
  for (const auto& item : empty_spec.items()) written.push_back(item.key());
  std::sort(properties.begin(), properties.end());
  std::sort(written.begin(), written.end());
  EXPECT_EQ(properties, written);
}

CliRun runGroundCli(const std::string& arguments) { return runCli(GRAB_TAMP_GROUND_CLI, arguments); }

std::string kitchenArguments(const std::string& graph_file) {
  const std::string config = GRAB_TAMP_CONFIG_DIR;
  return "--spec " + config + "/specs/kitchen.yaml --graph " + config + "/examples/" + graph_file;
}

TEST(GroundCli, KitchenExampleIsSufficientAndPrintsOneJsonObject) {
  const CliRun run = runGroundCli(kitchenArguments("kitchen_after_d1.json"));
  ASSERT_EQ(run.exit_code, 0) << run.all();
  const Json result = Json::parse(run.out);
  EXPECT_TRUE(result.at("sufficient").get<bool>());
  EXPECT_EQ(result.at("grounding").at("stirrer"), "stirrer_1");
  EXPECT_EQ(result.at("grounding").at("eating_utensil#2"), "spoon_serving");
  EXPECT_GT(result.at("checks").at("binary").get<int>(), 0);
}

TEST(GroundCli, InitialKitchenViewIsInsufficientWithAReason) {
  const CliRun run = runGroundCli(kitchenArguments("kitchen_initial.json") + " --level unary");
  ASSERT_EQ(run.exit_code, 1) << run.all();
  const Json result = Json::parse(run.out);
  EXPECT_FALSE(result.at("sufficient").get<bool>());
  EXPECT_EQ(result.at("level"), "unary");
  const std::vector<std::string> unresolved = result.at("reason").at("unresolved_roles");
  EXPECT_EQ(unresolved, (std::vector<std::string>{"stirrer", "eating_utensil"}));
}

TEST(GroundCli, BadInputExitsWithTwoAndAClearMessage) {
  const std::string broken = ::testing::TempDir() + "broken_spec.yaml";
  std::ofstream(broken) << "roles:\n  - {id: cup, categories: [cup], cardinality: 0}\n";
  const std::string graph = std::string(GRAB_TAMP_CONFIG_DIR) + "/examples/kitchen_initial.json";
  CliRun run = runGroundCli("--spec " + broken + " --graph " + graph);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.all().find(broken + ": roles[0].cardinality: must be in [1, 32] (got 0)"), std::string::npos) << run.all();
  run = runGroundCli("--spec " + broken + " --graph g.json --level fuzzy");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.all().find("unknown level 'fuzzy'"), std::string::npos) << run.all();
  run = runGroundCli("--graph g.json");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.all().find("--spec and --graph are required"), std::string::npos) << run.all();
}

// Hostile input: each file is refused with exit 2 and a message naming it
// and its problem, never a crash or a run without end.
struct HostileInput {
  std::string name, text, expected;
};

std::string aliasBomb() {
  std::string text = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int level = 1; level <= 7; ++level) {
    const std::string below = "*a" + std::to_string(level - 1);
    text += "a" + std::to_string(level) + ": &a" + std::to_string(level) + " [";
    for (int i = 0; i < 10; ++i) text += (i ? ", " : "") + below;
    text += "]\n";
  }
  return text + "roles: *a7\n";
}

TEST(GroundCli, HostileSpecsAndGraphsAreRefusedByName) {
  const std::string spec_with = "{id: cup, categories: [cup]";
  const std::vector<HostileInput> specs = {
      {"not_utf8.yaml", "roles: [{id: r\xff, categories: [cup]}]\n", "not_utf8.yaml:1:15: not UTF-8 text (byte 0xFF)"},
      {"nested.yaml", "roles: " + std::string(100, '[') + std::string(100, ']') + "\n", "nested more than 64 levels deep"},
      {"bomb.yaml", aliasBomb(), "expands to more than 100000 nodes"},
      {"nan.yaml", "roles: [" + spec_with + ", unary: [{predicate: OPEN_CAVITY, params: {min_opening: nan}}]}]\n",
       "nan.yaml:1:93: 'nan' is not a finite number"},
      {"huge.yaml", "roles: [" + spec_with + ", unary: [{predicate: OPEN_CAVITY, params: {min_opening: 1e400}}]}]\n",
       "the number 1e400 is out of range of a double"},
      {"id.yaml", "roles: [{id: my cup, categories: [cup]}]\n", "roles[0].id: must be a letter then letters, digits or '_'"},
      {"many.yaml", "roles: [" + spec_with + ", cardinality: 4294967297}]\n", "roles[0].cardinality: must be in [1, 32] (got 4294967297)"},
  };
  const std::string graph = std::string(GRAB_TAMP_CONFIG_DIR) + "/examples/kitchen_initial.json";
  for (const auto& input : specs) {
    const std::string path = ::testing::TempDir() + input.name;
    std::ofstream(path) << input.text;
    const CliRun run = runGroundCli("--spec " + path + " --graph " + graph);
    EXPECT_EQ(run.exit_code, 2) << input.name << ": " << run.all();
    EXPECT_NE(run.all().find(input.expected), std::string::npos) << input.name << ": " << run.all();
  }
  const std::string overflow = ::testing::TempDir() + "overflow.json";
  std::ofstream(overflow) << R"({"objects": [], "x": 1e400})";
  const CliRun run = runGroundCli("--spec " + std::string(GRAB_TAMP_CONFIG_DIR) + "/specs/kitchen.yaml --graph " + overflow);
  EXPECT_EQ(run.exit_code, 2) << run.all();
  EXPECT_NE(run.all().find(overflow + ": invalid JSON: "), std::string::npos) << run.all();
  EXPECT_NE(run.all().find("number overflow"), std::string::npos) << run.all();
}

// Each field of a graph file that cannot be true is named, all in one message.
TEST(ObservedGraph, AGraphWithImpossibleFieldsIsRefusedFieldByField) {
  const std::string errors = graphErrors(R"({
    "step": "one",
    "regions": [{"id": "D1", "kind": "drawer", "contains": ["cup_1", "ghost"]}, {"id": "D1", "kind": "drawer"}],
    "objects": [{"id": "cup_1", "label": "cup", "region": "D1", "extents": {"length": {"value": -0.08, "stddev": 0.001}},
                 "grasp_width": -0.01}],
    "relations": [{"predicate": "floats_on", "subject": "cup_1", "object": "nobody"}]})");
  for (const char* expected : {"g.json: step: expected an integer, got string", "regions[1].id: duplicate region id 'D1'",
                               "regions[0].contains[1]: unknown object 'ghost' (not in objects)",
                               "objects[0].extents.length: a size must be >= 0 (got -0.080000)",
                               "objects[0].grasp_width: a size must be >= 0",
                               "relations[0].predicate: unknown relation 'floats_on' (known: on)",
                               "relations[0].object: unknown object 'nobody' (not in objects)"})
    EXPECT_NE(errors.find(expected), std::string::npos) << expected << "\n" << errors;
}

TEST(Text, MalformedUtf8IsFoundAtItsFirstBadByte) {
  EXPECT_EQ(malformedUtf8At("plain ascii"), std::nullopt);
  EXPECT_EQ(malformedUtf8At("caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x8d\xb5"), std::nullopt);  // é € 🍵
  EXPECT_EQ(malformedUtf8At("r\xff"), 1U);
  EXPECT_EQ(malformedUtf8At("ab\xc3"), 3U);                 // a sequence cut short
  EXPECT_EQ(malformedUtf8At("\xc0\xaf"), 0U);              // an overlong '/'
  EXPECT_EQ(malformedUtf8At("\xed\xa0\x80"), 1U);         // a surrogate
  EXPECT_EQ(malformedUtf8At("\xf4\x90\x80\x80"), 1U);     // past U+10FFFF
  EXPECT_EQ(malformedUtf8At("\xe2\x82x"), 2U);
}

}  // namespace
}  // namespace grab_tamp::test
