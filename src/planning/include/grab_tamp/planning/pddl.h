#pragma once
// PDDL domains and problems: the STRIPS fragment with :typing,
// :negative-preconditions and :equality. Anything else is refused by name.
// Parsing validates names, types and arities and throws core::InputError
// with one "file:line:column: problem" line per problem found.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "grab_tamp/planning/sexpr.h"

namespace grab_tamp::planning {

inline const char* const kRootType = "object";

struct TypedName {
  std::string name;  // variables keep their '?'
  std::string type = kRootType;
  SourcePos pos;
};

// An atom, a negated atom, or an (in)equality of two terms. Terms are
// variables ("?x") or object names.
struct Literal {
  std::string predicate;  // "=" for equality
  std::vector<std::string> args;
  bool negated = false;
  SourcePos pos;

  bool isEquality() const { return predicate == "="; }
};

struct PredicateSchema {
  std::string name;
  std::vector<TypedName> parameters;
  SourcePos pos;
};

struct ActionSchema {
  std::string name;
  std::vector<TypedName> parameters;
  std::vector<Literal> precondition;  // a conjunction
  std::vector<Literal> add;
  std::vector<Literal> del;
  SourcePos pos;
};

struct Domain {
  std::string name;
  std::string source;  // file name, for messages
  std::vector<std::string> requirements;
  std::map<std::string, std::string> type_parent;  // every declared type; "object" is the root
  std::vector<TypedName> constants;
  std::vector<PredicateSchema> predicates;
  std::vector<ActionSchema> actions;

  const PredicateSchema* findPredicate(const std::string& name) const;
  const ActionSchema* findAction(const std::string& name) const;
  bool isSubtype(const std::string& type, const std::string& ancestor) const;
  bool hasType(const std::string& type) const;
};

struct Problem {
  std::string name;
  std::string domain_name;
  std::string source;
  std::vector<TypedName> objects;
  std::vector<Literal> init;  // positive ground atoms
  std::vector<Literal> goal;  // a conjunction of ground literals
};

Domain parseDomain(const std::string& text, const std::string& source);
Problem parseProblem(const std::string& text, const std::string& source, const Domain& domain);
Domain loadDomain(const std::string& path);
Problem loadProblem(const std::string& path, const Domain& domain);

// Every object of a problem, the domain's constants first, with its type.
std::vector<TypedName> allObjects(const Domain& domain, const Problem& problem);

// The literal with each variable that `binding` maps replaced by its object.
Literal substitute(const Literal& literal, const std::map<std::string, std::string>& binding);

// "(pred a b)" and "(not (pred a b))".
std::string toString(const Literal& literal);

}  // namespace grab_tamp::planning
