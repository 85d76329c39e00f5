#pragma once
// One grounding round of Algorithm 1 (lines 5-8 and 19): VerifyCandidates,
// GroundRoles, SelectGrounding, or GroundingFailureReason. The grounding
// CLI and the grounding node both call this.
#include <string>
#include <utility>
#include <vector>

#include "grab_tamp/core/failure_reason.h"
#include "grab_tamp/core/selection.h"

namespace grab_tamp::core {

struct GroundingSettings {
  VerificationSettings verification;
  SelectionWeights selection;
  uint64_t max_enumerated = 0;  // groundings enumerated for selection (0: all)
  uint64_t max_search_nodes = 0;  // assignments one search may try
  size_t conflict_search_budget = 0;

  // Reads config/grounding.yaml; every field is required.
  static GroundingSettings fromDocument(const Json& document, const std::string& source);
  static GroundingSettings load(const std::string& path);
};

struct GroundingOutcome {
  VerificationLevel level = VerificationLevel::Binary;
  bool sufficient = false;
  std::vector<std::pair<std::string, std::string>> grounding;  // (role instance, object id), phi*
  ScoredGrounding selected;
  std::vector<std::vector<std::pair<std::string, std::string>>> all_groundings;  // when asked for
  uint64_t count = 0;
  bool count_complete = true;
  uint64_t search_nodes = 0;
  Verification verification;
  CheckCounts checks;
  FailureReason reason;
};

GroundingOutcome groundTask(const TaskSpec& spec, const ObservedGraph& graph, const PredicateRegistry& predicates,
                            const GroundingSettings& settings, VerificationLevel level, bool list_all);

Json outcomeToJson(const TaskSpec& spec, const ObservedGraph& graph, const GroundingOutcome& outcome);

}  // namespace grab_tamp::core
