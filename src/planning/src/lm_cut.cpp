// LM-cut (Helmert and Domshlak, ICAPS 2009): repeatedly find a cut of
// operators that every relaxed plan must cross, add its cheapest cost and
// discount the cut, until the goal is free in h_max.
#include <algorithm>

#include "grab_tamp/planning/heuristic.h"
#include "relaxed_task.h"

namespace grab_tamp::planning {
namespace {

class LmCutHeuristic : public RelaxationHeuristic {
 public:
  explicit LmCutHeuristic(const Task& task)
      : RelaxationHeuristic(task), in_goal_zone_(relaxed_.num_facts), before_goal_zone_(relaxed_.num_facts) {}

  int evaluate(const Word* state) override {
    costs_ = unit_costs_;
    int total = 0;
    while (true) {
      checkDeadline();
      const int hmax = exploration_.explore(state, costs_, Combine::Max);
      if (hmax == RelaxedExploration::kUnreached) return kDeadEnd;
      if (hmax == 0) return total;
      markGoalZone();
      findCut(state);
      int landmark_cost = costs_[cut_.front()];
      for (OperatorId op : cut_) landmark_cost = std::min(landmark_cost, costs_[op]);
      for (OperatorId op : cut_) costs_[op] -= landmark_cost;
      total += landmark_cost;
    }
  }
  bool admissible() const override { return true; }

 private:
  // The goal zone: facts from which the goal is reached through zero-cost
  // operators along their h_max supporters.
  void markGoalZone() {
    std::fill(in_goal_zone_.begin(), in_goal_zone_.end(), false);
    std::vector<FactId> open{relaxed_.goal_fact};
    in_goal_zone_[relaxed_.goal_fact] = true;
    while (!open.empty()) {
      const FactId fact = open.back();
      open.pop_back();
      for (OperatorId op : relaxed_.achievers[fact]) {
        const FactId supporter = exploration_.supporter()[op];
        if (costs_[op] != 0 || supporter < 0 || in_goal_zone_[supporter]) continue;
        in_goal_zone_[supporter] = true;
        open.push_back(supporter);
      }
    }
  }

  // The cut: operators reached from the state without entering the goal
  // zone whose effects enter it.
  void findCut(const Word* state) {
    cut_.clear();
    std::fill(before_goal_zone_.begin(), before_goal_zone_.end(), false);
    std::vector<FactId> open{relaxed_.true_fact};
    for (FactId fact = 0; fact < relaxed_.true_fact; ++fact)
      if (hasFact(state, fact)) open.push_back(fact);
    for (FactId fact : open) before_goal_zone_[fact] = true;
    while (!open.empty()) {
      const FactId fact = open.back();
      open.pop_back();
      for (OperatorId op : relaxed_.precondition_of[fact]) {
        if (exploration_.supporter()[op] != fact) continue;
        const auto& add = relaxed_.operators[op].add;
        if (std::any_of(add.begin(), add.end(), [&](FactId added) { return in_goal_zone_[added]; })) {
          cut_.push_back(op);
          continue;
        }
        for (FactId added : add) {
          if (before_goal_zone_[added]) continue;
          before_goal_zone_[added] = true;
          open.push_back(added);
        }
      }
    }
  }

  std::vector<int> costs_;
  std::vector<bool> in_goal_zone_, before_goal_zone_;
  std::vector<OperatorId> cut_;
};

}  // namespace

std::unique_ptr<Heuristic> makeLmCutHeuristic(const Task& task) { return std::make_unique<LmCutHeuristic>(task); }

}  // namespace grab_tamp::planning
