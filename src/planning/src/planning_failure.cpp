#include "grab_tamp/planning/planning_failure.h"

#include <algorithm>
#include <map>
#include <set>

#include "grab_tamp/core/text.h"
#include "grab_tamp/planning/grounder.h"

namespace grab_tamp::planning {
namespace {

using core::joined;

constexpr int kMaxDepth = 3;                 // how far a chain of missing facts is followed
constexpr size_t kMaxAchieversShown = 2;
constexpr size_t kCompletionBudget = 50000;  // bindings tried per achiever
constexpr uint64_t kSingleGoalExpansions = 100000;

using Binding = std::map<std::string, std::string>;

// An action that could add a given atom, completed with the binding that
// leaves the fewest preconditions unreachable.
struct Achiever {
  const ActionSchema* action = nullptr;
  Binding binding;
  std::vector<Literal> failing;
  std::string missing_type;  // a parameter type with no object at all
};

class Explainer {
 public:
  Explainer(const Domain& domain, const Problem& problem)
      : domain_(domain), reachable_(relaxedReachableAtoms(domain, problem)) {
    for (const auto& object : allObjects(domain, problem)) objects_.push_back(object);
    for (const auto& atom : problem.init) init_.insert(toString(atom));
    for (const auto& action : domain.actions) {
      for (const auto& literal : action.add) fluent_.insert(literal.predicate);
      for (const auto& literal : action.del) fluent_.insert(literal.predicate);
    }
  }

  // Appends indented lines explaining why `goal` is unreachable; collects root causes.
  void explain(const Literal& goal, int depth, std::vector<std::string>& lines, std::set<std::string>& missing) {
    const std::string indent(2 * depth, ' ');
    const std::string atom = toString(goal);
    if (goal.isEquality()) {
      lines.push_back(indent + "- " + atom + " is false");
      missing.insert(atom);
      return;
    }
    if (goal.negated) {
      lines.push_back(indent + "- " + atom + ": the atom holds initially and no action makes it false");
      missing.insert(atom);
      return;
    }
    std::vector<Achiever> achievers = findAchievers(goal);
    const size_t found = achievers.size();
    path_.insert(atom);
    achievers.erase(std::remove_if(achievers.begin(), achievers.end(), [&](const Achiever& a) { return circular(a); }),
                    achievers.end());
    if (achievers.empty()) {
      lines.push_back(indent + "- " + atom + " is not in the initial state and " +
                      (found ? "every action that could make it true depends on it" : "no action makes it true"));
      missing.insert(atom);
    }
    std::sort(achievers.begin(), achievers.end(),
              [](const Achiever& a, const Achiever& b) { return a.failing.size() < b.failing.size(); });
    if (achievers.size() > kMaxAchieversShown) achievers.resize(kMaxAchieversShown);
    for (const auto& achiever : achievers) explainAchiever(achiever, atom, depth, lines, missing);
    path_.erase(atom);
  }

 private:
  // An achiever that needs an atom of the chain being explained leads back to where it started.
  bool circular(const Achiever& achiever) const {
    return std::any_of(achiever.failing.begin(), achiever.failing.end(),
                       [&](const Literal& literal) { return !literal.negated && path_.count(toString(literal)); });
  }

  void explainAchiever(const Achiever& achiever, const std::string& atom, int depth, std::vector<std::string>& lines,
                       std::set<std::string>& missing) {
    const std::string indent(2 * depth, ' ');
    if (!achiever.missing_type.empty()) {
      lines.push_back(indent + "- " + atom + ": " + describe(achiever) + " would make it true, but there is no object of type " +
                      achiever.missing_type);
      missing.insert("an object of type " + achiever.missing_type);
      return;
    }
    std::vector<std::string> needs;
    for (const auto& literal : achiever.failing) needs.push_back(toString(literal));
    lines.push_back(indent + "- " + atom + ": " + describe(achiever) + " would make it true, but needs " + joined(needs));
    for (const auto& literal : achiever.failing) explainPrecondition(literal, depth + 1, lines, missing);
  }

