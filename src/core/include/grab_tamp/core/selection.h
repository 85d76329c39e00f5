#pragma once
// SelectGrounding (Algorithm 1, line 8). Each valid grounding is scored by
//   score = confidence_weight * mean detection score of the assigned objects
//         + margin_weight     * mean geometric margin of the checks it relies on,
// where a margin is the relative slack of a satisfied predicate, clamped to
// [0, 1]. The highest score wins; ties go to the grounding whose object ids,
// read in role-instance order, come first lexicographically.
#include <vector>

#include "grab_tamp/core/grounding.h"

namespace grab_tamp::core {

struct SelectionWeights {
  double confidence = 1.0;
  double margin = 0.0;
};

struct ScoredGrounding {
  std::vector<int> objects;  // object index per role instance
  double score = 0.0;
  double confidence = 0.0;
  double margin = 0.0;
};

ScoredGrounding scoreGrounding(const GroundingProblem& problem, const std::vector<int>& objects,
                               const SelectionWeights& weights);
// `solutions` must not be empty.
ScoredGrounding selectGrounding(const GroundingProblem& problem, const std::vector<std::vector<int>>& solutions,
                                const SelectionWeights& weights);

}  // namespace grab_tamp::core
