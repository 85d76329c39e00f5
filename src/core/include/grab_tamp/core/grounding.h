#pragma once
// GroundRoles (Algorithm 1, line 6): a complete backtracking search for joint
// object-to-role-instance assignments, with minimum-remaining-values ordering
// and forward checking over relations, sharing rules and set-level constraints.
#include <cstdint>
#include <vector>

#include "grab_tamp/core/role_instances.h"
#include "grab_tamp/core/verification.h"

namespace grab_tamp::core {

enum class SearchMode { First, All, Count };

// Bounds on one search; 0 means no bound.
struct SearchLimits {
  uint64_t solutions = 0;  // stored (All) or counted (Count)
  uint64_t nodes = 0;      // assignments tried
};

struct GroundingSearch {
  std::vector<std::vector<int>> solutions;  // object index per role instance (-1 outside the searched subset)
  uint64_t count = 0;                       // solutions found (all of them when `complete`)
  bool complete = true;                     // false when a limit stopped the search
  bool out_of_nodes = false;                // the node limit stopped it: no solution found proves nothing
  uint64_t nodes = 0;                       // assignments tried
  size_t set_checks = 0;                    // set-level predicate evaluations
};

struct GroundingProblem {
  const TaskSpec& spec;
  const ExpandedTask& task;
  const Verification& verification;
  const ObservedGraph& graph;
  const PredicateRegistry& predicates;
};

// Searches over all role instances, or only over `subset` (instance indices;
// constraints touching other instances are ignored), within `limits`.
GroundingSearch groundRoles(const GroundingProblem& problem, SearchMode mode, const SearchLimits& limits = {},
                            const std::vector<int>* subset = nullptr);

// Whether a complete assignment satisfies every constraint, evaluated from
// the verification tables and the predicates (used to check results).
bool satisfiesAll(const GroundingProblem& problem, const std::vector<int>& objects);

}  // namespace grab_tamp::core
