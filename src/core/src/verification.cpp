#include "grab_tamp/core/verification.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <optional>
#include <unordered_map>

namespace grab_tamp::core {

const char* levelName(VerificationLevel level) {
  switch (level) {
    case VerificationLevel::Semantic: return "semantic";
    case VerificationLevel::Unary: return "unary";
    case VerificationLevel::Binary: return "binary";
  }
  return "binary";
}

std::optional<VerificationLevel> parseLevel(const std::string& name) {
  for (auto level : {VerificationLevel::Semantic, VerificationLevel::Unary, VerificationLevel::Binary}) {
    if (name == levelName(level)) return level;
  }
  return std::nullopt;
}

namespace {

std::string normalizedLabel(const std::string& label) {
  std::string text;
  for (char c : label) {
    if (c == ' ' || c == '-' || c == '_') continue;
    text += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return text;
}

// Evaluates binary predicates, each (predicate, thresholds, a, b) at most once.
class BinaryCheckMemo {
 public:
  BinaryCheckMemo(const PredicateRegistry& predicates, const ObservedGraph& graph, CheckCounts& counts)
      : predicates_(predicates), graph_(graph), counts_(counts) {}

  // Identifies a predicate with its resolved thresholds; relations that share both share results.
  uint64_t signature(const std::string& name, const Params& params) {
    auto key = std::make_pair(name, params);
    auto found = signatures_.find(key);
    if (found != signatures_.end()) return found->second;
    const uint64_t id = signatures_.size();
    signatures_.emplace(std::move(key), id);
    return id;
  }

  const CheckResult& evaluate(uint64_t signature, const PredicateDefinition& predicate, const Params& params, int a,
                              int b) {
    const auto& objects = graph_.objects();
    const uint64_t count = objects.size();
    const uint64_t key = (signature * count + static_cast<uint64_t>(a)) * count + static_cast<uint64_t>(b);
    auto found = results_.find(key);
    if (found != results_.end()) return found->second;
    ++counts_.binary;
    return results_.emplace(key, predicates_.evaluate(predicate, {&objects[a], &objects[b]}, params)).first->second;
  }

 private:
  const PredicateRegistry& predicates_;
  const ObservedGraph& graph_;
  CheckCounts& counts_;
  std::map<std::pair<std::string, Params>, uint64_t> signatures_;
  std::unordered_map<uint64_t, CheckResult> results_;
};

CheckResult unplaced() {
  return {Truth::Violated, -1.0, "seen in no region of the map and on no object: no action can reach it"};
}

RoleCandidates verifyRole(const Role& role, const ObservedGraph& graph, const PredicateRegistry& predicates,
                          VerificationLevel level, const VerificationSettings& settings, CheckCounts& counts) {
  RoleCandidates candidates;
  const auto& objects = graph.objects();
  for (size_t o = 0; o < objects.size(); ++o) {
    ++counts.semantic;
    if (objects[o].score < settings.min_detection_score || !labelMatches(objects[o].label, role.categories)) continue;
    candidates.semantic.push_back(static_cast<int>(o));
    double margin = 1.0;
    bool passes = true;
    if (level != VerificationLevel::Semantic) {
      if (!graph.isPlaced(objects[o])) {
        candidates.rejections.push_back({kPlacedCheck, {objects[o].id}, unplaced()});
        continue;
      }
      for (const auto& requirement : role.requirements) {
        ++counts.unary;
        const PredicateDefinition& predicate = *predicates.find(requirement.predicate);
        CheckResult result =
            predicates.evaluate(predicate, {&objects[o]}, predicates.thresholds(predicate.name, requirement.params));
        if (result.truth != Truth::Satisfied) {
          candidates.rejections.push_back({predicate.name, {objects[o].id}, result});
          passes = false;
          break;
        }
        margin = std::min(margin, result.margin);
      }
    }
    if (passes) {
      candidates.verified.push_back(static_cast<int>(o));
      candidates.verified_margin.push_back(margin);
    }
  }
  return candidates;
}

RelationTable verifyRelation(const Relation& relation, const RoleCandidates& a, const RoleCandidates& b,
                             const ObservedGraph& graph, const PredicateRegistry& predicates, BinaryCheckMemo& memo,
                             bool checked) {
  RelationTable table;
  table.checked = checked;
  table.rows = a.verified.size();
  table.cols = b.verified.size();
  table.words_per_row = (table.cols + 63) / 64;
  if (!checked) return table;
  table.allowed.assign(table.rows * table.words_per_row, 0);
  table.margin.assign(table.rows * table.cols, 0.0F);
  const PredicateDefinition& predicate = *predicates.find(relation.predicate);
  const Params params = predicates.thresholds(predicate.name, relation.params);
  const uint64_t signature = memo.signature(predicate.name, params);
  for (size_t row = 0; row < table.rows; ++row) {
    for (size_t col = 0; col < table.cols; ++col) {
      const int oa = a.verified[row], ob = b.verified[col];
      const CheckResult& result = memo.evaluate(signature, predicate, params, oa, ob);
      table.margin[row * table.cols + col] = static_cast<float>(result.margin);
      if (result.truth == Truth::Satisfied) {
        ++table.satisfied;
        table.allowed[row * table.words_per_row + col / 64] |= uint64_t{1} << (col % 64);
        continue;
      }
      const CheckRecord record{predicate.name, {graph.objects()[oa].id, graph.objects()[ob].id}, result};
      if (result.truth == Truth::Violated) {
        ++table.violated;
      } else {
        ++table.unknown;
        table.unknown_pairs.push_back(record);
      }
      if (!table.closest_failure || result.margin > table.closest_failure->result.margin) {
        table.closest_failure = record;
      }
    }
  }
  return table;
}

// The relation that refutes `object` of role `role` whatever its unknown
// unary check would measure: one it takes part in that is violated with
// every verified candidate of the other role, none of whose candidates is
// itself still unknown. No closer look at the object can change that.
std::optional<CheckRecord> refutation(const TaskSpec& spec, const ObservedGraph& graph, const PredicateRegistry& predicates,
                                      BinaryCheckMemo& memo, const Verification& verification, size_t role, int object) {
  const auto& objects = graph.objects();
  for (const Relation& relation : spec.relations) {
    const bool as_a = relation.role_a == spec.roles[role].id, as_b = relation.role_b == spec.roles[role].id;
    if (as_a == as_b) continue;  // not its relation, or one within the role
    const RoleCandidates& others = verification.roles[spec.roleIndex(as_a ? relation.role_b : relation.role_a)];
    const bool others_pending = std::any_of(others.rejections.begin(), others.rejections.end(),
                                            [](const CheckRecord& r) { return r.result.truth == Truth::Unknown; });
    if (others.verified.empty() || others_pending) continue;
    const PredicateDefinition& predicate = *predicates.find(relation.predicate);
    const Params params = predicates.thresholds(predicate.name, relation.params);
    const uint64_t signature = memo.signature(predicate.name, params);
    std::optional<CheckRecord> closest;
    for (const int other : others.verified) {
      const int a = as_a ? object : other, b = as_a ? other : object;
      const CheckResult& result = memo.evaluate(signature, predicate, params, a, b);
      if (result.truth != Truth::Violated) {
        closest.reset();
        break;
      }
      if (!closest || result.margin > closest->result.margin) closest = CheckRecord{predicate.name, {objects[a].id, objects[b].id}, result};
    }
    if (closest) return closest;
  }
  return std::nullopt;
}

void refuteUnknownCandidates(const TaskSpec& spec, const ObservedGraph& graph, const PredicateRegistry& predicates,
                             BinaryCheckMemo& memo, Verification& verification) {
  const auto& objects = graph.objects();
  for (size_t r = 0; r < spec.roles.size(); ++r)
    for (CheckRecord& rejection : verification.roles[r].rejections) {
      if (rejection.result.truth != Truth::Unknown) continue;
      const auto object = std::find_if(objects.begin(), objects.end(), [&](const auto& o) { return o.id == rejection.objects.front(); });
      auto refuted = refutation(spec, graph, predicates, memo, verification, r, static_cast<int>(object - objects.begin()));
      if (!refuted) continue;
      refuted->result.detail += " (its " + rejection.predicate + " is unknown: " + rejection.result.detail + ")";
      rejection = std::move(*refuted);
    }
}

}  // namespace

int RoleCandidates::positionOf(int object) const {
  auto found = std::find(verified.begin(), verified.end(), object);
  return found == verified.end() ? -1 : static_cast<int>(found - verified.begin());
}

bool labelMatches(const std::string& label, const std::vector<std::string>& categories) {
  const std::string normalized = normalizedLabel(label);
  return std::any_of(categories.begin(), categories.end(),
                     [&](const std::string& category) { return normalizedLabel(category) == normalized; });
}

Verification verifyCandidates(const TaskSpec& spec, const ObservedGraph& graph, const PredicateRegistry& predicates,
                              VerificationLevel level, const VerificationSettings& settings) {
  Verification verification;
  verification.level = level;
  for (const auto& role : spec.roles) {
    verification.roles.push_back(verifyRole(role, graph, predicates, level, settings, verification.checks));
  }
  BinaryCheckMemo memo(predicates, graph, verification.checks);
  const bool checked = level == VerificationLevel::Binary;
  for (const auto& relation : spec.relations) {
    verification.relations.push_back(verifyRelation(relation, verification.roles[spec.roleIndex(relation.role_a)],
                                                    verification.roles[spec.roleIndex(relation.role_b)], graph,
                                                    predicates, memo, checked));
  }
  if (checked) refuteUnknownCandidates(spec, graph, predicates, memo, verification);
  return verification;
}

}  // namespace grab_tamp::core
