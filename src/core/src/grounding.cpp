#include "grab_tamp/core/grounding.h"

#include <algorithm>

namespace grab_tamp::core {
namespace {

using Word = uint64_t;

struct BinaryArc {        // constraint on `other` once this variable is assigned
  int other;              // variable index
  const RelationTable* table;
  bool this_is_row;       // this variable is role_a of the relation
};

struct ShareArc {
  int other;
  ShareRule rule;
};

struct Variable {
  int instance;
  int role;
  const std::vector<int>* candidates;  // object indices (the role's verified candidates)
  size_t offset = 0, words = 0;        // the domain's bits in the flat domain vector
  std::vector<BinaryArc> binary;
  std::vector<ShareArc> share;
  std::vector<int> set_constraints;    // indices into Solver::sets_
};

bool evaluateSet(const GroundingProblem& problem, const InstanceSetConstraint& set, const std::vector<int>& objects,
                 size_t& checks) {
  EvidenceList args;
  for (int instance : set.instances) args.push_back(&problem.graph.objects()[objects[instance]]);
  const auto& constraint = problem.spec.constraints[set.constraint];
  const PredicateDefinition& predicate = *problem.predicates.find(constraint.predicate);
  ++checks;
  return problem.predicates.evaluate(predicate, args, problem.predicates.thresholds(predicate.name, constraint.params))
             .truth == Truth::Satisfied;
}

class Solver {
 public:
  Solver(const GroundingProblem& problem, SearchMode mode, const SearchLimits& limits, const std::vector<int>* subset)
      : problem_(problem), mode_(mode), limits_(limits), checks_sets_(problem.verification.level == VerificationLevel::Binary) {
    const size_t n = problem.task.instances.size();
    variable_of_.assign(n, -1);
    for (size_t i = 0; i < n; ++i) {
      if (!subset || std::find(subset->begin(), subset->end(), static_cast<int>(i)) != subset->end()) {
        variable_of_[i] = static_cast<int>(variables_.size());
        const int role = problem.task.instances[i].role;
        variables_.push_back({static_cast<int>(i), role, &problem.verification.roles[role].verified, 0, 0, {}, {}, {}});
      }
    }
    buildPositions();
    buildDomains();
    buildArcs();
    assignment_.assign(n, -1);
  }

  GroundingSearch run() {
    search(0);
    result_.complete = !stopped_;
    return std::move(result_);
  }

 private:
  void buildPositions() {
    const size_t objects = problem_.graph.objects().size();
    position_.assign(problem_.spec.roles.size(), std::vector<int>(objects, -1));
    for (size_t r = 0; r < problem_.spec.roles.size(); ++r) {
      const auto& verified = problem_.verification.roles[r].verified;
      for (size_t c = 0; c < verified.size(); ++c) position_[r][verified[c]] = static_cast<int>(c);
    }
  }

  void buildDomains() {
    size_t offset = 0;
    for (auto& variable : variables_) {
      variable.offset = offset;
      variable.words = (variable.candidates->size() + 63) / 64;
      offset += variable.words;
    }
    domains_.assign(offset, 0);
    for (auto& variable : variables_) {
      for (size_t c = 0; c < variable.candidates->size(); ++c) setBit(variable, c);
    }
  }

  void buildArcs() {
    for (const auto& relation : problem_.task.relations) {
      const RelationTable& table = problem_.verification.relations[relation.relation];
      const int va = variable_of_[relation.a], vb = variable_of_[relation.b];
      if (va < 0 || vb < 0 || !table.checked) continue;
      variables_[va].binary.push_back({vb, &table, true});
      variables_[vb].binary.push_back({va, &table, false});
    }
    for (auto& variable : variables_) {
      for (auto& other : variables_) {
        if (&other == &variable) continue;
        const ShareRule rule = problem_.task.share[variable.instance][other.instance];
        if (rule != ShareRule::MayShare) variable.share.push_back({static_cast<int>(&other - variables_.data()), rule});
      }
    }
    if (!checks_sets_) return;
    for (size_t s = 0; s < problem_.task.set_constraints.size(); ++s) {
      const auto& instances = problem_.task.set_constraints[s].instances;
      if (std::any_of(instances.begin(), instances.end(), [&](int i) { return variable_of_[i] < 0; })) continue;
      sets_.push_back(&problem_.task.set_constraints[s]);
      for (int i : instances) variables_[variable_of_[i]].set_constraints.push_back(static_cast<int>(sets_.size() - 1));
    }
  }

  bool testBit(const Variable& v, size_t c) const { return (domains_[v.offset + c / 64] >> (c % 64)) & 1U; }
  void setBit(const Variable& v, size_t c) { domains_[v.offset + c / 64] |= Word{1} << (c % 64); }
  void clearBit(const Variable& v, size_t c) { domains_[v.offset + c / 64] &= ~(Word{1} << (c % 64)); }

  size_t domainSize(const Variable& v) const {
    size_t count = 0;
    for (size_t w = 0; w < v.words; ++w) count += static_cast<size_t>(__builtin_popcountll(domains_[v.offset + w]));
    return count;
  }

  bool domainEmpty(const Variable& v) const {
    for (size_t w = 0; w < v.words; ++w) {
      if (domains_[v.offset + w]) return false;
    }
    return true;
  }

  // Minimum remaining values; ties go to the most constrained, then the first.
  int chooseVariable() const {
    int best = -1;
    size_t best_size = 0, best_degree = 0;
    for (size_t i = 0; i < variables_.size(); ++i) {
      const Variable& v = variables_[i];
      if (assignment_[v.instance] >= 0) continue;
      const size_t size = domainSize(v);
      const size_t degree = v.binary.size() + v.set_constraints.size();
      if (best < 0 || size < best_size || (size == best_size && degree > best_degree)) {
        best = static_cast<int>(i);
        best_size = size;
        best_degree = degree;
      }
    }
    return best;
  }

