#pragma once
// The task specification Psi = (G_F, Gamma, V_g, A_F, pi_R): functional roles
// with cardinality and unary requirements, functional relations E_F,
// assignment constraints A_F, goal atoms Gamma, the perception vocabulary V_g
// and the region inspection order pi_R.
#include <string>
#include <vector>

#include "grab_tamp/core/predicates.h"

namespace grab_tamp::core {

struct Requirement {  // a unary predicate a role's object must satisfy
  std::string predicate;
  Params params;      // threshold overrides
};

struct Role {
  std::string id;
  std::vector<std::string> categories;  // semantic compatibility: detector labels that may fill the role
  int cardinality = 1;
  std::vector<Requirement> requirements;
};

// How the instances of two roles with cardinality pair up in a relation.
enum class Pairing {
  PerInstance,   // a#i with b#i (each soup bowl with its own spoon)
  AllInstances,  // every a#i with every b#j (one stirrer for both cups)
};

struct Relation {
  std::string role_a;
  std::string role_b;
  std::string predicate;
  Pairing pairing = Pairing::PerInstance;
  Params params;
};

enum class ConstraintKind {
  Distinct,  // the instances of the listed roles use pairwise different objects (the default)
  MayShare,  // they may use the same object
  Reuse,     // they must all use the same object
  SetLevel,  // a set predicate holds over the objects of the listed roles; the first role is the
             // support: one support takes every item instance, k supports pair with items by instance
};
const char* constraintKindName(ConstraintKind kind);

struct AssignmentConstraint {
  ConstraintKind kind = ConstraintKind::Distinct;
  std::vector<std::string> roles;
  std::string predicate;  // SetLevel only
  Params params;
};

struct GoalAtom {
  std::string predicate;
  std::vector<std::string> args;  // role ids, role instance ids (cup#2) or declared constants
};

struct TaskSpec {
  std::string goal_text;
  std::vector<Role> roles;
  std::vector<Relation> relations;
  std::vector<AssignmentConstraint> constraints;
  std::vector<GoalAtom> goals;
  std::vector<std::string> constants;     // goal arguments that are not roles (coffee, water, person_1)
  std::vector<std::string> vocabulary;    // V_g; the union of role categories when not given
  std::vector<std::string> region_order;  // pi_R

  const Role* findRole(const std::string& id) const;
  int roleIndex(const std::string& id) const;  // -1 when absent
};

// Parses and validates a spec document (from YAML or JSON). Throws InputError
// listing every problem with its field path.
TaskSpec taskSpecFromJson(const Json& document, const std::string& source, const PredicateRegistry& predicates);
TaskSpec loadTaskSpec(const std::string& path, const PredicateRegistry& predicates);
Json taskSpecToJson(const TaskSpec& spec);

std::string instanceId(const std::string& role, int index, int cardinality);
// The role an instance id names: cup#2 -> cup, stirrer -> stirrer.
std::string roleOfInstance(const std::string& instance);

}  // namespace grab_tamp::core
