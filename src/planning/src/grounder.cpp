#include "grab_tamp/planning/grounder.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <unordered_map>
#include <unordered_set>

namespace grab_tamp::planning {
namespace {

using AtomKey = std::vector<int>;  // predicate, then object indices

struct KeyHash {
  size_t operator()(const std::vector<int>& key) const {
    size_t hash = key.size();
    for (int value : key) hash ^= static_cast<size_t>(value) + 0x9e3779b97f4a7c15ULL + (hash << 6) + (hash >> 2);
    return hash;
  }
};

struct Term {
  bool variable = false;
  int index = 0;  // parameter or object index
};

struct CompiledLiteral {
  int predicate = -1;  // -1 for equality
  std::vector<Term> args;
  bool negated = false;
};

struct CompiledAction {
  std::vector<std::vector<int>> candidates;      // objects per parameter
  std::vector<CompiledLiteral> pre, add, del;
  std::vector<std::vector<int>> checks_at_depth;  // precondition indices fully bound once parameter d is
  std::vector<int> ground_checks;                 // preconditions without variables
};

class Grounder {
 public:
  Grounder(const Domain& domain, const Problem& problem, const Deadline& deadline = Deadline())
      : domain_(domain), problem_(problem), deadline_(deadline) {
    objects_ = allObjects(domain, problem);
    for (size_t i = 0; i < objects_.size(); ++i) object_index_[objects_[i].name] = static_cast<int>(i);
    for (size_t i = 0; i < domain.predicates.size(); ++i) predicate_index_[domain.predicates[i].name] = static_cast<int>(i);
    fluent_.assign(domain.predicates.size(), false);
    for (const auto& action : domain.actions) {
      for (const auto& literal : action.add) fluent_[predicate_index_.at(literal.predicate)] = true;
      for (const auto& literal : action.del) fluent_[predicate_index_.at(literal.predicate)] = true;
    }
    for (const auto& action : domain.actions) actions_.push_back(compile(action));
    for (const auto& atom : problem.init) {
      const int id = internAtom(groundKey(atom));
      in_init_[id] = true;
      reachable_[id] = true;
    }
  }

  void explore() {
    bool grew = true;
    while (grew) {
      grew = false;
      for (size_t a = 0; a < actions_.size(); ++a) grew |= instantiate(static_cast<int>(a));
    }
  }

  std::set<std::string> reachableAtomNames() const {
    std::set<std::string> names;
    for (size_t id = 0; id < atoms_.size(); ++id)
      if (reachable_[id]) names.insert(atomName(atoms_[id]));
    return names;
  }

  Task buildTask() const {
    Task task;
    for (const auto& action : domain_.actions) task.actions.push_back(action.name);
    for (const auto& object : objects_) task.objects.push_back(object.name);
    std::vector<int> fact_of_atom = numberFacts(task);
    Negations negations;
    for (const auto& [key, binding] : bindings_) addOperator(key[0], binding, fact_of_atom, task, negations);
    for (size_t id = 0; id < atoms_.size(); ++id)
      if (in_init_[id] && fact_of_atom[id] >= 0) task.init.push_back(fact_of_atom[id]);
    for (const auto& literal : problem_.goal) addGoal(literal, fact_of_atom, task, negations);
    compileNegations(negations, task);
    return task;
  }

 private:
  CompiledAction compile(const ActionSchema& action) {
    CompiledAction compiled;
    std::map<std::string, int> parameter;
    for (size_t i = 0; i < action.parameters.size(); ++i) {
      parameter[action.parameters[i].name] = static_cast<int>(i);
      std::vector<int> candidates;
      for (size_t o = 0; o < objects_.size(); ++o)
        if (domain_.isSubtype(objects_[o].type, action.parameters[i].type)) candidates.push_back(static_cast<int>(o));
      compiled.candidates.push_back(candidates);
    }
    const auto compileLiteral = [&](const Literal& literal) {
      CompiledLiteral out;
      out.predicate = literal.isEquality() ? -1 : predicate_index_.at(literal.predicate);
      out.negated = literal.negated;
      for (const auto& arg : literal.args) {
        const auto variable = parameter.find(arg);
        out.args.push_back(variable != parameter.end() ? Term{true, variable->second} : Term{false, object_index_.at(arg)});
      }
      return out;
    };
    compiled.checks_at_depth.resize(action.parameters.size());
    for (const auto& literal : action.precondition) {
      compiled.pre.push_back(compileLiteral(literal));
      int last = -1;
      for (const auto& term : compiled.pre.back().args)
        if (term.variable) last = std::max(last, term.index);
      const int index = static_cast<int>(compiled.pre.size()) - 1;
      (last < 0 ? compiled.ground_checks : compiled.checks_at_depth[last]).push_back(index);
    }
    for (const auto& literal : action.add) compiled.add.push_back(compileLiteral(literal));
    for (const auto& literal : action.del) compiled.del.push_back(compileLiteral(literal));
    return compiled;
  }

