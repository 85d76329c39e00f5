#include "grab_tamp/planning/successor_generator.h"

#include <algorithm>

namespace grab_tamp::planning {

SuccessorGenerator::SuccessorGenerator(const Task& task) : task_(task) {
  std::vector<OperatorId> all(task.operators.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<OperatorId>(i);
  build(std::move(all), 0);
}

int SuccessorGenerator::build(std::vector<OperatorId> operators, size_t depth) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  std::vector<OperatorId> deeper;
  for (OperatorId op : operators) (task_.operators[op].pre.size() == depth ? nodes_[index].operators : deeper).push_back(op);
  const auto nextFact = [&](OperatorId op) { return task_.operators[op].pre[depth]; };
  std::stable_sort(deeper.begin(), deeper.end(), [&](OperatorId a, OperatorId b) { return nextFact(a) < nextFact(b); });
  for (size_t begin = 0; begin < deeper.size();) {
    size_t end = begin;
    while (end < deeper.size() && nextFact(deeper[end]) == nextFact(deeper[begin])) ++end;
    const FactId fact = nextFact(deeper[begin]);
    const int child = build(std::vector<OperatorId>(deeper.begin() + begin, deeper.begin() + end), depth + 1);
    nodes_[index].child_facts.push_back(fact);  // nodes_ may have grown: index, not a reference
    nodes_[index].children.push_back(child);
    begin = end;
  }
  return index;
}

void SuccessorGenerator::applicable(const Word* state, std::vector<OperatorId>& out) const {
  out.clear();
  collect(0, state, out);
}

void SuccessorGenerator::collect(int node_index, const Word* state, std::vector<OperatorId>& out) const {
  const Node& node = nodes_[node_index];
  out.insert(out.end(), node.operators.begin(), node.operators.end());
  for (size_t i = 0; i < node.child_facts.size(); ++i)
    if (hasFact(state, node.child_facts[i])) collect(node.children[i], state, out);
}

}  // namespace grab_tamp::planning
