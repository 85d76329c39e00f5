#include "relaxed_task.h"

#include <algorithm>

namespace grab_tamp::planning {

RelaxedTask::RelaxedTask(const Task& task) {
  true_fact = task.numFacts();
  goal_fact = true_fact + 1;
  num_facts = goal_fact + 1;
  for (const auto& op : task.operators) {
    RelaxedOperator relaxed{op.pre, op.add, 1};
    if (relaxed.pre.empty()) relaxed.pre.push_back(true_fact);
    operators.push_back(std::move(relaxed));
  }
  goal_operator = static_cast<OperatorId>(operators.size());
  operators.push_back({task.goal.empty() ? std::vector<FactId>{true_fact} : task.goal, {goal_fact}, 0});
  precondition_of.resize(num_facts);
  achievers.resize(num_facts);
  for (size_t o = 0; o < operators.size(); ++o) {
    for (FactId fact : operators[o].pre) precondition_of[fact].push_back(static_cast<OperatorId>(o));
    for (FactId fact : operators[o].add) achievers[fact].push_back(static_cast<OperatorId>(o));
  }
}

RelaxedExploration::RelaxedExploration(const RelaxedTask& relaxed)
    : relaxed_(relaxed),
      fact_cost_(relaxed.num_facts),
      best_achiever_(relaxed.num_facts),
      supporter_(relaxed.operators.size()),
      unsatisfied_(relaxed.operators.size()),
      operator_cost_(relaxed.operators.size()) {}

void RelaxedExploration::push(FactId fact, int cost, OperatorId achiever) {
  if (fact_cost_[fact] != kUnreached && fact_cost_[fact] <= cost) return;
  fact_cost_[fact] = cost;
  best_achiever_[fact] = achiever;
  if (static_cast<size_t>(cost) >= buckets_.size()) buckets_.resize(cost + 1);
  buckets_[cost].push_back(fact);
}

int RelaxedExploration::explore(const Word* state, const std::vector<int>& costs, Combine combine) {
  std::fill(fact_cost_.begin(), fact_cost_.end(), kUnreached);
  std::fill(supporter_.begin(), supporter_.end(), -1);
  std::fill(operator_cost_.begin(), operator_cost_.end(), 0);
  for (size_t o = 0; o < relaxed_.operators.size(); ++o) unsatisfied_[o] = static_cast<int>(relaxed_.operators[o].pre.size());
  for (FactId fact = 0; fact < relaxed_.true_fact; ++fact)
    if (hasFact(state, fact)) push(fact, 0, -1);
  push(relaxed_.true_fact, 0, -1);
  for (size_t cost = 0; cost < buckets_.size(); ++cost) {
    for (size_t i = 0; i < buckets_[cost].size(); ++i) {  // the bucket may grow while we read it
      const FactId fact = buckets_[cost][i];
      if (fact_cost_[fact] != static_cast<int>(cost)) continue;  // a stale entry
      for (OperatorId op : relaxed_.precondition_of[fact]) {
        operator_cost_[op] = combine == Combine::Max ? static_cast<int>(cost) : operator_cost_[op] + static_cast<int>(cost);
        if (--unsatisfied_[op] > 0) continue;
        supporter_[op] = fact;
        const int reached = operator_cost_[op] + costs[op];
        for (FactId added : relaxed_.operators[op].add) push(added, reached, op);
      }
    }
    buckets_[cost].clear();
  }
  return fact_cost_[relaxed_.goal_fact];
}

}  // namespace grab_tamp::planning