  // Enumerates every binding of action `a` that the reachable atoms allow;
  // returns whether a new atom became reachable.
  bool instantiate(int a) {
    const CompiledAction& action = actions_[a];
    for (int check : action.ground_checks)
      if (!holdsRelaxed(action.pre[check], {})) return false;
    std::vector<int> binding(action.candidates.size());
    bool grew = false;
    bind(a, 0, binding, grew);
    return grew;
  }

  void bind(int a, size_t depth, std::vector<int>& binding, bool& grew) {
    const CompiledAction& action = actions_[a];
    if (depth == binding.size()) return record(a, binding, grew);
    for (int object : action.candidates[depth]) {
      if (deadline_.passed()) throw DeadlinePassed("grounding");
      binding[depth] = object;
      bool ok = true;
      for (int check : action.checks_at_depth[depth]) {
        if (!holdsRelaxed(action.pre[check], binding)) {
          ok = false;
          break;
        }
      }
      if (ok) bind(a, depth + 1, binding, grew);
    }
  }

  void record(int a, const std::vector<int>& binding, bool& grew) {
    AtomKey key{a};
    key.insert(key.end(), binding.begin(), binding.end());
    if (!bindings_.emplace(key, binding).second) return;
    for (const auto& literal : actions_[a].add) {
      const int id = internAtom(substitute(literal, binding));
      if (!reachable_[id]) {
        reachable_[id] = true;
        grew = true;
      }
    }
  }

  // The relaxed test: negative preconditions on fluents are assumed to hold.
  bool holdsRelaxed(const CompiledLiteral& literal, const std::vector<int>& binding) const {
    if (literal.predicate < 0) {
      const bool equal = value(literal.args[0], binding) == value(literal.args[1], binding);
      return equal != literal.negated;
    }
    const int id = findAtom(substitute(literal, binding));
    if (!fluent_[literal.predicate]) return (id >= 0 && in_init_[id]) != literal.negated;
    return literal.negated || (id >= 0 && reachable_[id]);
  }

  static int value(const Term& term, const std::vector<int>& binding) { return term.variable ? binding[term.index] : term.index; }

  static AtomKey substitute(const CompiledLiteral& literal, const std::vector<int>& binding) {
    AtomKey key{literal.predicate};
    for (const auto& term : literal.args) key.push_back(value(term, binding));
    return key;
  }

  AtomKey groundKey(const Literal& literal) const {
    AtomKey key{predicate_index_.at(literal.predicate)};
    for (const auto& arg : literal.args) key.push_back(object_index_.at(arg));
    return key;
  }

  int findAtom(const AtomKey& key) const {
    const auto found = atom_ids_.find(key);
    return found == atom_ids_.end() ? -1 : found->second;
  }

  int internAtom(const AtomKey& key) {
    const auto [it, inserted] = atom_ids_.emplace(key, static_cast<int>(atoms_.size()));
    if (inserted) {
      atoms_.push_back(key);
      reachable_.push_back(false);
      in_init_.push_back(false);
    }
    return it->second;
  }

  std::string atomName(const AtomKey& key) const {
    std::string name = "(" + domain_.predicates[key[0]].name;
    for (size_t i = 1; i < key.size(); ++i) name += " " + objects_[key[i]].name;
    return name + ")";
  }

  // Fact ids for the reachable fluent atoms, in (predicate, arguments) order.
  std::vector<int> numberFacts(Task& task) const {
    std::vector<int> order;
    for (size_t id = 0; id < atoms_.size(); ++id)
      if (reachable_[id] && fluent_[atoms_[id][0]]) order.push_back(static_cast<int>(id));
    std::sort(order.begin(), order.end(), [&](int a, int b) { return atoms_[a] < atoms_[b]; });
    std::vector<int> fact_of_atom(atoms_.size(), -1);
    for (int id : order) {
      fact_of_atom[id] = task.numFacts();
      task.facts.push_back(atomName(atoms_[id]));
    }
    return fact_of_atom;
  }

  // The negative preconditions of each operator and the negative goals,
  // until compileNegations turns them into complement facts.
  struct Negations {
    std::vector<std::vector<FactId>> preconditions;  // per operator
    std::vector<FactId> goal;
  };

