#pragma once
// Plans in the IPC format, one "(action arg ...)" per line, and their
// validation against the lifted domain: the plan is re-simulated from the
// initial state, independently of the grounder and the search.
#include <string>
#include <vector>

#include "grab_tamp/planning/pddl.h"
#include "grab_tamp/planning/task.h"

namespace grab_tamp::planning {

struct PlanStep {
  std::string action;
  std::vector<std::string> args;
};

std::string toString(const PlanStep& step);
std::vector<PlanStep> planSteps(const Task& task, const std::vector<OperatorId>& plan);
// Reads an IPC plan ("; comments" allowed). Throws core::InputError.
std::vector<PlanStep> parsePlan(const std::string& text, const std::string& source);
// The plan as printed by grab_tamp_plan: the steps, then "; cost = N (unit cost)".
std::string formatPlan(const std::vector<PlanStep>& plan);

struct PlanValidation {
  bool valid = false;
  int failed_step = -1;  // 0-based; -1 when every step applied (then a goal may still fail)
  std::string message;   // why it is invalid, for a person
};

PlanValidation validatePlan(const Domain& domain, const Problem& problem, const std::vector<PlanStep>& plan);

// The problem from where `done` leaves it: its initial state is the state the
// steps lead to. Throws core::InputError naming the first step that does not apply.
Problem progressed(const Domain& domain, const Problem& problem, const std::vector<PlanStep>& done);

}  // namespace grab_tamp::planning
