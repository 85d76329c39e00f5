#pragma once
// GroundingFailureReason (Delta, Algorithm 1 line 19), written for a person:
// roles without a semantic candidate (the object may still be hidden), roles
// whose candidates all fail a unary check, relations that no pair satisfies,
// a smallest set of role instances that cannot be assigned together, or that
// the search ran out of its budget before it could tell.
#include <string>
#include <vector>

#include "grab_tamp/core/grounding.h"

namespace grab_tamp::core {

enum class ReasonKind { NoSemanticCandidate, UnaryCheckFailed, RelationUnsatisfied, AssignmentConflict, SearchBudgetExhausted };
const char* reasonKindName(ReasonKind kind);

struct ReasonItem {
  ReasonKind kind;
  std::vector<std::string> roles;  // role ids, or role instance ids for a conflict
  std::string text;
};

struct FailureReason {
  std::vector<ReasonItem> items;
  bool conflict_is_smallest = true;  // false when the budget forced an irreducible, not smallest, core

  std::string text() const;
  std::vector<std::string> unresolvedRoles() const;
};

struct FailureReasonSettings {
  size_t conflict_search_budget = 0;  // subset searches allowed before falling back to deletion
  uint64_t max_search_nodes = 0;      // assignments tried per search (0: no bound)
  std::vector<std::string> uninspected_regions;
};

// Why `search`, over every role instance, found no assignment.
FailureReason groundingFailureReason(const GroundingProblem& problem, const FailureReasonSettings& settings,
                                     const GroundingSearch& search);

// Instance indices of a smallest (or, past the budget, irreducible) subset
// with no valid joint assignment; empty when no instance set is shown to
// have none within `max_search_nodes` per search.
std::vector<int> smallestConflict(const GroundingProblem& problem, size_t budget, bool& is_smallest,
                                  uint64_t max_search_nodes = 0);

}  // namespace grab_tamp::core
