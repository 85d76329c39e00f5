#pragma once
// Goal-distance estimates behind one interface, chosen by name:
//   blind  0 in goal states, else 1            (admissible)
//   hmax   the costliest goal in the relaxation (admissible)
//   lmcut  landmark cut                         (admissible; the default for A*)
//   ff     relaxed plan length                  (inadmissible; for GBFS)
// The relaxations drop delete effects, negative preconditions and negative
// goals, which keeps the admissible estimates admissible.
#include <climits>
#include <memory>
#include <string>
#include <vector>

#include "grab_tamp/planning/deadline.h"
#include "grab_tamp/planning/state.h"

namespace grab_tamp::planning {

class Heuristic {
 public:
  static constexpr int kDeadEnd = INT_MAX;

  virtual ~Heuristic() = default;
  // Estimated cost to a goal, or kDeadEnd when no goal is reachable.
  virtual int evaluate(const Word* state) = 0;
  virtual bool admissible() const = 0;
  // While set, an evaluation that runs past `deadline` throws DeadlinePassed
  // (one LM-cut evaluation of a large task takes most of a second).
  void stopAt(const Deadline* deadline) { deadline_ = deadline; }

 protected:
  void checkDeadline() const {
    if (deadline_ && deadline_->passed()) throw DeadlinePassed("computing a heuristic");
  }

 private:
  const Deadline* deadline_ = nullptr;
};

// Throws std::invalid_argument naming the known heuristics.
std::unique_ptr<Heuristic> makeHeuristic(const std::string& name, const Task& task);
const std::vector<std::string>& heuristicNames();

}  // namespace grab_tamp::planning