  void explainPrecondition(const Literal& literal, int depth, std::vector<std::string>& lines, std::set<std::string>& missing) {
    const bool static_fact = !literal.isEquality() && !fluent_.count(literal.predicate);
    if (static_fact && !literal.negated) {
      lines.push_back(std::string(2 * depth, ' ') + "- " + toString(literal) +
                      " is not in the initial state and no action makes it true");
      missing.insert(toString(literal));
    } else if (depth <= kMaxDepth) {
      explain(literal, depth, lines, missing);
    } else {
      missing.insert(toString(literal));
    }
  }

  std::string describe(const Achiever& achiever) const {
    std::string text = "(" + achiever.action->name;
    for (const auto& parameter : achiever.action->parameters) {
      const auto value = achiever.binding.find(parameter.name);
      text += " " + (value != achiever.binding.end() ? value->second : parameter.name);
    }
    return text + ")";
  }

  std::vector<Achiever> findAchievers(const Literal& goal) {
    std::vector<Achiever> achievers;
    for (const auto& action : domain_.actions) {
      for (const auto& effect : action.add) {
        if (effect.predicate != goal.predicate) continue;
        Binding binding;
        if (!unify(action, effect, goal, binding)) continue;
        achievers.push_back(complete(action, binding));
      }
    }
    return achievers;
  }

  bool unify(const ActionSchema& action, const Literal& effect, const Literal& goal, Binding& binding) const {
    for (size_t i = 0; i < effect.args.size(); ++i) {
      const std::string& term = effect.args[i];
      const std::string& object = goal.args[i];
      if (term[0] != '?') {
        if (term != object) return false;
        continue;
      }
      const auto bound = binding.find(term);
      if (bound != binding.end() && bound->second != object) return false;
      if (!domain_.isSubtype(typeOf(object), parameterType(action, term))) return false;
      binding[term] = object;
    }
    return true;
  }

  Achiever complete(const ActionSchema& action, const Binding& partial) {
    Achiever best;
    best.action = &action;
    best.binding = partial;
    size_t best_failures = SIZE_MAX;
    size_t budget = kCompletionBudget;
    Binding binding = partial;
    std::vector<const TypedName*> free;
    for (const auto& parameter : action.parameters)
      if (!partial.count(parameter.name)) free.push_back(&parameter);
    for (const auto* parameter : free) {
      if (!candidates(parameter->type).empty()) continue;
      best.missing_type = parameter->type;
      return best;
    }
    enumerate(action, free, 0, binding, best, best_failures, budget);
    return best;
  }

  void enumerate(const ActionSchema& action, const std::vector<const TypedName*>& free, size_t index, Binding& binding,
                 Achiever& best, size_t& best_failures, size_t& budget) {
    if (budget == 0 || best_failures == 1) return;  // an unreachable atom needs at least one failing precondition
    if (index == free.size()) {
      --budget;
      std::vector<Literal> failing;
      for (const auto& literal : action.precondition) {
        const Literal ground = substitute(literal, binding);
        if (!holdsRelaxed(ground)) failing.push_back(ground);
      }
      if (failing.size() < best_failures) {
        best_failures = failing.size();
        best.binding = binding;
        best.failing = failing;
      }
      return;
    }
    for (const auto& object : candidates(free[index]->type)) {
      binding[free[index]->name] = object;
      enumerate(action, free, index + 1, binding, best, best_failures, budget);
    }
    binding.erase(free[index]->name);
  }

  bool holdsRelaxed(const Literal& literal) const {
    if (literal.isEquality()) return (literal.args[0] == literal.args[1]) != literal.negated;
    Literal positive = literal;
    positive.negated = false;
    const std::string atom = toString(positive);
    if (literal.negated) return fluent_.count(literal.predicate) || !init_.count(atom);
    return reachable_.count(atom) > 0;
  }

