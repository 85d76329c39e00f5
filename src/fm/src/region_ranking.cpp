#include "grab_tamp/fm/region_ranking.h"

#include <algorithm>

namespace grab_tamp::fm {

RegionPriors RegionPriors::fromDocument(const core::Json& document, const std::string& source) {
  core::Diagnostics diagnostics(source);
  core::FieldReader root(document, "", diagnostics);
  diagnostics.throwIfAny();
  root.rejectUnknownKeys({"default", "categories"});
  RegionPriors priors;
  priors.default_ = root.optionalNumber("default", 0.0);
  const core::Json* categories = root.has("categories") ? &document.at("categories") : nullptr;
  if (!categories || !categories->is_object()) diagnostics.add("categories", "must map categories to {region kind: likelihood}");
  diagnostics.throwIfAny();
  for (auto category = categories->begin(); category != categories->end(); ++category) {
    const std::string path = core::childPath("categories", category.key());
    if (!category.value().is_object()) {
      diagnostics.add(path, "must map region kinds to likelihoods");
      continue;
    }
    for (auto kind = category.value().begin(); kind != category.value().end(); ++kind) {
      const bool valid = kind.value().is_number() && kind.value().get<double>() >= 0 && kind.value().get<double>() <= 1;
      if (!valid) diagnostics.add(core::childPath(path, kind.key()), "must be a likelihood in [0, 1]");
      else priors.table_[category.key()][kind.key()] = kind.value().get<double>();
    }
  }
  diagnostics.throwIfAny();
  return priors;
}

RegionPriors RegionPriors::load(const std::string& path) { return fromDocument(core::loadDocument(path), path); }

double RegionPriors::likelihood(const std::string& category, const std::string& region_kind) const {
  const auto row = table_.find(category);
  if (row == table_.end()) return default_;
  const auto cell = row->second.find(region_kind);
  return cell == row->second.end() ? default_ : cell->second;
}

std::vector<std::string> RegionPriors::rank(const core::TaskSpec& spec, const std::vector<RegionInfo>& regions) const {
  std::vector<std::pair<double, size_t>> scored;
  for (size_t i = 0; i < regions.size(); ++i) {
    if (regions[i].kind == "surface") continue;
    double score = 0.0;
    for (const auto& role : spec.roles)
      for (const auto& category : role.categories) score += role.cardinality * likelihood(category, regions[i].kind);
    scored.emplace_back(-score, i);
  }
  std::stable_sort(scored.begin(), scored.end());
  std::vector<std::string> order;
  for (const auto& [score, index] : scored) order.push_back(regions[index].id);
  return order;
}

}  // namespace grab_tamp::fm
