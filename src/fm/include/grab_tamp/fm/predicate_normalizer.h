#pragma once
// Relation normalization: free-form predicate names from an FM ("fits
// inside", "long enough to reach the bottom") mapped onto the vocabulary by
// exact name, a synonyms table, or token similarity. Unmappable names are
// left as they are, so that the spec validation rejects them and lists the
// vocabulary.
#include <optional>
#include <string>
#include <vector>

#include "grab_tamp/core/predicates.h"

namespace grab_tamp::fm {

struct Normalization {
  std::string field;      // JSON path, e.g. relations[2].predicate
  std::string original;
  std::string predicate;  // the vocabulary name it was mapped to
  std::string method;     // exact, synonym or similarity
  double confidence = 1.0;
};
std::string toString(const Normalization& normalization);

class PredicateNormalizer {
 public:
  // `synonyms`: {PREDICATE: [phrase, ...]} (config/fm/predicate_synonyms.yaml).
  PredicateNormalizer(const core::PredicateRegistry& predicates, const core::Json& synonyms, const std::string& source,
                      double min_similarity);

  std::optional<Normalization> map(const std::string& name) const;
  // Rewrites every predicate name of a spec document in place; returns what it mapped.
  std::vector<Normalization> normalizeSpec(core::Json& spec) const;

 private:
  struct Phrase {
    std::string predicate;
    std::vector<std::string> tokens;  // sorted, unique
  };
  std::vector<std::string> vocabulary_;
  std::vector<Phrase> phrases_;
  double min_similarity_;
};

}  // namespace grab_tamp::fm
