#pragma once
// BuildSymbolicProblem(D, G_O^k, G_F, phi*, Gamma) (Algorithm 1, line 9):
// the roles are replaced by the objects phi* assigns them, the observed
// graph supplies where each object is and which regions are open, and the
// goal atoms Gamma become the PDDL goal. What is domain-specific (which PDDL
// type a detector label has, the fixed places of a scene) is data: the
// domain's binding file next to its PDDL, e.g. config/domains/kitchen.yaml.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "grab_tamp/core/observed_graph.h"
#include "grab_tamp/core/task_spec.h"
#include "grab_tamp/planning/pddl.h"
#include "grab_tamp/planning/plan.h"

namespace grab_tamp::planning {

struct DomainBinding {
  std::string source;       // the binding file, for messages
  std::string domain_path;  // resolved against the binding file's folder
  std::map<std::string, std::string> object_types;  // detector label -> type
  std::map<std::string, std::string> region_types;  // region kind -> type
  std::vector<std::string> openable_kinds;          // none: the domain has no open regions
  std::string location_predicate;                   // (pred object region)
  std::string open_predicate, openable_predicate;   // needed with openable_kinds
  std::vector<std::pair<std::string, std::string>> constants;  // name -> type
  std::vector<std::string> initial_facts;
  std::map<std::string, std::vector<std::string>> label_facts;  // with ?object for the object

  // Throws core::InputError naming the file and field.
  static DomainBinding load(const std::string& path);
};

using Grounding = std::vector<std::pair<std::string, std::string>>;  // (role instance, object id)

struct SymbolicProblem {
  std::string text;     // the problem in PDDL, with phi* in its header comment
  Problem problem;      // the same, parsed and validated against the domain
  std::map<std::string, std::string> original_names;  // PDDL names are lower case: "d1" -> "D1"
};

// Throws core::InputError when the binding does not fit the domain, a label
// or region kind has no type, or a goal does not fit the domain.
SymbolicProblem buildSymbolicProblem(const Domain& domain, const DomainBinding& binding, const core::ObservedGraph& graph,
                                     const core::TaskSpec& spec, const Grounding& grounding, const std::string& problem_name);

// The plan with the objects' original ids ("D1", not "d1").
std::vector<PlanStep> withOriginalNames(const std::vector<PlanStep>& plan, const SymbolicProblem& problem);

}  // namespace grab_tamp::planning
