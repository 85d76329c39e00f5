#include "grab_tamp/core/selection.h"

#include <algorithm>

namespace grab_tamp::core {
namespace {

bool idsBefore(const ObservedGraph& graph, const std::vector<int>& a, const std::vector<int>& b) {
  for (size_t i = 0; i < a.size(); ++i) {
    const std::string& ia = graph.objects()[a[i]].id;
    const std::string& ib = graph.objects()[b[i]].id;
    if (ia != ib) return ia < ib;
  }
  return false;
}

}  // namespace

ScoredGrounding scoreGrounding(const GroundingProblem& problem, const std::vector<int>& objects,
                               const SelectionWeights& weights) {
  const auto& task = problem.task;
  ScoredGrounding scored{objects, 0.0, 0.0, 0.0};
  std::vector<int> position(objects.size());
  double margin_sum = 0.0;
  size_t margin_count = 0;
  for (size_t i = 0; i < objects.size(); ++i) {
    const RoleCandidates& role = problem.verification.roles[task.instances[i].role];
    position[i] = role.positionOf(objects[i]);
    scored.confidence += problem.graph.objects()[objects[i]].score;
    margin_sum += std::clamp(role.verified_margin[position[i]], 0.0, 1.0);
    ++margin_count;
  }
  for (const auto& relation : task.relations) {
    const RelationTable& table = problem.verification.relations[relation.relation];
    if (!table.checked) continue;
    margin_sum += std::clamp(static_cast<double>(table.margin[position[relation.a] * table.cols + position[relation.b]]),
                             0.0, 1.0);
    ++margin_count;
  }
  if (!objects.empty()) scored.confidence /= static_cast<double>(objects.size());
  scored.margin = margin_count ? margin_sum / static_cast<double>(margin_count) : 0.0;
  scored.score = weights.confidence * scored.confidence + weights.margin * scored.margin;
  return scored;
}

ScoredGrounding selectGrounding(const GroundingProblem& problem, const std::vector<std::vector<int>>& solutions,
                                const SelectionWeights& weights) {
  ScoredGrounding best = scoreGrounding(problem, solutions.front(), weights);
  for (size_t s = 1; s < solutions.size(); ++s) {
    ScoredGrounding candidate = scoreGrounding(problem, solutions[s], weights);
    const bool better = candidate.score > best.score ||
                        (candidate.score == best.score && idsBefore(problem.graph, candidate.objects, best.objects));
    if (better) best = std::move(candidate);
  }
  return best;
}

}  // namespace grab_tamp::core
