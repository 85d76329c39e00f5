#pragma once
// The predicate vocabulary P (Table I of the paper). Each predicate is a
// documented function of object evidence; its thresholds come from
// config/predicates.yaml and may be overridden per relation or requirement.
// Results are three-valued: evidence that is missing, or too uncertain to
// decide (|slack| < z * stddev), gives Unknown, reported apart from Violated.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "grab_tamp/core/document.h"
#include "grab_tamp/core/evidence.h"

namespace grab_tamp::core {

enum class Truth { Satisfied, Violated, Unknown };
const char* truthName(Truth truth);

struct CheckResult {
  Truth truth = Truth::Unknown;
  double margin = 0.0;  // smallest relative slack over the conditions (>= 0 when satisfied)
  std::string detail;   // the deciding condition, with measured and required values
};

enum class PredicateArity { Unary, Binary, Set };
const char* arityName(PredicateArity arity);

using Params = std::map<std::string, double>;
using EvidenceList = std::vector<const ObjectEvidence*>;

struct PredicateDefinition {
  std::string name;
  PredicateArity arity;
  std::string meaning;                   // one line, for people and the FM prompt
  std::vector<std::string> threshold_names;
  std::function<CheckResult(const EvidenceList&, const Params&, double z)> evaluate;
};

class PredicateRegistry {
 public:
  // Reads thresholds for every predicate and the uncertainty gate from a
  // predicates.yaml document; every threshold must be present.
  static PredicateRegistry fromDocument(const Json& document, const std::string& source);
  static PredicateRegistry load(const std::string& path);

  const PredicateDefinition* find(const std::string& name) const;
  std::vector<std::string> names() const;
  // Configured thresholds of `name` with `overrides` applied on top.
  Params thresholds(const std::string& name, const Params& overrides) const;
  double uncertaintyZ() const { return z_; }
  CheckResult evaluate(const PredicateDefinition& predicate, const EvidenceList& args, const Params& params) const;

 private:
  std::vector<PredicateDefinition> definitions_;
  std::map<std::string, Params> thresholds_;
  double z_ = 0.0;
};

// The built-in vocabulary, without thresholds (names, arities, meanings).
const std::vector<PredicateDefinition>& builtinPredicates();

}  // namespace grab_tamp::core
