#pragma once
// The delete relaxation of a task, shared by the relaxation heuristics, and
// a Dijkstra exploration of it that combines precondition costs by max
// (h_max) or by sum (h_add).
#include <vector>

#include "grab_tamp/planning/heuristic.h"
#include "grab_tamp/planning/state.h"

namespace grab_tamp::planning {

struct RelaxedOperator {
  std::vector<FactId> pre;  // never empty: unconditioned operators need the "true" fact
  std::vector<FactId> add;
  int cost = 1;
};

struct RelaxedTask {
  explicit RelaxedTask(const Task& task);

  int num_facts = 0;             // task facts, then the "true" and the goal fact
  FactId true_fact = 0;
  FactId goal_fact = 0;
  OperatorId goal_operator = 0;  // pre: the goal, add: goal_fact, cost 0
  std::vector<RelaxedOperator> operators;
  std::vector<std::vector<OperatorId>> precondition_of;
  std::vector<std::vector<OperatorId>> achievers;
};

enum class Combine { Max, Sum };

class RelaxedExploration {
 public:
  static constexpr int kUnreached = -1;

  explicit RelaxedExploration(const RelaxedTask& relaxed);

  // Costs from `state` with operator costs `costs`; returns the goal fact's cost or kUnreached.
  int explore(const Word* state, const std::vector<int>& costs, Combine combine);

  const std::vector<int>& factCost() const { return fact_cost_; }
  // The operator that reached each fact most cheaply (-1 for state facts).
  const std::vector<OperatorId>& bestAchiever() const { return best_achiever_; }
  // The precondition reached last, which under Combine::Max is the costliest one.
  const std::vector<FactId>& supporter() const { return supporter_; }

 private:
  void push(FactId fact, int cost, OperatorId achiever);

  const RelaxedTask& relaxed_;
  std::vector<int> fact_cost_;
  std::vector<OperatorId> best_achiever_;
  std::vector<FactId> supporter_;
  std::vector<int> unsatisfied_;
  std::vector<int> operator_cost_;  // combined precondition cost
  std::vector<std::vector<FactId>> buckets_;
};

// Base of the heuristics that explore the delete relaxation.
class RelaxationHeuristic : public Heuristic {
 public:
  explicit RelaxationHeuristic(const Task& task) : relaxed_(task), exploration_(relaxed_) {
    for (const auto& op : relaxed_.operators) unit_costs_.push_back(op.cost);
  }

 protected:
  RelaxedTask relaxed_;
  RelaxedExploration exploration_;
  std::vector<int> unit_costs_;
};

}  // namespace grab_tamp::planning
