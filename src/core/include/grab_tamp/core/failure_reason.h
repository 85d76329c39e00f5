#pragma once
// GroundingFailureReason (Delta, Algorithm 1 line 19), written for a person:
// roles without a semantic candidate (the object may still be hidden), roles
// whose candidates all fail a unary check, relations that no pair satisfies,
// and a smallest set of role instances that cannot be assigned together.
#include <string>
#include <vector>

#include "grab_tamp/core/grounding.h"

namespace grab_tamp::core {

enum class ReasonKind { NoSemanticCandidate, UnaryCheckFailed, RelationUnsatisfied, AssignmentConflict };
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
  std::vector<std::string> uninspected_regions;
};

FailureReason groundingFailureReason(const GroundingProblem& problem, const FailureReasonSettings& settings);

// Instance indices of a smallest (or, past the budget, irreducible) subset
// with no valid joint assignment; empty when every instance set is solvable.
std::vector<int> smallestConflict(const GroundingProblem& problem, size_t budget, bool& is_smallest);

}  // namespace grab_tamp::core
