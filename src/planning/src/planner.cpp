#include "grab_tamp/planning/planner.h"

#include <algorithm>
#include <chrono>
#include <optional>
#include <set>
#include <stdexcept>

#include "grab_tamp/planning/grounder.h"

namespace grab_tamp::planning {

PlannerSettings PlannerSettings::fromDocument(const core::Json& document, const std::string& source) {
  core::Diagnostics diagnostics(source);
  core::FieldReader root(document, "", diagnostics);
  diagnostics.throwIfAny();
  root.rejectUnknownKeys({"search", "heuristic", "pruning", "pruning_min_ratio", "pruning_check_after", "time_limit",
                          "max_expansions"});
  PlannerSettings settings;
  const std::string search = root.requiredString("search");
  if (const auto algorithm = parseSearchAlgorithm(search)) settings.algorithm = *algorithm;
  else if (!search.empty()) diagnostics.add("search", "unknown search '" + search + "' (expected astar or gbfs)");
  settings.heuristic = root.requiredString("heuristic");
  const std::string pruning = root.requiredString("pruning");
  if (const auto parsed = parsePruning(pruning)) settings.pruning.method = *parsed;
  else if (!pruning.empty()) diagnostics.add("pruning", "unknown pruning '" + pruning + "' (expected stubborn_sets or none)");
  settings.pruning.min_ratio = root.optionalNumber("pruning_min_ratio", settings.pruning.min_ratio);
  if (settings.pruning.min_ratio < 0 || settings.pruning.min_ratio > 1)
    diagnostics.add("pruning_min_ratio", "must be in [0, 1]");
  const auto check_after = root.optionalInteger("pruning_check_after");
  if (check_after && *check_after < 1) diagnostics.add("pruning_check_after", "must be >= 1 expansions");
  if (check_after && *check_after >= 1) settings.pruning.check_after = static_cast<uint64_t>(*check_after);
  settings.limits.time_limit = root.optionalNumber("time_limit", 0.0);
  if (settings.limits.time_limit < 0) diagnostics.add("time_limit", "must be >= 0 seconds (0: no limit)");
  const auto expansions = root.optionalInteger("max_expansions");
  if (expansions && *expansions < 0) diagnostics.add("max_expansions", "must be >= 0 (0: no limit)");
  settings.limits.max_expansions = expansions && *expansions > 0 ? static_cast<uint64_t>(*expansions) : 0;
  diagnostics.throwIfAny();
  if (const std::string problem = settings.problem(); !problem.empty()) diagnostics.add("heuristic", problem);
  diagnostics.throwIfAny();
  return settings;
}

PlannerSettings PlannerSettings::load(const std::string& path) { return fromDocument(core::loadDocument(path), path); }

std::string PlannerSettings::problem() const {
  const auto& names = heuristicNames();
  if (std::find(names.begin(), names.end(), heuristic) == names.end())
    return "unknown heuristic '" + heuristic + "' (expected blind, hmax, lmcut or ff)";
  if (algorithm == SearchAlgorithm::AStar && heuristic == "ff")
    return "heuristic ff is not admissible, so A* with it would not be optimal: use blind, hmax or lmcut, or search gbfs";
  return "";
}

namespace {

void removeOperators(Task& task, const std::vector<PlanStep>& excluded) {
  std::set<std::string> names;
  for (const auto& step : excluded) names.insert(toString(step));
  task.operators.erase(std::remove_if(task.operators.begin(), task.operators.end(),
                                      [&](const Operator& op) { return names.count(op.name) > 0; }),
                       task.operators.end());
}

std::string excludedText(const std::vector<PlanStep>& excluded) {
  std::string text = "No plan avoids the actions that failed in the world:";
  for (const auto& step : excluded) text += " " + toString(step);
  return text + ".\n";
}

}  // namespace

PlanOutcome solve(const Domain& domain, const Problem& problem, const PlannerSettings& settings,
                  const std::vector<PlanStep>& excluded) {
  if (const std::string why = settings.problem(); !why.empty()) throw std::invalid_argument(why);
  PlanOutcome outcome;
  const Deadline deadline(settings.limits.time_limit);
  const auto start = std::chrono::steady_clock::now();
  std::optional<Task> grounded;
  try {
    grounded = groundTask(domain, problem, deadline);
  } catch (const DeadlinePassed& passed) {
    outcome.status = SearchStatus::LimitReached;
    outcome.reason = PlanningFailureReason{PlanningFailureKind::LimitReached, {}, {},
                                           std::string("The planner stopped at its ") + passed.what() +
                                               "; the task was not proven unsolvable.\n"};
    return outcome;
  }
  removeOperators(*grounded, excluded);
  const Task& task = *grounded;
  outcome.ground_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  outcome.facts = task.facts.size();
  outcome.operators = task.operators.size();
  auto heuristic = makeHeuristic(settings.heuristic, task);
  const SearchResult result = runSearch(task, settings.algorithm, *heuristic, settings.limits, settings.pruning, deadline);
  outcome.status = result.status;
  outcome.stats = result.stats;
  if (result.status != SearchStatus::Solved) {
    outcome.reason = planningFailureReason(domain, problem, task, result);
    if (!excluded.empty() && result.status == SearchStatus::Unsolvable) outcome.reason->text = excludedText(excluded) + outcome.reason->text;
    return outcome;
  }
  outcome.plan = planSteps(task, result.plan);
  const PlanValidation validation = validatePlan(domain, problem, outcome.plan);
  if (!validation.valid) throw std::logic_error("the planner returned an invalid plan: " + validation.message);
  return outcome;
}

}  // namespace grab_tamp::planning
