#pragma once
// Grounding by relaxed reachability: actions are instantiated only with
// bindings whose positive preconditions can be reached when deletes are
// ignored, so a task holds the operators that can ever fire, not every
// type-consistent tuple. Static predicates (no action changes them) are
// checked during grounding and folded away.
#include <set>
#include <string>
#include <vector>

#include "grab_tamp/planning/deadline.h"
#include "grab_tamp/planning/pddl.h"
#include "grab_tamp/planning/task.h"

namespace grab_tamp::planning {

// Throws DeadlinePassed once `deadline` passes.
Task groundTask(const Domain& domain, const Problem& problem, const Deadline& deadline = Deadline());

// The atoms ("(pred a b)", static ones included) true in some state of the
// delete relaxation: what PlanningFailureReason explains unreachability by.
std::set<std::string> relaxedReachableAtoms(const Domain& domain, const Problem& problem);

}  // namespace grab_tamp::planning
