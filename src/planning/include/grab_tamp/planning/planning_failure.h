#pragma once
// PlanningFailureReason (Algorithm 1, line 14): why a grounded task has no
// plan, written for a person. Goal atoms that even the delete relaxation
// cannot reach are traced back through the actions that would add them to
// the missing facts that block them; when every goal is reachable in the
// relaxation, the goals that cannot be reached even one at a time are named.
#include <string>
#include <vector>

#include "grab_tamp/planning/pddl.h"
#include "grab_tamp/planning/search.h"
#include "grab_tamp/planning/task.h"

namespace grab_tamp::planning {

enum class PlanningFailureKind {
  GoalUnreachable,  // some goal atom is unreachable even in the relaxation
  GoalsConflict,    // each is reachable in the relaxation, not all in the task
  LimitReached,     // the search stopped before deciding
};
const char* toString(PlanningFailureKind kind);

struct UnreachableGoal {
  std::string goal;
  std::vector<std::string> missing_facts;  // the facts at the root of the chain
};

struct PlanningFailureReason {
  PlanningFailureKind kind = PlanningFailureKind::GoalUnreachable;
  std::vector<UnreachableGoal> unreachable;
  std::vector<std::string> unachievable_alone;  // GoalsConflict: goals with no plan even alone
  std::string text;
};

PlanningFailureReason planningFailureReason(const Domain& domain, const Problem& problem, const Task& task,
                                            const SearchResult& result);

}  // namespace grab_tamp::planning
