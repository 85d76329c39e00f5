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

struct GroundingSearch {
  std::vector<std::vector<int>> solutions;  // object index per role instance (-1 outside the searched subset)
  uint64_t count = 0;                       // solutions found (all of them when `complete`)
  bool complete = true;                     // false when the solution limit stopped the search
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
// constraints touching other instances are ignored). `limit` bounds the
// solutions stored (All) or counted (Count); 0 means no bound.
GroundingSearch groundRoles(const GroundingProblem& problem, SearchMode mode, uint64_t limit = 0,
                            const std::vector<int>* subset = nullptr);

// Whether a complete assignment satisfies every constraint, evaluated from
// the verification tables and the predicates (used to check results).
bool satisfiesAll(const GroundingProblem& problem, const std::vector<int>& objects);

}  // namespace grab_tamp::core
