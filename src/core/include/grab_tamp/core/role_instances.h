#pragma once
// Cardinality expansion: roles become role instances (cup#1, cup#2), and
// relations, assignment constraints and goals are carried over to them.
// A list of roles is aligned instance by instance: roles of cardinality 1
// are broadcast, the others must share one cardinality.
#include <string>
#include <vector>

#include "grab_tamp/core/task_spec.h"

namespace grab_tamp::core {

enum class ShareRule { Distinct, MayShare, MustShare };

struct RoleInstance {
  std::string id;
  int role = 0;   // index into TaskSpec::roles
  int index = 1;  // 1-based instance number
};

struct InstanceRelation {
  int a = 0, b = 0;   // instance indices
  int relation = 0;   // index into TaskSpec::relations
};

struct InstanceSetConstraint {
  int constraint = 0;         // index into TaskSpec::constraints
  std::vector<int> instances; // first: the support
};

struct ExpandedTask {
  std::vector<RoleInstance> instances;
  std::vector<InstanceRelation> relations;
  std::vector<InstanceSetConstraint> set_constraints;
  std::vector<std::vector<ShareRule>> share;  // instances x instances
  std::vector<GoalAtom> goals;                // arguments are instance ids or constants

  int findInstance(const std::string& id) const;  // -1 when absent
};

// The spec must be valid (taskSpecFromJson checks what expansion relies on).
ExpandedTask expandRoles(const TaskSpec& spec);

// Indices of the instances of each role.
std::vector<std::vector<int>> instancesByRole(const TaskSpec& spec, const ExpandedTask& task);

}  // namespace grab_tamp::core
