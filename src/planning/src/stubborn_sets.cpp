#include "grab_tamp/planning/stubborn_sets.h"

#include <algorithm>

namespace grab_tamp::planning {
namespace {

bool intersects(const std::vector<FactId>& a, const std::vector<FactId>& b) {  // both sorted
  for (size_t i = 0, j = 0; i < a.size() && j < b.size();) {
    if (a[i] == b[j]) return true;
    a[i] < b[j] ? ++i : ++j;
  }
  return false;
}

// One disables the other (deletes its precondition) or they conflict
// (one deletes what the other adds).
bool interfere(const Operator& a, const Operator& b) {
  return intersects(a.del, b.pre) || intersects(b.del, a.pre) || intersects(a.add, b.del) || intersects(a.del, b.add);
}

}  // namespace

StubbornSets::StubbornSets(const Task& task)
    : task_(task),
      achievers_(task.numFacts()),
      interfering_(task.operators.size()),
      operator_mark_(task.operators.size(), 0),
      fact_mark_(task.numFacts(), 0) {
  for (size_t o = 0; o < task.operators.size(); ++o)
    for (FactId fact : task.operators[o].add) achievers_[fact].push_back(static_cast<OperatorId>(o));
  for (size_t a = 0; a < task.operators.size(); ++a)
    for (size_t b = a + 1; b < task.operators.size(); ++b)
      if (interfere(task.operators[a], task.operators[b])) {
        interfering_[a].push_back(static_cast<OperatorId>(b));
        interfering_[b].push_back(static_cast<OperatorId>(a));
      }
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
      for (OperatorId other : interfering_[queue_[next]]) enqueue(other);
    }
  }
  const size_t before = applicable.size();
  applicable.erase(std::remove_if(applicable.begin(), applicable.end(),
                                  [&](OperatorId op) { return operator_mark_[op] != stamp_; }),
                   applicable.end());
  return before - applicable.size();
}

}  // namespace grab_tamp::planning
