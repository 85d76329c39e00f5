#pragma once
// Strong stubborn sets (Alkhazraji et al., ECAI 2012; Wehrle and Helmert,
// ICAPS 2014): a partial-order reduction that keeps A* optimal. In a state
// only the applicable operators of a stubborn set are expanded; the set
// starts with the achievers of an unsatisfied goal and is closed under
// "achievers of an unsatisfied precondition" for inapplicable operators and
// "operators that interfere" for applicable ones. Independent subgoals are
// then no longer explored in every order.
#include <vector>

#include "grab_tamp/planning/state.h"

namespace grab_tamp::planning {

class StubbornSets {
 public:
  explicit StubbornSets(const Task& task);

  // Removes from `applicable` the operators outside the stubborn set of `state`.
  void prune(const Word* state, std::vector<OperatorId>& applicable);

 private:
  void enqueueAchievers(FactId fact);
  void enqueue(OperatorId op);

  const Task& task_;
  std::vector<std::vector<OperatorId>> achievers_;
  std::vector<std::vector<OperatorId>> interfering_;
  std::vector<char> in_set_;
  std::vector<char> fact_done_;
  std::vector<OperatorId> queue_;
};

}  // namespace grab_tamp::planning