  void addOperator(int a, const std::vector<int>& binding, const std::vector<int>& fact_of_atom, Task& task,
                   Negations& negations) const {
    const CompiledAction& action = actions_[a];
    Operator op;
    std::vector<FactId> neg_pre;
    op.action = a;
    op.args = binding;
    op.name = "(" + domain_.actions[a].name;
    for (int object : binding) op.name += " " + objects_[object].name;
    op.name += ")";
    const auto factOf = [&](const CompiledLiteral& literal) {
      const int id = findAtom(substitute(literal, binding));
      return id < 0 ? -1 : fact_of_atom[id];
    };
    for (const auto& literal : action.pre) {
      if (literal.predicate < 0 || !fluent_[literal.predicate]) continue;  // checked while grounding
      const int fact = factOf(literal);
      if (!literal.negated) op.pre.push_back(fact);
      else if (fact >= 0) neg_pre.push_back(fact);  // an unreachable fact is always false
    }
    for (const auto& literal : action.add) op.add.push_back(factOf(literal));
    for (const auto& literal : action.del) {
      const int fact = factOf(literal);
      if (fact >= 0) op.del.push_back(fact);
    }
    for (auto* list : {&op.pre, &neg_pre, &op.add, &op.del}) sortUnique(*list);
    removeAdded(op);
    std::vector<FactId> contradiction;
    std::set_intersection(op.pre.begin(), op.pre.end(), neg_pre.begin(), neg_pre.end(), std::back_inserter(contradiction));
    if (!contradiction.empty()) return;
    task.operators.push_back(std::move(op));
    negations.preconditions.push_back(std::move(neg_pre));
  }

  // Adds a complement fact for every fact some operator or the goal needs
  // false; operators that add a fact delete its complement and vice versa.
  static void compileNegations(const Negations& negations, Task& task) {
    std::map<FactId, FactId> complement;
    const auto complementOf = [&](FactId fact) {
      const auto [it, added] = complement.emplace(fact, task.numFacts());
      if (added) task.facts.push_back("(not " + task.facts[fact] + ")");
      return it->second;
    };
    for (size_t o = 0; o < task.operators.size(); ++o)
      for (FactId fact : negations.preconditions[o]) task.operators[o].pre.push_back(complementOf(fact));
    for (FactId fact : negations.goal) task.goal.push_back(complementOf(fact));
    for (auto& op : task.operators) {
      const std::vector<FactId> add = op.add, del = op.del;
      for (FactId fact : add)
        if (complement.count(fact)) op.del.push_back(complement[fact]);
      for (FactId fact : del)
        if (complement.count(fact)) op.add.push_back(complement[fact]);
      for (auto* list : {&op.pre, &op.add, &op.del}) sortUnique(*list);
      removeAdded(op);
    }
    const std::set<FactId> initially(task.init.begin(), task.init.end());
    for (const auto& [fact, negated] : complement)
      if (!initially.count(fact)) task.init.push_back(negated);
    sortUnique(task.init);
    sortUnique(task.goal);
  }

  static void sortUnique(std::vector<FactId>& list) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }

  // PDDL applies deletes before adds: a fact an operator both adds and deletes ends up true.
  static void removeAdded(Operator& op) {
    std::vector<FactId> del_only;
    std::set_difference(op.del.begin(), op.del.end(), op.add.begin(), op.add.end(), std::back_inserter(del_only));
    op.del = del_only;
  }

  void addGoal(const Literal& literal, const std::vector<int>& fact_of_atom, Task& task, Negations& negations) const {
    if (literal.isEquality()) {
      if ((literal.args[0] == literal.args[1]) == literal.negated) task.unreachable_goals.push_back(toString(literal));
      return;
    }
    const AtomKey key = groundKey(literal);
    const int id = findAtom(key);
    const bool initially = id >= 0 && in_init_[id];
    if (!fluent_[key[0]]) {
      if (initially == literal.negated) task.unreachable_goals.push_back(toString(literal));
      return;
    }
    const int fact = id < 0 ? -1 : fact_of_atom[id];
    if (literal.negated) {
      if (fact >= 0) negations.goal.push_back(fact);
    } else if (fact >= 0) {
      task.goal.push_back(fact);
    } else {
      task.unreachable_goals.push_back(toString(literal));
    }
  }

  const Domain& domain_;
  const Problem& problem_;
  const Deadline deadline_;
  std::vector<TypedName> objects_;
  std::unordered_map<std::string, int> object_index_;
  std::unordered_map<std::string, int> predicate_index_;
  std::vector<bool> fluent_;
  std::vector<CompiledAction> actions_;
  std::vector<AtomKey> atoms_;
  std::unordered_map<AtomKey, int, KeyHash> atom_ids_;
  std::vector<bool> reachable_, in_init_;
  std::map<AtomKey, std::vector<int>> bindings_;  // (action, args...) -> args; ordered for determinism
};

}  // namespace

Task groundTask(const Domain& domain, const Problem& problem, const Deadline& deadline) {
  Grounder grounder(domain, problem, deadline);
  grounder.explore();
  return grounder.buildTask();
}

std::set<std::string> relaxedReachableAtoms(const Domain& domain, const Problem& problem) {
  Grounder grounder(domain, problem);
  grounder.explore();
  return grounder.reachableAtomNames();
}

}  // namespace grab_tamp::planning