  bool unassigned(int variable) const { return assignment_[variables_[variable].instance] < 0; }

  // Prunes the domains of unassigned neighbours of `v`, now holding candidate
  // `c`; false when some domain becomes empty.
  bool forwardCheck(const Variable& v, size_t c) {
    const int object = (*v.candidates)[c];
    for (const BinaryArc& arc : v.binary) {
      if (!unassigned(arc.other)) continue;
      Variable& other = variables_[arc.other];
      const RelationTable& table = *arc.table;
      if (arc.this_is_row) {
        const Word* row = &table.allowed[c * table.words_per_row];
        for (size_t w = 0; w < other.words; ++w) domains_[other.offset + w] &= row[w];
      } else {
        for (size_t oc = 0; oc < other.candidates->size(); ++oc) {
          if (testBit(other, oc) && !table.allows(oc, c)) clearBit(other, oc);
        }
      }
      if (domainEmpty(other)) return false;
    }
    for (const ShareArc& arc : v.share) {
      if (!unassigned(arc.other)) continue;
      Variable& other = variables_[arc.other];
      const int position = position_[other.role][object];
      if (arc.rule == ShareRule::Distinct) {
        if (position >= 0) clearBit(other, static_cast<size_t>(position));
      } else {
        const bool keep = position >= 0 && testBit(other, static_cast<size_t>(position));
        std::fill(domains_.begin() + other.offset, domains_.begin() + other.offset + other.words, 0);
        if (keep) setBit(other, static_cast<size_t>(position));
      }
      if (domainEmpty(other)) return false;
    }
    for (int s : v.set_constraints) {
      if (!checkSet(*sets_[s])) return false;
    }
    return true;
  }

  // A set constraint is evaluated once complete, and prunes its last open variable.
  bool checkSet(const InstanceSetConstraint& set) {
    int open = -1;
    for (int instance : set.instances) {
      if (assignment_[instance] >= 0) continue;
      if (open >= 0) return true;
      open = instance;
    }
    if (open < 0) return evaluateSet(problem_, set, assignment_, result_.set_checks);
    Variable& last = variables_[variable_of_[open]];
    for (size_t c = 0; c < last.candidates->size(); ++c) {
      if (!testBit(last, c)) continue;
      assignment_[open] = (*last.candidates)[c];
      if (!evaluateSet(problem_, set, assignment_, result_.set_checks)) clearBit(last, c);
    }
    assignment_[open] = -1;
    return !domainEmpty(last);
  }

  void search(size_t depth) {
    if (depth == variables_.size()) {
      recordSolution();
      return;
    }
    const int chosen = chooseVariable();
    const Variable& v = variables_[chosen];
    const std::vector<Word> saved(domains_);
    for (size_t c = 0; c < v.candidates->size() && !stopped_; ++c) {
      if (!testBit(v, c)) continue;
      if (limits_.nodes > 0 && result_.nodes >= limits_.nodes) {
        stopped_ = result_.out_of_nodes = true;
        break;
      }
      ++result_.nodes;
      assignment_[v.instance] = (*v.candidates)[c];
      if (forwardCheck(v, c)) search(depth + 1);
      assignment_[v.instance] = -1;
      domains_ = saved;
    }
  }

  void recordSolution() {
    ++result_.count;
    if (mode_ != SearchMode::Count) result_.solutions.push_back(assignment_);
    const bool reached_limit = limits_.solutions > 0 && result_.count >= limits_.solutions;
    if (mode_ == SearchMode::First || reached_limit) stopped_ = true;
  }

  const GroundingProblem& problem_;
  SearchMode mode_;
  SearchLimits limits_;
  bool checks_sets_;
  std::vector<Variable> variables_;
  std::vector<int> variable_of_;             // instance -> variable, -1 outside the subset
  std::vector<std::vector<int>> position_;   // role x object -> candidate position, -1 when not a candidate
  std::vector<Word> domains_;
  std::vector<const InstanceSetConstraint*> sets_;
  std::vector<int> assignment_;              // instance -> object, -1 unassigned
  GroundingSearch result_;
  bool stopped_ = false;
};

}  // namespace

GroundingSearch groundRoles(const GroundingProblem& problem, SearchMode mode, const SearchLimits& limits,
                            const std::vector<int>* subset) {
  return Solver(problem, mode, limits, subset).run();
}

bool satisfiesAll(const GroundingProblem& problem, const std::vector<int>& objects) {
  const auto& task = problem.task;
  std::vector<int> position(objects.size());
  for (size_t i = 0; i < objects.size(); ++i) {
    position[i] = problem.verification.roles[task.instances[i].role].positionOf(objects[i]);
    if (position[i] < 0) return false;
  }
  for (const auto& relation : task.relations) {
    const RelationTable& table = problem.verification.relations[relation.relation];
    if (!table.allows(position[relation.a], position[relation.b])) return false;
  }
  for (size_t a = 0; a < objects.size(); ++a) {
    for (size_t b = a + 1; b < objects.size(); ++b) {
      const ShareRule rule = task.share[a][b];
      if (rule == ShareRule::Distinct && objects[a] == objects[b]) return false;
      if (rule == ShareRule::MustShare && objects[a] != objects[b]) return false;
    }
  }
  if (problem.verification.level != VerificationLevel::Binary) return true;
  size_t checks = 0;
  return std::all_of(task.set_constraints.begin(), task.set_constraints.end(),
                     [&](const InstanceSetConstraint& set) { return evaluateSet(problem, set, objects, checks); });
}

}  // namespace grab_tamp::core
