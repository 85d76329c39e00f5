// grab_tamp_ground: one grounding round on a task spec and an observed graph.
// Prints one JSON object (sufficient, grounding, candidates, checks, reason).
// Exit codes: 0 sufficient, 1 not sufficient, 2 bad input.
#include <cstring>
#include <iostream>
#include <string>

#include "grab_tamp/core/grounding_pipeline.h"

namespace {

constexpr int kSufficient = 0;
constexpr int kNotSufficient = 1;
constexpr int kBadInput = 2;

struct Options {
  std::string spec, graph;
  std::string predicates = std::string(GRAB_TAMP_CONFIG_DIR) + "/predicates.yaml";
  std::string settings = std::string(GRAB_TAMP_CONFIG_DIR) + "/grounding.yaml";
  std::string level = "binary";
  bool all = false;
};

const char* kUsage =
    "usage: grab_tamp_ground --spec SPEC --graph GRAPH [--level semantic|unary|binary] [--all]\n"
    "                        [--predicates predicates.yaml] [--settings grounding.yaml]\n";

bool parseArguments(int argc, char** argv, Options& options, std::string& error) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--all") {
      options.all = true;
      continue;
    }
    std::string* target = arg == "--spec"         ? &options.spec
                          : arg == "--graph"      ? &options.graph
                          : arg == "--level"      ? &options.level
                          : arg == "--predicates" ? &options.predicates
                          : arg == "--settings"   ? &options.settings
                                                  : nullptr;
    if (!target) {
      error = "unknown argument '" + arg + "'";
      return false;
    }
    if (i + 1 >= argc) {
      error = arg + " needs a value";
      return false;
    }
    *target = argv[++i];
  }
  if (options.spec.empty() || options.graph.empty()) error = "--spec and --graph are required";
  return error.empty();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace grab_tamp::core;
  Options options;
  std::string error;
  if (!parseArguments(argc, argv, options, error)) {
    std::cerr << "grab_tamp_ground: " << error << "\n" << kUsage;
    return kBadInput;
  }
  const auto level = parseLevel(options.level);
  if (!level) {
    std::cerr << "grab_tamp_ground: --level: unknown level '" << options.level
              << "' (expected semantic, unary or binary)\n";
    return kBadInput;
  }
  try {
    const PredicateRegistry predicates = PredicateRegistry::load(options.predicates);
    const GroundingSettings settings = GroundingSettings::load(options.settings);
    const TaskSpec spec = loadTaskSpec(options.spec, predicates);
    const ObservedGraph graph = loadObservedGraph(options.graph);
    const GroundingOutcome outcome = groundTask(spec, graph, predicates, settings, *level, options.all);
    std::cout << outcomeToJson(spec, graph, outcome).dump(2) << std::endl;
    return outcome.sufficient ? kSufficient : kNotSufficient;
  } catch (const InputError& input_error) {
    std::cerr << "grab_tamp_ground: bad input:\n" << input_error.what() << std::endl;
    return kBadInput;
  }
}
