#pragma once
// Applicable operators without scanning every operator: a trie over the
// operators' sorted preconditions. A state walks only the branches whose
// fact it has.
#include <vector>

#include "grab_tamp/planning/state.h"

namespace grab_tamp::planning {

class SuccessorGenerator {
 public:
  explicit SuccessorGenerator(const Task& task);

  // Replaces `out` with the operators applicable in `state`.
  void applicable(const Word* state, std::vector<OperatorId>& out) const;

 private:
  struct Node {
    std::vector<OperatorId> operators;  // all positive preconditions consumed on the way here
    std::vector<FactId> child_facts;    // sorted
    std::vector<int> children;
  };

  int build(std::vector<OperatorId> operators, size_t depth);
  void collect(int node, const Word* state, std::vector<OperatorId>& out) const;

  const Task& task_;
  std::vector<Node> nodes_;
};

}  // namespace grab_tamp::planning
