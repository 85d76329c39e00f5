// grab_tamp_plan: solves a PDDL problem and prints the plan in IPC format,
// then "; cost = N (unit cost)"; statistics go to stderr. With --validate it
// checks a given plan instead.
// Exit codes: 0 solved (or valid), 1 proven unsolvable (or invalid),
// 2 bad input, 3 a limit was reached.
#include <cmath>
#include <iostream>
#include <sstream>
#include <string>

#include "grab_tamp/planning/planner.h"

namespace {

using namespace grab_tamp::planning;

constexpr int kSolved = 0;
constexpr int kUnsolvable = 1;
constexpr int kBadInput = 2;
constexpr int kLimitReached = 3;

const char* kUsage =
    "usage: grab_tamp_plan DOMAIN PROBLEM [--search astar|gbfs] [--heuristic blind|hmax|lmcut|ff]\n"
    "                      [--pruning stubborn_sets|none] [--time-limit S] [--max-expansions N]\n"
    "                      [--settings planner.yaml]\n"
    "       grab_tamp_plan DOMAIN PROBLEM --validate PLAN\n"
    "Defaults come from the settings file; with --search gbfs the default heuristic is ff.\n";

struct Options {
  std::string domain, problem, validate;
  std::string settings = std::string(GRAB_TAMP_CONFIG_DIR) + "/planner.yaml";
  std::string search, heuristic, pruning, time_limit, max_expansions;
};

bool parseArguments(int argc, char** argv, Options& options, std::string& error) {
  std::vector<std::string> positional;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    std::string* target = arg == "--search"           ? &options.search
                          : arg == "--heuristic"      ? &options.heuristic
                          : arg == "--pruning"        ? &options.pruning
                          : arg == "--time-limit"     ? &options.time_limit
                          : arg == "--max-expansions" ? &options.max_expansions
                          : arg == "--settings"       ? &options.settings
                          : arg == "--validate"       ? &options.validate
                                                      : nullptr;
    if (!target) {
      if (arg.rfind("--", 0) == 0) {
        error = "unknown option '" + arg + "'";
        return false;
      }
      positional.push_back(arg);
      continue;
    }
    if (i + 1 >= argc) {
      error = arg + " needs a value";
      return false;
    }
    *target = argv[++i];
  }
  if (positional.size() != 2) {
    error = "expected DOMAIN and PROBLEM";
    return false;
  }
  options.domain = positional[0];
  options.problem = positional[1];
  return true;
}

double parseNonNegative(const std::string& text, const char* option) {
  size_t used = 0;
  double value = -1;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
  }
  if (used != text.size() || !std::isfinite(value) || value < 0)
    throw std::invalid_argument(std::string(option) + ": expected a finite number >= 0, got '" + text + "'");
  return value;
}

PlannerSettings settingsFrom(const Options& options) {
  PlannerSettings settings = PlannerSettings::load(options.settings);
  if (!options.search.empty()) {
    const auto algorithm = parseSearchAlgorithm(options.search);
    if (!algorithm) throw std::invalid_argument("--search: unknown search '" + options.search + "' (expected astar or gbfs)");
    settings.algorithm = *algorithm;
    if (options.heuristic.empty()) settings.heuristic = *algorithm == SearchAlgorithm::AStar ? "lmcut" : "ff";
  }
  if (!options.heuristic.empty()) settings.heuristic = options.heuristic;
  if (!options.pruning.empty()) {
    const auto pruning = parsePruning(options.pruning);
    if (!pruning) throw std::invalid_argument("--pruning: unknown pruning '" + options.pruning + "' (expected stubborn_sets or none)");
    settings.pruning.method = *pruning;
  }
  if (!options.time_limit.empty()) settings.limits.time_limit = parseNonNegative(options.time_limit, "--time-limit");
  if (!options.max_expansions.empty())
    settings.limits.max_expansions = static_cast<uint64_t>(parseNonNegative(options.max_expansions, "--max-expansions"));
  if (const std::string problem = settings.problem(); !problem.empty()) throw std::invalid_argument("--heuristic: " + problem);
  return settings;
}

void printStatistics(const PlanOutcome& outcome, const PlannerSettings& settings) {
  const auto& stats = outcome.stats;
  std::cerr << "search: " << toString(settings.algorithm) << " + " << settings.heuristic << ", pruning "
            << toString(settings.pruning.method) << ", " << toString(outcome.status) << "\n"
            << "task: " << outcome.facts << " facts, " << outcome.operators << " operators, grounded in "
            << outcome.ground_seconds * 1e3 << " ms\n"
            << "expanded " << stats.expanded << ", generated " << stats.generated << ", evaluated " << stats.evaluated
            << ", reopened " << stats.reopened << ", dead ends " << stats.dead_ends << ", pruned " << stats.pruned
            << ", initial h " << stats.initial_h << "\n"
            << "search time " << stats.seconds * 1e3 << " ms";
  if (stats.seconds > 0) std::cerr << " (" << static_cast<uint64_t>(stats.expanded / stats.seconds) << " expansions/s)";
  std::cerr << "\n";
}

std::string commented(const std::string& text) {
  std::istringstream lines(text);
  std::string line, out;
  while (std::getline(lines, line)) out += "; " + line + "\n";
  return out;
}

int validate(const Domain& domain, const Problem& problem, const std::string& plan_path) {
  const std::string text = grab_tamp::core::readTextFile(plan_path);
  const PlanValidation validation = validatePlan(domain, problem, parsePlan(text, plan_path));
  std::cout << (validation.valid ? "valid plan\n" : "invalid plan: " + validation.message + "\n");
  return validation.valid ? kSolved : kUnsolvable;
}

int plan(const Domain& domain, const Problem& problem, const PlannerSettings& settings) {
  const PlanOutcome outcome = solve(domain, problem, settings);
  printStatistics(outcome, settings);
  if (outcome.status == SearchStatus::Solved) {
    std::cout << formatPlan(outcome.plan);
    return kSolved;
  }
  std::cout << commented(outcome.reason->text);
  return outcome.status == SearchStatus::Unsolvable ? kUnsolvable : kLimitReached;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  std::string error;
  if (!parseArguments(argc, argv, options, error)) {
    std::cerr << "grab_tamp_plan: " << error << "\n" << kUsage;
    return kBadInput;
  }
  try {
    const PlannerSettings settings = settingsFrom(options);
    const Domain domain = loadDomain(options.domain);
    const Problem problem = loadProblem(options.problem, domain);
    return options.validate.empty() ? plan(domain, problem, settings) : validate(domain, problem, options.validate);
  } catch (const grab_tamp::core::InputError& input_error) {
    std::cerr << "grab_tamp_plan: bad input:\n" << input_error.what() << std::endl;
  } catch (const std::invalid_argument& invalid) {
    std::cerr << "grab_tamp_plan: " << invalid.what() << "\n" << kUsage;
  }
  return kBadInput;
}
