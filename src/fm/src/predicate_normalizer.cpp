#include "grab_tamp/fm/predicate_normalizer.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <set>

namespace grab_tamp::fm {
namespace {

const std::set<std::string> kStopWords = {"a", "an", "the", "of", "to", "is", "be", "can", "it", "its", "and", "that", "with"};

// Lower-case words without punctuation or stop words, sorted and unique.
std::vector<std::string> tokens(const std::string& text) {
  std::set<std::string> words;
  std::string word;
  for (size_t i = 0; i <= text.size(); ++i) {
    const unsigned char c = i < text.size() ? static_cast<unsigned char>(text[i]) : ' ';
    if (std::isalnum(c)) {
      word += static_cast<char>(std::tolower(c));
      continue;
    }
    if (!word.empty() && !kStopWords.count(word)) words.insert(word);
    word.clear();
  }
  return {words.begin(), words.end()};
}

double jaccard(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  std::vector<std::string> common;
  std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(common));
  const size_t all = a.size() + b.size() - common.size();
  return all == 0 ? 0.0 : static_cast<double>(common.size()) / static_cast<double>(all);
}

std::string canonical(const std::string& name) {
  std::string out;
  for (const unsigned char c : name) out += std::isalnum(c) ? static_cast<char>(std::toupper(c)) : '_';
  return out;
}

}  // namespace

std::string toString(const Normalization& n) {
  char confidence[16];
  std::snprintf(confidence, sizeof confidence, "%.2f", n.confidence);
  return n.field + ": '" + n.original + "' -> " + n.predicate + " (" + n.method + ", " + confidence + ")";
}

PredicateNormalizer::PredicateNormalizer(const core::PredicateRegistry& predicates, const core::Json& synonyms,
                                         const std::string& source, double min_similarity)
    : vocabulary_(predicates.names()), min_similarity_(min_similarity) {
  core::Diagnostics diagnostics(source);
  if (!synonyms.is_object()) diagnostics.add("", "must map each predicate to a list of phrases");
  diagnostics.throwIfAny();
  for (auto it = synonyms.begin(); it != synonyms.end(); ++it) {
    if (!predicates.find(it.key())) {
      diagnostics.add(it.key(), "is not a predicate of the vocabulary");
      continue;
    }
    core::FieldReader entry(synonyms, "", diagnostics);
    for (const auto& phrase : entry.stringList(it.key(), true)) phrases_.push_back({it.key(), tokens(phrase)});
  }
  diagnostics.throwIfAny();
  for (const auto& name : vocabulary_) phrases_.push_back({name, tokens(name)});
}

std::optional<Normalization> PredicateNormalizer::map(const std::string& name) const {
  const std::string upper = canonical(name);
  if (std::count(vocabulary_.begin(), vocabulary_.end(), upper))
    return Normalization{"", name, upper, upper == name ? "exact" : "case", 1.0};
  const std::vector<std::string> words = tokens(name);
  const Phrase* best = nullptr;
  double best_score = 0.0;
  for (const auto& phrase : phrases_) {
    const double score = jaccard(words, phrase.tokens);
    if (score > best_score) {
      best_score = score;
      best = &phrase;
    }
  }
  if (!best || best_score < min_similarity_) return std::nullopt;
  return Normalization{"", name, best->predicate, best_score == 1.0 ? "synonym" : "similarity", best_score};
}

std::vector<Normalization> PredicateNormalizer::normalizeSpec(core::Json& spec) const {
  std::vector<Normalization> done;
  const auto rewrite = [&](core::Json& value, const std::string& field) {
    if (!value.is_string()) return;
    const std::string name = value.get<std::string>();
    const auto mapped = map(name);
    if (!mapped || mapped->predicate == name) return;
    value = mapped->predicate;
    done.push_back(*mapped);
    done.back().field = field;
  };
  const auto each = [&](const char* list, auto visit) {
    if (!spec.is_object() || !spec.contains(list) || !spec[list].is_array()) return;
    for (size_t i = 0; i < spec[list].size(); ++i) visit(spec[list][i], core::indexPath(list, i));
  };
  each("roles", [&](core::Json& role, const std::string& path) {
    if (!role.is_object() || !role.contains("unary") || !role["unary"].is_array()) return;
    for (size_t j = 0; j < role["unary"].size(); ++j) {
      core::Json& requirement = role["unary"][j];
      const std::string field = core::indexPath(path + ".unary", j);
      if (requirement.is_object() && requirement.contains("predicate")) rewrite(requirement["predicate"], field + ".predicate");
      else rewrite(requirement, field);
    }
  });
  const auto predicateOf = [&](core::Json& item, const std::string& path) {
    if (item.is_object() && item.contains("predicate")) rewrite(item["predicate"], path + ".predicate");
  };
  each("relations", predicateOf);
  each("constraints", predicateOf);
  return done;
}

}  // namespace grab_tamp::fm