  std::vector<std::string> candidates(const std::string& type) const {
    std::vector<std::string> names;
    for (const auto& object : objects_)
      if (domain_.isSubtype(object.type, type)) names.push_back(object.name);
    return names;
  }

  std::string typeOf(const std::string& object) const {
    for (const auto& candidate : objects_)
      if (candidate.name == object) return candidate.type;
    return "";
  }

  static std::string parameterType(const ActionSchema& action, const std::string& variable) {
    for (const auto& parameter : action.parameters)
      if (parameter.name == variable) return parameter.type;
    return kRootType;
  }

  const Domain& domain_;
  std::set<std::string> reachable_, init_, fluent_;
  std::set<std::string> path_;  // the atoms being explained, from the goal down
  std::vector<TypedName> objects_;
};

PlanningFailureReason explainUnreachable(const Domain& domain, const Problem& problem, const Task& task) {
  PlanningFailureReason reason;
  reason.kind = PlanningFailureKind::GoalUnreachable;
  Explainer explainer(domain, problem);
  std::vector<std::string> lines;
  std::set<std::string> all_missing;
  for (const auto& goal : problem.goal) {
    if (std::find(task.unreachable_goals.begin(), task.unreachable_goals.end(), toString(goal)) == task.unreachable_goals.end())
      continue;
    std::set<std::string> missing;
    explainer.explain(goal, 0, lines, missing);
    reason.unreachable.push_back({toString(goal), {missing.begin(), missing.end()}});
    all_missing.insert(missing.begin(), missing.end());
  }
  reason.text = "No plan exists: " + std::to_string(reason.unreachable.size()) + " of " + std::to_string(problem.goal.size()) +
                " goal atoms cannot be reached even if no action ever undid another's effect.\n" + joined(lines, "\n") +
                "\nMissing: " + joined({all_missing.begin(), all_missing.end()}) + "\n";
  return reason;
}

PlanningFailureReason explainConflict(const Task& task, const SearchResult& result) {
  PlanningFailureReason reason;
  reason.kind = PlanningFailureKind::GoalsConflict;
  const auto solvableAlone = [&](FactId goal) {
    Task single = task;
    single.goal = {goal};
    auto heuristic = makeHeuristic("hmax", single);
    return runSearch(single, SearchAlgorithm::AStar, *heuristic, {0.0, kSingleGoalExpansions}).status != SearchStatus::Unsolvable;
  };
  for (FactId fact : task.goal)
    if (!solvableAlone(fact)) reason.unachievable_alone.push_back(task.facts[fact]);
  reason.text = "No plan exists: every goal atom is reachable if no action ever undid another's effect, but the search "
                "exhausted all " + std::to_string(result.stats.expanded) + " reachable states without reaching the goal.\n";
  if (reason.unachievable_alone.empty())
    reason.text += "Each goal atom can be reached on its own; they cannot all hold together.\n";
  else
    reason.text += "Not reachable even on its own: " + joined(reason.unachievable_alone) +
                   " (the actions that make it true need something an earlier action irreversibly removes).\n";
  return reason;
}

}  // namespace

const char* toString(PlanningFailureKind kind) {
  switch (kind) {
    case PlanningFailureKind::GoalUnreachable: return "goal_unreachable";
    case PlanningFailureKind::GoalsConflict: return "goals_conflict";
    case PlanningFailureKind::LimitReached: return "limit_reached";
  }
  return "?";
}

PlanningFailureReason planningFailureReason(const Domain& domain, const Problem& problem, const Task& task,
                                            const SearchResult& result) {
  if (result.status == SearchStatus::LimitReached) {
    PlanningFailureReason reason;
    reason.kind = PlanningFailureKind::LimitReached;
    reason.text = "The search stopped at its " + result.limit + " limit after " + std::to_string(result.stats.expanded) +
                  " expansions without a plan; the task was not proven unsolvable.\n";
    return reason;
  }
  if (!task.unreachable_goals.empty()) return explainUnreachable(domain, problem, task);
  return explainConflict(task, result);
}

}  // namespace grab_tamp::planning
