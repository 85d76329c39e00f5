#pragma once
// Shared by the planning tests: the test domains on disk and small helpers.
#include <string>

#include "core/test_support.h"
#include "grab_tamp/planning/planner.h"

namespace grab_tamp::test {

using namespace grab_tamp::planning;

inline std::string pddlPath(const std::string& name) { return std::string(GRAB_TAMP_TEST_PDDL_DIR) + "/" + name + ".pddl"; }

inline PlannerSettings settingsFor(SearchAlgorithm algorithm, const std::string& heuristic,
                                   Pruning pruning = Pruning::StubbornSets) {
  PlannerSettings settings;
  settings.algorithm = algorithm;
  settings.heuristic = heuristic;
  settings.pruning.method = pruning;
  settings.limits.time_limit = 60.0;
  return settings;
}

}  // namespace grab_tamp::test
