// grab_tamp_build_problem: BuildSymbolicProblem on files. Takes the grounding
// that grab_tamp_ground printed and writes the PDDL problem for the domain of
// the binding, ready for grab_tamp_plan. Exit codes: 0 written, 2 bad input.
#include <fstream>
#include <iostream>
#include <string>

#include "grab_tamp/core/predicates.h"
#include "grab_tamp/planning/problem_builder.h"

namespace {

using namespace grab_tamp;

const char* kUsage =
    "usage: grab_tamp_build_problem --binding DOMAIN.yaml --spec SPEC --graph GRAPH --grounding GROUNDING.json\n"
    "                               [--name NAME] [--output PROBLEM.pddl] [--predicates predicates.yaml]\n"
    "GROUNDING.json is the output of grab_tamp_ground (its \"grounding\" map is phi*).\n";

struct Options {
  std::string binding, spec, graph, grounding, output;
  std::string name = "grounded-task";
  std::string predicates = std::string(GRAB_TAMP_CONFIG_DIR) + "/predicates.yaml";
};

bool parseArguments(int argc, char** argv, Options& options, std::string& error) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    std::string* target = arg == "--binding"      ? &options.binding
                          : arg == "--spec"       ? &options.spec
                          : arg == "--graph"      ? &options.graph
                          : arg == "--grounding"  ? &options.grounding
                          : arg == "--name"       ? &options.name
                          : arg == "--output"     ? &options.output
                          : arg == "--predicates" ? &options.predicates
                                                  : nullptr;
    if (!target || i + 1 >= argc) {
      error = target ? arg + " needs a value" : "unknown argument '" + arg + "'";
      return false;
    }
    *target = argv[++i];
  }
  if (options.binding.empty() || options.spec.empty() || options.graph.empty() || options.grounding.empty())
    error = "--binding, --spec, --graph and --grounding are required";
  return error.empty();
}

planning::Grounding readGrounding(const std::string& path) {
  const core::Json document = core::loadDocument(path);
  const core::Json* map = document.is_object() && document.contains("grounding") ? &document.at("grounding") : nullptr;
  if (!map || !map->is_object())
    throw core::InputError({path + ": grounding: expected a map from role instance to object (is the task sufficient?)"});
  planning::Grounding grounding;
  for (auto it = map->begin(); it != map->end(); ++it) {
    if (!it.value().is_string()) throw core::InputError({path + ": grounding." + it.key() + ": must be an object id"});
    grounding.emplace_back(it.key(), it.value().get<std::string>());
  }
  return grounding;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  std::string error;
  if (!parseArguments(argc, argv, options, error)) {
    std::cerr << "grab_tamp_build_problem: " << error << "\n" << kUsage;
    return 2;
  }
  try {
    const auto binding = planning::DomainBinding::load(options.binding);
    const auto domain = planning::loadDomain(binding.domain_path);
    const auto spec = core::loadTaskSpec(options.spec, core::PredicateRegistry::load(options.predicates));
    const auto problem = planning::buildSymbolicProblem(domain, binding, core::loadObservedGraph(options.graph), spec,
                                                        readGrounding(options.grounding), options.name);
    if (options.output.empty()) {
      std::cout << problem.text;
      return 0;
    }
    std::ofstream out(options.output);
    out << problem.text;
    if (!out) throw core::InputError({options.output + ": cannot write the file"});
    std::cerr << "wrote " << options.output << " for domain " << domain.name << " (" << binding.domain_path << ")\n";
    return 0;
  } catch (const core::InputError& input_error) {
    std::cerr << "grab_tamp_build_problem: bad input:\n" << input_error.what() << std::endl;
    return 2;
  }
}
