#pragma once
// The symbolic planner of Algorithm 1 (lines 10-14): ground, search, validate
// the plan, or explain why there is none. The CLI and the planner node call it.
#include <optional>
#include <string>
#include <vector>

#include "grab_tamp/core/document.h"
#include "grab_tamp/planning/pddl.h"
#include "grab_tamp/planning/plan.h"
#include "grab_tamp/planning/planning_failure.h"
#include "grab_tamp/planning/search.h"

namespace grab_tamp::planning {

struct PlannerSettings {
  SearchAlgorithm algorithm = SearchAlgorithm::AStar;
  std::string heuristic = "lmcut";
  PruningSettings pruning;
  SearchLimits limits;

  // Reads config/planner.yaml.
  static PlannerSettings fromDocument(const core::Json& document, const std::string& source);
  static PlannerSettings load(const std::string& path);
  // "" when usable, else why not (an unknown heuristic, A* with an inadmissible one).
  std::string problem() const;
};

struct PlanOutcome {
  SearchStatus status = SearchStatus::Unsolvable;
  std::vector<PlanStep> plan;  // validated
  SearchStatistics stats;
  double ground_seconds = 0.0;
  size_t facts = 0;
  size_t operators = 0;
  std::optional<PlanningFailureReason> reason;  // when there is no plan
};

// Throws std::invalid_argument for unusable settings, and std::logic_error if
// a found plan fails validation (a planner defect, never a user error).
// `excluded` are ground actions the plan must not use: ones that failed in
// the world, when the coordinator plans again.
PlanOutcome solve(const Domain& domain, const Problem& problem, const PlannerSettings& settings,
                  const std::vector<PlanStep>& excluded = {});

}  // namespace grab_tamp::planning
