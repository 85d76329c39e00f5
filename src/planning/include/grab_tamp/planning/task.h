#pragma once
// A grounded STRIPS task: the fluent facts that are reachable in the delete
// relaxation, the operators that can fire, the initial state and the goal.
// Static facts are folded away during grounding. Negative preconditions and
// goals are compiled into positive complement facts "(not (p a))" that
// operators keep up to date, so the relaxation heuristics see them too.
#include <cstdint>
#include <string>
#include <vector>

namespace grab_tamp::planning {

using FactId = int;
using OperatorId = int;

struct Operator {
  std::string name;               // "(pick cup_1 countertop)"
  std::vector<FactId> pre;        // sorted, unique
  std::vector<FactId> add;
  std::vector<FactId> del;        // without the facts it also adds
  int action = 0;                 // index into Task::actions
  std::vector<int> args;          // indices into Task::objects
};

struct Task {
  std::vector<std::string> actions;  // the domain's action names
  std::vector<std::string> objects;
  std::vector<std::string> facts;  // "(at cup_1 countertop)", sorted, then the complements
  std::vector<Operator> operators;
  std::vector<FactId> init;        // the true facts
  std::vector<FactId> goal;        // facts that must be true
  // Goal literals no relaxed plan reaches (or that are statically false):
  // the task is unsolvable and the search need not run.
  std::vector<std::string> unreachable_goals;

  int numFacts() const { return static_cast<int>(facts.size()); }
};

}  // namespace grab_tamp::planning
