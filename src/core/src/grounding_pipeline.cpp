#include "grab_tamp/core/grounding_pipeline.h"

namespace grab_tamp::core {
namespace {

std::vector<std::pair<std::string, std::string>> namedGrounding(const ExpandedTask& task, const ObservedGraph& graph,
                                                                 const std::vector<int>& objects) {
  std::vector<std::pair<std::string, std::string>> named;
  for (size_t i = 0; i < objects.size(); ++i) named.emplace_back(task.instances[i].id, graph.objects()[objects[i]].id);
  return named;
}

Json groundingToJson(const std::vector<std::pair<std::string, std::string>>& grounding) {
  Json object = Json::object();
  for (const auto& [instance, id] : grounding) object[instance] = id;
  return object;
}

std::vector<std::string> objectIds(const ObservedGraph& graph, const std::vector<int>& indices) {
  std::vector<std::string> ids;
  for (int o : indices) ids.push_back(graph.objects()[o].id);
  return ids;
}

}  // namespace

GroundingSettings GroundingSettings::fromDocument(const Json& document, const std::string& source) {
  Diagnostics diagnostics(source);
  FieldReader root(document, "", diagnostics);
  diagnostics.throwIfAny();
  root.rejectUnknownKeys({"semantic", "selection", "search", "failure_reason"});
  GroundingSettings settings;
  readSection(root, "semantic", {"min_detection_score"}, [&](const FieldReader& section) {
    settings.verification.min_detection_score = numberInRange(section, "min_detection_score", 0, 1);
  });
  readSection(root, "selection", {"confidence_weight", "margin_weight"}, [&](const FieldReader& section) {
    settings.selection.confidence = numberInRange(section, "confidence_weight", 0, 1e6);
    settings.selection.margin = numberInRange(section, "margin_weight", 0, 1e6);
  });
  readSection(root, "search", {"max_enumerated", "max_nodes"}, [&](const FieldReader& section) {
    settings.max_enumerated = static_cast<uint64_t>(numberInRange(section, "max_enumerated", 1, 1e15));
    settings.max_search_nodes = static_cast<uint64_t>(numberInRange(section, "max_nodes", 1, 1e15));
  });
  readSection(root, "failure_reason", {"conflict_search_budget"}, [&](const FieldReader& section) {
    const double budget = numberInRange(section, "conflict_search_budget", 0, 1e15);
    settings.conflict_search_budget = static_cast<size_t>(budget);
  });
  diagnostics.throwIfAny();
  return settings;
}

GroundingSettings GroundingSettings::load(const std::string& path) { return fromDocument(loadDocument(path), path); }

GroundingOutcome groundTask(const TaskSpec& spec, const ObservedGraph& graph, const PredicateRegistry& predicates,
                            const GroundingSettings& settings, VerificationLevel level, bool list_all) {
  GroundingOutcome outcome;
  outcome.level = level;
  const ExpandedTask task = expandRoles(spec);
  outcome.verification = verifyCandidates(spec, graph, predicates, level, settings.verification);
  const GroundingProblem problem{spec, task, outcome.verification, graph, predicates};
  GroundingSearch search = groundRoles(problem, SearchMode::All, {settings.max_enumerated, settings.max_search_nodes});
  outcome.checks = outcome.verification.checks;
  outcome.checks.set_level += search.set_checks;
  outcome.count = search.count;
  outcome.count_complete = search.complete;
  outcome.search_nodes = search.nodes;
  outcome.sufficient = search.count > 0;
  if (outcome.sufficient) {
    outcome.selected = selectGrounding(problem, search.solutions, settings.selection);
    outcome.grounding = namedGrounding(task, graph, outcome.selected.objects);
    if (list_all) {
      for (const auto& solution : search.solutions) outcome.all_groundings.push_back(namedGrounding(task, graph, solution));
    }
    return outcome;
  }
  outcome.reason = groundingFailureReason(
      problem, {settings.conflict_search_budget, settings.max_search_nodes, graph.uninspectedRegions()}, search);
  return outcome;
}

Json outcomeToJson(const TaskSpec& spec, const ObservedGraph& graph, const GroundingOutcome& outcome) {
  Json candidates = Json::object();
  for (size_t r = 0; r < spec.roles.size(); ++r) {
    const RoleCandidates& role = outcome.verification.roles[r];
    Json rejected = Json::array();
    for (const auto& rejection : role.rejections) {
      rejected.push_back({{"object", rejection.objects.front()}, {"predicate", rejection.predicate},
                          {"result", truthName(rejection.result.truth)}, {"detail", rejection.result.detail}});
    }
    candidates[spec.roles[r].id] = {{"semantic", objectIds(graph, role.semantic)},
                                    {"verified", objectIds(graph, role.verified)},
                                    {"rejected", rejected}};
  }
  const CheckCounts& checks = outcome.checks;
  Json result{{"sufficient", outcome.sufficient},
              {"level", levelName(outcome.level)},
              {"grounding", outcome.sufficient ? groundingToJson(outcome.grounding) : Json(nullptr)},
              {"groundings_found", outcome.count},
              {"groundings_complete", outcome.count_complete},
              {"candidates", candidates},
              {"checks", {{"semantic", checks.semantic}, {"unary", checks.unary}, {"binary", checks.binary},
                          {"set_level", checks.set_level}, {"search_nodes", outcome.search_nodes}}}};
  if (outcome.sufficient) {
    result["selection"] = {{"score", outcome.selected.score}, {"confidence", outcome.selected.confidence},
                           {"margin", outcome.selected.margin}};
    result["reason"] = nullptr;
  } else {
    Json items = Json::array();
    for (const auto& item : outcome.reason.items) {
      items.push_back({{"kind", reasonKindName(item.kind)}, {"roles", item.roles}, {"text", item.text}});
    }
    result["reason"] = {{"text", outcome.reason.text()}, {"items", items},
                        {"unresolved_roles", outcome.reason.unresolvedRoles()}};
  }
  if (!outcome.all_groundings.empty()) {
    Json all = Json::array();
    for (const auto& grounding : outcome.all_groundings) all.push_back(groundingToJson(grounding));
    result["groundings"] = all;
  }
  return result;
}

}  // namespace grab_tamp::core
