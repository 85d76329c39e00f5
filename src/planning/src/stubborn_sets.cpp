#include "grab_tamp/planning/stubborn_sets.h"

#include <algorithm>

namespace grab_tamp::planning {

// Fact-indexed, so that the set-up is linear in the task; the operators
// one interferes with are gathered the first time a stubborn set needs
// them (all pairs of 20,000 operators would take seconds and gigabytes).
StubbornSets::StubbornSets(const Task& task)
    : task_(task),
      achievers_(task.numFacts()),
      requirers_(task.numFacts()),
      deleters_(task.numFacts()),
      interfering_(task.operators.size()),
      interference_known_(task.operators.size(), 0),
      operator_mark_(task.operators.size(), 0),
      fact_mark_(task.numFacts(), 0) {
  for (size_t o = 0; o < task.operators.size(); ++o) {
    const Operator& op = task.operators[o];
    for (FactId fact : op.add) achievers_[fact].push_back(static_cast<OperatorId>(o));
    for (FactId fact : op.pre) requirers_[fact].push_back(static_cast<OperatorId>(o));
    for (FactId fact : op.del) deleters_[fact].push_back(static_cast<OperatorId>(o));
  }
}

// The operators `op` disables or is disabled by (one deletes the other's
// precondition), or conflicts with (one deletes what the other adds).
const std::vector<OperatorId>& StubbornSets::interferingWith(OperatorId op) {
  std::vector<OperatorId>& found = interfering_[op];
  if (interference_known_[op]) return found;
  interference_known_[op] = 1;
  const Operator& o = task_.operators[op];
  const auto gather = [&](const std::vector<FactId>& facts, const std::vector<std::vector<OperatorId>>& index) {
    for (FactId fact : facts) found.insert(found.end(), index[fact].begin(), index[fact].end());
  };
  gather(o.del, requirers_);
  gather(o.del, achievers_);
  gather(o.pre, deleters_);
  gather(o.add, deleters_);
  std::sort(found.begin(), found.end());
  found.erase(std::unique(found.begin(), found.end()), found.end());
  found.erase(std::remove(found.begin(), found.end(), op), found.end());
  return found;
}

void StubbornSets::enqueue(OperatorId op) {
  if (operator_mark_[op] == stamp_) return;
  operator_mark_[op] = stamp_;
  queue_.push_back(op);
}

void StubbornSets::enqueueAchievers(FactId fact) {
  if (fact_mark_[fact] == stamp_) return;
  fact_mark_[fact] = stamp_;
  for (OperatorId op : achievers_[fact]) enqueue(op);
}

size_t StubbornSets::prune(const Word* state, std::vector<OperatorId>& applicable) {
  const auto unsatisfied = [&](const std::vector<FactId>& facts) {
    return std::find_if(facts.begin(), facts.end(), [&](FactId fact) { return !hasFact(state, fact); });
  };
  const auto goal = unsatisfied(task_.goal);
  if (goal == task_.goal.end()) return 0;  // a goal state: nothing to prune
  if (++stamp_ == 0) {  // wrapped around: forget every old mark
    std::fill(operator_mark_.begin(), operator_mark_.end(), 0);
    std::fill(fact_mark_.begin(), fact_mark_.end(), 0);
    stamp_ = 1;
  }
  queue_.clear();
  enqueueAchievers(*goal);
  for (size_t next = 0; next < queue_.size(); ++next) {
    const Operator& op = task_.operators[queue_[next]];
    const auto missing = unsatisfied(op.pre);
    if (missing != op.pre.end()) {
      enqueueAchievers(*missing);
    } else {
      for (OperatorId other : interferingWith(queue_[next])) enqueue(other);
    }
  }
  const size_t before = applicable.size();
  applicable.erase(std::remove_if(applicable.begin(), applicable.end(),
                                  [&](OperatorId op) { return operator_mark_[op] != stamp_; }),
                   applicable.end());
  return before - applicable.size();
}

}  // namespace grab_tamp::planning
