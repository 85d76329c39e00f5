#include "grab_tamp/planning/plan.h"

#include <map>
#include <set>

#include "grab_tamp/core/input_error.h"
#include "grab_tamp/planning/sexpr.h"

namespace grab_tamp::planning {
namespace {

// Simulates steps on a set of true atoms.
class PlanSimulator {
 public:
  PlanSimulator(const Domain& domain, const Problem& problem) : domain_(domain) {
    for (const auto& object : allObjects(domain, problem)) types_[object.name] = object.type;
    for (const auto& atom : problem.init) state_.emplace(toString(atom), atom);
  }

  // Applies `step`; returns "" or why it cannot be applied.
  std::string apply(const PlanStep& step) {
    const ActionSchema* action = domain_.findAction(step.action);
    if (!action) return "there is no action '" + step.action + "' in domain " + domain_.name;
    if (action->parameters.size() != step.args.size())
      return "action '" + step.action + "' takes " + std::to_string(action->parameters.size()) + " arguments, not " +
             std::to_string(step.args.size());
    std::map<std::string, std::string> binding;
    for (size_t i = 0; i < step.args.size(); ++i) {
      const auto type = types_.find(step.args[i]);
      if (type == types_.end()) return "there is no object '" + step.args[i] + "'";
      if (!domain_.isSubtype(type->second, action->parameters[i].type))
        return step.args[i] + " is a " + type->second + ", but " + action->parameters[i].name + " must be a " +
               action->parameters[i].type;
      binding[action->parameters[i].name] = step.args[i];
    }
    for (const auto& literal : action->precondition) {
      const Literal ground = substitute(literal, binding);
      if (!holds(ground)) return "its precondition " + toString(ground) + " does not hold";
    }
    for (const auto& literal : action->del) state_.erase(toString(substitute(literal, binding)));
    for (const auto& literal : action->add) {
      const Literal atom = substitute(literal, binding);
      state_.emplace(toString(atom), atom);
    }
    return "";
  }

  bool holds(const Literal& literal) const {
    if (literal.isEquality()) return (literal.args[0] == literal.args[1]) != literal.negated;
    Literal positive = literal;
    positive.negated = false;
    return (state_.count(toString(positive)) > 0) != literal.negated;
  }

  std::vector<Literal> atoms() const {
    std::vector<Literal> atoms;
    for (const auto& [text, atom] : state_) atoms.push_back(atom);
    return atoms;
  }

 private:
  const Domain& domain_;
  std::map<std::string, std::string> types_;
  std::map<std::string, Literal> state_;  // the true atoms by their text
};

}  // namespace

std::string toString(const PlanStep& step) {
  std::string text = "(" + step.action;
  for (const auto& arg : step.args) text += " " + arg;
  return text + ")";
}

std::vector<PlanStep> planSteps(const Task& task, const std::vector<OperatorId>& plan) {
  std::vector<PlanStep> steps;
  for (OperatorId id : plan) {
    const Operator& op = task.operators[id];
    PlanStep step{task.actions[op.action], {}};
    for (int object : op.args) step.args.push_back(task.objects[object]);
    steps.push_back(step);
  }
  return steps;
}

std::vector<PlanStep> parsePlan(const std::string& text, const std::string& source) {
  std::vector<PlanStep> steps;
  std::vector<std::string> problems;
  for (const auto& expression : readSExprs(text, source)) {
    const bool flat = expression.is_list && !expression.head().empty();
    bool args_ok = flat;
    for (size_t i = 1; flat && i < expression.items.size(); ++i) args_ok &= !expression.items[i].is_list;
    if (!args_ok) {
      problems.push_back(source + ":" + std::to_string(expression.pos.line) + ":" + std::to_string(expression.pos.column) +
                         ": expected a step (action arg ...), found " + toString(expression));
      continue;
    }
    PlanStep step{expression.head(), {}};
    for (size_t i = 1; i < expression.items.size(); ++i) step.args.push_back(expression.items[i].atom);
    steps.push_back(step);
  }
  if (!problems.empty()) throw core::InputError(problems);
  return steps;
}

std::string formatPlan(const std::vector<PlanStep>& plan) {
  std::string text;
  for (const auto& step : plan) text += toString(step) + "\n";
  return text + "; cost = " + std::to_string(plan.size()) + " (unit cost)\n";
}

PlanValidation validatePlan(const Domain& domain, const Problem& problem, const std::vector<PlanStep>& plan) {
  PlanSimulator simulator(domain, problem);
  PlanValidation validation;
  for (size_t i = 0; i < plan.size(); ++i) {
    const std::string failure = simulator.apply(plan[i]);
    if (!failure.empty()) {
      validation.failed_step = static_cast<int>(i);
      validation.message = "step " + std::to_string(i + 1) + " " + toString(plan[i]) + ": " + failure;
      return validation;
    }
  }
  for (const auto& literal : problem.goal) {
    if (simulator.holds(literal)) continue;
    validation.message += (validation.message.empty() ? "after the last step the goal " : ", ") + toString(literal);
  }
  if (!validation.message.empty()) validation.message += " does not hold";
  validation.valid = validation.message.empty();
  return validation;
}

Problem progressed(const Domain& domain, const Problem& problem, const std::vector<PlanStep>& done) {
  PlanSimulator simulator(domain, problem);
  for (size_t i = 0; i < done.size(); ++i)
    if (const std::string failure = simulator.apply(done[i]); !failure.empty())
      throw core::InputError({problem.source + ": done step " + std::to_string(i + 1) + " " + toString(done[i]) + ": " + failure});
  // The atoms still true in their order, then those the steps added: the
  // grounder, and so the search's tie-breaking, see the problem as before.
  Problem after = problem;
  after.init.clear();
  std::set<std::string> kept;
  for (const auto& atom : problem.init)
    if (simulator.holds(atom) && kept.insert(toString(atom)).second) after.init.push_back(atom);
  for (const auto& atom : simulator.atoms())
    if (!kept.count(toString(atom))) after.init.push_back(atom);
  return after;
}

}  // namespace grab_tamp::planning
