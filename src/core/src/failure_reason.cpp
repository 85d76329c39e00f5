#include "grab_tamp/core/failure_reason.h"

#include <algorithm>
#include <numeric>

#include "grab_tamp/core/text.h"

namespace grab_tamp::core {

const char* reasonKindName(ReasonKind kind) {
  switch (kind) {
    case ReasonKind::NoSemanticCandidate: return "no_semantic_candidate";
    case ReasonKind::UnaryCheckFailed: return "unary_check_failed";
    case ReasonKind::RelationUnsatisfied: return "relation_unsatisfied";
    case ReasonKind::AssignmentConflict: return "assignment_conflict";
    case ReasonKind::SearchBudgetExhausted: return "search_budget_exhausted";
  }
  return "assignment_conflict";
}

std::string FailureReason::text() const {
  std::string text;
  for (const auto& item : items) text += (text.empty() ? "" : "\n") + item.text;
  return text;
}

std::vector<std::string> FailureReason::unresolvedRoles() const {
  std::vector<std::string> roles;
  for (const auto& item : items) {
    for (const auto& role : item.roles) {
      if (std::find(roles.begin(), roles.end(), role) == roles.end()) roles.push_back(role);
    }
  }
  return roles;
}

namespace {

// Shown to have no assignment: a search stopped by its node limit shows nothing.
bool unsolvable(const GroundingProblem& problem, const std::vector<int>& subset, uint64_t max_nodes) {
  const GroundingSearch search = groundRoles(problem, SearchMode::First, {1, max_nodes}, &subset);
  return search.count == 0 && !search.out_of_nodes;
}

// Visits subsets of {0..n-1} of size k in lexicographic order until `visit` returns true.
template <typename Visit>
bool forEachSubset(int n, int k, Visit visit) {
  std::vector<int> subset(k);
  std::iota(subset.begin(), subset.end(), 0);
  while (true) {
    if (visit(subset)) return true;
    int i = k - 1;
    while (i >= 0 && subset[i] == n - k + i) --i;
    if (i < 0) return false;
    ++subset[i];
    for (int j = i + 1; j < k; ++j) subset[j] = subset[j - 1] + 1;
  }
}

std::vector<int> deletionCore(const GroundingProblem& problem, uint64_t max_nodes) {
  std::vector<int> core(problem.task.instances.size());
  std::iota(core.begin(), core.end(), 0);
  for (size_t i = 0; i < core.size();) {
    std::vector<int> without = core;
    without.erase(without.begin() + static_cast<long>(i));
    if (unsolvable(problem, without, max_nodes)) {
      core = std::move(without);
    } else {
      ++i;
    }
  }
  return core;
}

void explainSemantic(const GroundingProblem& problem, const FailureReasonSettings& settings, FailureReason& reason) {
  const std::string where = settings.uninspected_regions.empty()
                                ? "none was found in any region"
                                : "it may still be hidden in an uninspected region (" +
                                      joined(settings.uninspected_regions) + ")";
  for (size_t r = 0; r < problem.spec.roles.size(); ++r) {
    const Role& role = problem.spec.roles[r];
    if (!problem.verification.roles[r].semantic.empty()) continue;
    reason.items.push_back({ReasonKind::NoSemanticCandidate, {role.id},
                            "role '" + role.id + "': no observed object is a " + joined(role.categories, " or ") +
                                "; " + where});
  }
}

void explainUnary(const GroundingProblem& problem, FailureReason& reason) {
  for (size_t r = 0; r < problem.spec.roles.size(); ++r) {
    const RoleCandidates& candidates = problem.verification.roles[r];
    if (candidates.semantic.empty() || !candidates.verified.empty()) continue;
    std::string text = "role '" + problem.spec.roles[r].id + "': all " + std::to_string(candidates.semantic.size()) +
                       " semantic candidates fail a unary check, or a relation whatever it would measure:";
    for (const auto& rejection : candidates.rejections) {
      text += "\n  - " + joined(rejection.objects, " with ") + ": " + rejection.predicate + " " +
              truthName(rejection.result.truth) + ": " + rejection.result.detail;
    }
    reason.items.push_back({ReasonKind::UnaryCheckFailed, {problem.spec.roles[r].id}, text});
  }
}

void explainRelations(const GroundingProblem& problem, FailureReason& reason) {
  for (size_t i = 0; i < problem.spec.relations.size(); ++i) {
    const Relation& relation = problem.spec.relations[i];
    const RelationTable& table = problem.verification.relations[i];
    if (!table.checked || table.satisfied > 0 || table.rows == 0 || table.cols == 0) continue;
    std::string text = "relation " + relation.predicate + "(" + relation.role_a + ", " + relation.role_b +
                       "): no candidate pair satisfies it (" + std::to_string(table.rows * table.cols) +
                       " pairs: " + std::to_string(table.violated) + " violated, " + std::to_string(table.unknown) +
                       " unknown)";
    if (table.closest_failure) {
      const CheckRecord& closest = *table.closest_failure;
      text += "; closest: " + joined(closest.objects, " with ") + ": " + closest.result.detail;
    }
    reason.items.push_back({ReasonKind::RelationUnsatisfied, {relation.role_a, relation.role_b}, text});
  }
}

std::string describeConflict(const GroundingProblem& problem, const std::vector<int>& core) {
  const auto& task = problem.task;
  std::vector<std::string> ids, constraints;
  for (int i : core) ids.push_back(task.instances[i].id);
  const auto inCore = [&](int i) { return std::find(core.begin(), core.end(), i) != core.end(); };
  for (const auto& relation : task.relations) {
    if (inCore(relation.a) && inCore(relation.b)) {
      constraints.push_back(problem.spec.relations[relation.relation].predicate + "(" + task.instances[relation.a].id +
                            ", " + task.instances[relation.b].id + ")");
    }
  }
  for (size_t a = 0; a < core.size(); ++a) {
    for (size_t b = a + 1; b < core.size(); ++b) {
      const ShareRule rule = task.share[core[a]][core[b]];
      if (rule == ShareRule::MayShare) continue;
      constraints.push_back(std::string(rule == ShareRule::Distinct ? "distinct" : "reuse") + "(" +
                            task.instances[core[a]].id + ", " + task.instances[core[b]].id + ")");
    }
  }
  for (const auto& set : task.set_constraints) {
    if (std::all_of(set.instances.begin(), set.instances.end(), inCore)) {
      std::vector<std::string> members;
      for (int i : set.instances) members.push_back(task.instances[i].id);
      constraints.push_back(problem.spec.constraints[set.constraint].predicate + "(" + joined(members) + ")");
    }
  }
  std::string candidates;
  std::vector<int> seen_roles;
  for (int i : core) {
    const int role = task.instances[i].role;
    if (std::find(seen_roles.begin(), seen_roles.end(), role) != seen_roles.end()) continue;
    seen_roles.push_back(role);
    std::vector<std::string> objects;
    for (int o : problem.verification.roles[role].verified) objects.push_back(problem.graph.objects()[o].id);
    candidates += (candidates.empty() ? "" : "; ") + problem.spec.roles[role].id + ": {" + joined(objects) + "}";
  }
  return "role instances " + joined(ids) + " cannot be assigned together under " + joined(constraints) +
         " (verified candidates " + candidates + ")";
}

}  // namespace

std::vector<int> smallestConflict(const GroundingProblem& problem, size_t budget, bool& is_smallest,
                                  uint64_t max_search_nodes) {
  const int n = static_cast<int>(problem.task.instances.size());
  is_smallest = true;
  size_t searches = 0;
  bool over_budget = false;
  std::vector<int> found;
  for (int k = 1; k <= n && !over_budget; ++k) {
    const bool hit = forEachSubset(n, k, [&](const std::vector<int>& subset) {
      over_budget = ++searches > budget;
      if (over_budget || !unsolvable(problem, subset, max_search_nodes)) return over_budget;
      found = subset;
      return true;
    });
    if (hit && !over_budget) return found;
  }
  if (!over_budget) return {};  // every subset, the whole set included, has an assignment
  std::vector<int> all(problem.task.instances.size());
  std::iota(all.begin(), all.end(), 0);
  if (!unsolvable(problem, all, max_search_nodes)) return {};
  is_smallest = false;
  return deletionCore(problem, max_search_nodes);
}

FailureReason groundingFailureReason(const GroundingProblem& problem, const FailureReasonSettings& settings,
                                     const GroundingSearch& search) {
  FailureReason reason;
  explainSemantic(problem, settings, reason);
  explainUnary(problem, reason);
  explainRelations(problem, reason);
  if (search.out_of_nodes) {
    std::vector<std::string> ids;
    for (const auto& instance : problem.task.instances) ids.push_back(instance.id);
    reason.items.push_back({ReasonKind::SearchBudgetExhausted, ids,
                            "the assignment search tried " + std::to_string(search.nodes) +
                                " assignments, its budget (search.max_nodes), and neither found a complete one nor ruled one out"});
    return reason;
  }
  std::vector<int> core = smallestConflict(problem, settings.conflict_search_budget, reason.conflict_is_smallest,
                                           settings.max_search_nodes);
  // A one-instance core is an empty candidate set, already explained above.
  if (core.size() >= 2) {
    std::vector<std::string> ids;
    for (int i : core) ids.push_back(problem.task.instances[i].id);
    std::string text = describeConflict(problem, core);
    if (!reason.conflict_is_smallest) text += " [irreducible; the search budget did not allow proving it smallest]";
    reason.items.push_back({ReasonKind::AssignmentConflict, ids, text});
  }
  return reason;
}

}  // namespace grab_tamp::core
