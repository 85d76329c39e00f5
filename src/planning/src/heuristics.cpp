#include <algorithm>
#include <stdexcept>

#include "grab_tamp/planning/heuristic.h"
#include "relaxed_task.h"

namespace grab_tamp::planning {
namespace {

class BlindHeuristic : public Heuristic {
 public:
  explicit BlindHeuristic(const Task& task) : task_(task) {}
  int evaluate(const Word* state) override { return isGoal(task_, state) ? 0 : 1; }
  bool admissible() const override { return true; }

 private:
  const Task& task_;
};

class HmaxHeuristic : public RelaxationHeuristic {
 public:
  using RelaxationHeuristic::RelaxationHeuristic;
  int evaluate(const Word* state) override {
    const int cost = exploration_.explore(state, unit_costs_, Combine::Max);
    return cost == RelaxedExploration::kUnreached ? kDeadEnd : cost;
  }
  bool admissible() const override { return true; }
};

// h_FF: the size of a relaxed plan read off the h_add best achievers.
class FfHeuristic : public RelaxationHeuristic {
 public:
  explicit FfHeuristic(const Task& task) : RelaxationHeuristic(task), in_plan_(relaxed_.operators.size(), false) {}

  int evaluate(const Word* state) override {
    if (exploration_.explore(state, unit_costs_, Combine::Sum) == RelaxedExploration::kUnreached) return kDeadEnd;
    std::fill(in_plan_.begin(), in_plan_.end(), false);
    std::vector<FactId> open = relaxed_.operators[relaxed_.goal_operator].pre;
    int plan_cost = 0;
    while (!open.empty()) {
      const FactId fact = open.back();
      open.pop_back();
      const OperatorId achiever = exploration_.bestAchiever()[fact];
      if (achiever < 0 || in_plan_[achiever]) continue;  // true in the state, or already planned
      in_plan_[achiever] = true;
      plan_cost += relaxed_.operators[achiever].cost;
      open.insert(open.end(), relaxed_.operators[achiever].pre.begin(), relaxed_.operators[achiever].pre.end());
    }
    return plan_cost;
  }
  bool admissible() const override { return false; }

 private:
  std::vector<bool> in_plan_;
};

}  // namespace

std::unique_ptr<Heuristic> makeLmCutHeuristic(const Task& task);

const std::vector<std::string>& heuristicNames() {
  static const std::vector<std::string> names = {"blind", "hmax", "lmcut", "ff"};
  return names;
}

std::unique_ptr<Heuristic> makeHeuristic(const std::string& name, const Task& task) {
  if (name == "blind") return std::make_unique<BlindHeuristic>(task);
  if (name == "hmax") return std::make_unique<HmaxHeuristic>(task);
  if (name == "lmcut") return makeLmCutHeuristic(task);
  if (name == "ff") return std::make_unique<FfHeuristic>(task);
  throw std::invalid_argument("unknown heuristic '" + name + "' (expected blind, hmax, lmcut or ff)");
}

}  // namespace grab_tamp::planning
