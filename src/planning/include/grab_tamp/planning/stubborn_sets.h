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

  // Removes from `applicable` the operators outside the stubborn set of
  // `state`; returns how many it removed.
  size_t prune(const Word* state, std::vector<OperatorId>& applicable);

 private:
  void enqueueAchievers(FactId fact);
  void enqueue(OperatorId op);
  const std::vector<OperatorId>& interferingWith(OperatorId op);

  const Task& task_;
  // By fact: the operators that add it, need it, delete it.
  std::vector<std::vector<OperatorId>> achievers_, requirers_, deleters_;
  std::vector<std::vector<OperatorId>> interfering_;  // by operator, once interference_known_
  std::vector<char> interference_known_;
  // Marks of the current call: equal to stamp_ when set, so nothing is cleared per state.
  std::vector<uint32_t> operator_mark_, fact_mark_;
  uint32_t stamp_ = 0;
  std::vector<OperatorId> queue_;
};

}  // namespace grab_tamp::planning
