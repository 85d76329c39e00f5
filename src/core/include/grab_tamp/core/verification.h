#pragma once
// VerifyCandidates (Algorithm 1, line 5): semantic, then unary geometric,
// then binary relational checks. Binary predicates run only on pairs whose
// both objects survived the unary filter, each pair at most once.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "grab_tamp/core/observed_graph.h"
#include "grab_tamp/core/task_spec.h"

namespace grab_tamp::core {

enum class VerificationLevel { Semantic, Unary, Binary };
const char* levelName(VerificationLevel level);
std::optional<VerificationLevel> parseLevel(const std::string& name);

// The check, before any predicate, that a candidate stands somewhere the
// plan can reach (ObservedGraph::isPlaced).
inline constexpr const char* kPlacedCheck = "PLACED";

struct CheckRecord {
  std::string predicate;
  std::vector<std::string> objects;
  CheckResult result;
};

struct RoleCandidates {
  std::vector<int> semantic;            // object indices that pass the semantic check
  std::vector<int> verified;            // ... and every unary requirement checked at this level
  std::vector<double> verified_margin;  // per verified object: smallest unary margin (1 when none)
  // Failed unary checks (violated or unknown); at the binary level, an
  // unknown one is replaced by the relation that refutes the candidate
  // whatever it measures, if one does (violated with every verified
  // candidate of the other role, none of whose candidates is unknown).
  std::vector<CheckRecord> rejections;

  int positionOf(int object) const;     // index into `verified`, -1 when not verified
};

// Role-level compatibility of one relation: verified candidates of role_a
// (rows) against verified candidates of role_b (columns).
struct RelationTable {
  bool checked = false;  // false below the binary level: every pair is allowed
  size_t rows = 0, cols = 0, words_per_row = 0;
  std::vector<uint64_t> allowed;  // row-major bit matrix
  std::vector<float> margin;      // rows x cols
  size_t satisfied = 0, violated = 0, unknown = 0;
  std::optional<CheckRecord> closest_failure;  // failing pair with the largest margin
  std::vector<CheckRecord> unknown_pairs;      // what better evidence may decide

  bool allows(size_t row, size_t col) const { return !checked || ((allowed[row * words_per_row + col / 64] >> (col % 64)) & 1U); }
};

struct CheckCounts {
  size_t semantic = 0, unary = 0, binary = 0, set_level = 0;
};

struct Verification {
  VerificationLevel level = VerificationLevel::Binary;
  std::vector<RoleCandidates> roles;     // by role index
  std::vector<RelationTable> relations;  // by relation index
  CheckCounts checks;
};

struct VerificationSettings {
  double min_detection_score = 0.0;  // semantic check: detections below it are not candidates
};

// True when the detector label names one of the categories (case, spaces,
// hyphens and underscores ignored).
bool labelMatches(const std::string& label, const std::vector<std::string>& categories);

Verification verifyCandidates(const TaskSpec& spec, const ObservedGraph& graph, const PredicateRegistry& predicates,
                              VerificationLevel level, const VerificationSettings& settings);

}  // namespace grab_tamp::core
