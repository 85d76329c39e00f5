#include "grab_tamp/planning/problem_builder.h"

#include <algorithm>
#include <cctype>
#include <set>

#include "grab_tamp/core/role_instances.h"
#include "grab_tamp/core/text.h"

namespace grab_tamp::planning {
namespace {

using core::Diagnostics;
using core::FieldReader;
using core::lowerCase;
using core::Json;

std::map<std::string, std::string> readStringMap(const FieldReader& root, const std::string& key, bool required) {
  std::map<std::string, std::string> values;
  if (!root.has(key)) {
    if (required) root.diagnostics().add(key, "is required");
    return values;
  }
  const Json& node = root.node().at(key);
  if (!node.is_object()) {
    root.diagnostics().add(key, "must be a map, not " + core::typeName(node));
    return values;
  }
  for (auto it = node.begin(); it != node.end(); ++it) {
    if (it.value().is_string()) values[it.key()] = it.value().get<std::string>();
    else root.diagnostics().add(core::childPath(key, it.key()), "must be a string");
  }
  return values;
}

std::map<std::string, std::vector<std::string>> readListMap(const FieldReader& root, const std::string& key) {
  std::map<std::string, std::vector<std::string>> values;
  if (!root.has(key)) return values;
  const Json& node = root.node().at(key);
  if (!node.is_object()) {
    root.diagnostics().add(key, "must be a map, not " + core::typeName(node));
    return values;
  }
  for (auto it = node.begin(); it != node.end(); ++it) {
    FieldReader entry(node, key, root.diagnostics());
    values[it.key()] = entry.stringList(it.key(), true);
  }
  return values;
}

bool isPddlName(const std::string& name) {
  if (name.empty() || !std::isalpha(static_cast<unsigned char>(name[0]))) return false;
  return std::all_of(name.begin(), name.end(), [](unsigned char c) { return std::isalnum(c) || c == '_' || c == '-'; });
}

// Checks the binding's names against the domain it is for.
void checkBinding(const DomainBinding& binding, const Domain& domain) {
  Diagnostics diagnostics(binding.source);
  const auto checkTypes = [&](const std::string& field, const std::map<std::string, std::string>& types) {
    for (const auto& [name, type] : types)
      if (!domain.hasType(type)) diagnostics.add(core::childPath(field, name), "type '" + type + "' is not declared in " + domain.source);
  };
  checkTypes("object_types", binding.object_types);
  checkTypes("region_types", binding.region_types);
  checkTypes("constants", {binding.constants.begin(), binding.constants.end()});
  const auto checkPredicate = [&](const char* field, const std::string& name, size_t arity) {
    const PredicateSchema* predicate = domain.findPredicate(name);
    if (!predicate) diagnostics.add(field, "predicate '" + name + "' is not declared in " + domain.source);
    else if (predicate->parameters.size() != arity)
      diagnostics.add(field, "predicate '" + name + "' must take " + std::to_string(arity) + " argument(s)");
  };
  checkPredicate("location_predicate", binding.location_predicate, 2);
  if (!binding.openable_kinds.empty()) {
    checkPredicate("open_predicate", binding.open_predicate, 1);
    checkPredicate("openable_predicate", binding.openable_predicate, 1);
  }
  diagnostics.throwIfAny();
}

class ProblemWriter {
 public:
  ProblemWriter(const Domain& domain, Diagnostics& diagnostics) : domain_(domain), diagnostics_(diagnostics) {
    for (const auto& constant : domain.constants) declared_[constant.name] = constant.type;
  }

  // Declares an object once; returns its PDDL name ("" when it is not usable).
  std::string declare(const std::string& id, const std::string& type, const std::string& field) {
    if (!isPddlName(id)) {
      diagnostics_.add(field, "'" + id + "' is not a valid PDDL name (a letter, then letters, digits, '_' or '-')");
      return "";
    }
    const std::string name = lowerCase(id);
    const auto original = original_names_.emplace(name, id);
    if (!original.second && original.first->second != id)
      diagnostics_.add(field, "'" + id + "' and '" + original.first->second + "' are the same PDDL name");
    const auto declared = declared_.emplace(name, type);
    if (declared.second) objects_.emplace_back(name, type);
    else if (declared.first->second != type)
      diagnostics_.add(field, "'" + id + "' is declared as " + declared.first->second + " and as " + type);
    return name;
  }

  std::string typeOf(const std::string& name) const {
    const auto found = declared_.find(name);
    return found == declared_.end() ? "" : found->second;
  }

  // Whether the domain's `predicate` accepts objects of these types.
  bool accepts(const std::string& predicate, const std::vector<std::string>& types) const {
    const PredicateSchema* schema = domain_.findPredicate(predicate);
    if (!schema || schema->parameters.size() != types.size()) return false;
    for (size_t i = 0; i < types.size(); ++i)
      if (!domain_.isSubtype(types[i], schema->parameters[i].type)) return false;
    return true;
  }

  void fact(const std::string& atom) { facts_.insert(atom); }
  void goal(const std::string& atom) { goals_.push_back(atom); }
  const std::map<std::string, std::string>& originalNames() const { return original_names_; }

  std::string render(const std::string& name, const std::string& header) const {
    std::string text = header + "(define (problem " + name + ")\n  (:domain " + domain_.name + ")\n  (:objects";
    for (const auto& [object, type] : objects_) text += "\n    " + object + " - " + type;
    text += ")\n  (:init";
    for (const auto& atom : facts_) text += "\n    " + atom;
    text += ")\n  (:goal (and";
    for (const auto& atom : goals_) text += "\n    " + atom;
    return text + ")))\n";
  }

 private:
  const Domain& domain_;
  Diagnostics& diagnostics_;
  std::map<std::string, std::string> declared_;
  std::vector<std::pair<std::string, std::string>> objects_;
  std::map<std::string, std::string> original_names_;
  std::set<std::string> facts_;
  std::vector<std::string> goals_;
};

std::string atom(const std::string& predicate, const std::vector<std::string>& args) {
  std::string text = "(" + predicate;
  for (const auto& arg : args) text += " " + arg;
  return text + ")";
}

void addRegions(const core::ObservedGraph& graph, const DomainBinding& binding, ProblemWriter& writer, Diagnostics& diagnostics) {
  for (size_t i = 0; i < graph.regions().size(); ++i) {
    const core::Region& region = graph.regions()[i];
    const std::string field = core::indexPath("graph.regions", i);
    const auto type = binding.region_types.find(region.kind);
    if (type == binding.region_types.end()) {
      diagnostics.add(field, "region kind '" + region.kind + "' of " + region.id + " has no type in region_types");
      continue;
    }
    const std::string name = writer.declare(region.id, type->second, field);
    const bool openable = std::count(binding.openable_kinds.begin(), binding.openable_kinds.end(), region.kind) > 0;
    if (binding.openable_kinds.empty()) continue;
    if (openable) writer.fact(atom(binding.openable_predicate, {name}));
    if (region.open || !openable) writer.fact(atom(binding.open_predicate, {name}));
  }
}

// Declares the objects of phi* with what was observed about them; returns
// each role instance's PDDL object name.
std::map<std::string, std::string> addGroundedObjects(const core::ObservedGraph& graph, const DomainBinding& binding,
                                                      const Grounding& grounding, ProblemWriter& writer, Diagnostics& diagnostics) {
  std::map<std::string, std::string> object_of;
  for (const auto& [instance, object_id] : grounding) {
    const std::string field = "grounding." + instance;
    const core::ObjectEvidence* object = graph.findObject(object_id);
    if (!object) {
      diagnostics.add(field, "object '" + object_id + "' is not in the observed graph");
      continue;
    }
    const auto type = binding.object_types.find(object->label);
    if (type == binding.object_types.end()) {
      diagnostics.add(field, "label '" + object->label + "' of " + object_id + " has no type in object_types");
      continue;
    }
    const std::string name = writer.declare(object_id, type->second, field);
    object_of[instance] = name;
    const std::string region = lowerCase(object->region);
    if (!region.empty() && writer.accepts(binding.location_predicate, {type->second, writer.typeOf(region)}))
      writer.fact(atom(binding.location_predicate, {name, region}));
    const auto facts = binding.label_facts.find(object->label);
    if (facts == binding.label_facts.end()) continue;
    for (const auto& fact : facts->second) writer.fact(core::replaceAll(fact, "?object", name));
  }
  return object_of;
}

// An object that no region holds but that was seen on another object of
// phi* (a cup on a table that is itself an object) is located on it, as it
// would be in a region.
void addPlacementsOnObjects(const core::ObservedGraph& graph, const DomainBinding& binding, ProblemWriter& writer) {
  for (const auto& relation : graph.relations()) {
    const core::ObjectEvidence* item = graph.findObject(relation.subject);
    if (relation.predicate != core::kStandsOnRelation || !item || !item->region.empty()) continue;
    const std::string subject = lowerCase(relation.subject), object = lowerCase(relation.object);
    const std::string subject_type = writer.typeOf(subject), object_type = writer.typeOf(object);
    if (!subject_type.empty() && !object_type.empty() &&
        writer.accepts(binding.location_predicate, {subject_type, object_type}))
      writer.fact(atom(binding.location_predicate, {subject, object}));
  }
}

// The verified requirements and relations of phi* whose predicate (in lower
// case) the domain declares for objects of these types become facts.
void addFunctionalFacts(const core::TaskSpec& spec, const core::ExpandedTask& task, const std::map<std::string, std::string>& object_of,
                        ProblemWriter& writer) {
  const auto objectOf = [&](int instance) {
    const auto found = object_of.find(task.instances[instance].id);
    return found == object_of.end() ? std::string() : found->second;
  };
  for (size_t i = 0; i < task.instances.size(); ++i) {
    const std::string object = objectOf(static_cast<int>(i));
    for (const auto& requirement : spec.roles[task.instances[i].role].requirements) {
      const std::string predicate = lowerCase(requirement.predicate);
      if (!object.empty() && writer.accepts(predicate, {writer.typeOf(object)})) writer.fact(atom(predicate, {object}));
    }
  }
  for (const auto& relation : task.relations) {
    const std::string predicate = lowerCase(spec.relations[relation.relation].predicate);
    const std::string a = objectOf(relation.a), b = objectOf(relation.b);
    if (!a.empty() && !b.empty() && writer.accepts(predicate, {writer.typeOf(a), writer.typeOf(b)}))
      writer.fact(atom(predicate, {a, b}));
  }
}

void addGoals(const core::TaskSpec& spec, const core::ExpandedTask& task, const std::map<std::string, std::string>& object_of,
              ProblemWriter& writer, Diagnostics& diagnostics) {
  for (size_t i = 0; i < task.goals.size(); ++i) {
    std::vector<std::string> args;
    for (const auto& arg : task.goals[i].args) {
      const auto object = object_of.find(arg);
      const bool constant = std::count(spec.constants.begin(), spec.constants.end(), arg) > 0;
      if (object != object_of.end()) args.push_back(object->second);
      else if (constant) args.push_back(lowerCase(arg));
      else diagnostics.add(core::indexPath("goals", i), "'" + arg + "' is neither a grounded role instance nor a constant");
    }
    writer.goal(atom(task.goals[i].predicate, args));
  }
}

}  // namespace

DomainBinding DomainBinding::load(const std::string& path) {
  const Json document = core::loadDocument(path);
  Diagnostics diagnostics(path);
  FieldReader root(document, "", diagnostics);
  diagnostics.throwIfAny();
  root.rejectUnknownKeys({"domain", "object_types", "region_types", "openable_kinds", "location_predicate", "open_predicate",
                          "openable_predicate", "constants", "initial_facts", "label_facts"});
  DomainBinding binding;
  binding.source = path;
  const std::string domain = root.requiredString("domain");
  const size_t slash = path.find_last_of('/');
  binding.domain_path = domain.empty() || domain[0] == '/' || slash == std::string::npos ? domain : path.substr(0, slash + 1) + domain;
  binding.object_types = readStringMap(root, "object_types", true);
  binding.region_types = readStringMap(root, "region_types", true);
  binding.openable_kinds = root.stringList("openable_kinds", false);
  binding.location_predicate = root.requiredString("location_predicate");
  binding.open_predicate = root.optionalString("open_predicate", "");
  binding.openable_predicate = root.optionalString("openable_predicate", "");
  if (!binding.openable_kinds.empty() && (binding.open_predicate.empty() || binding.openable_predicate.empty()))
    diagnostics.add("openable_kinds", "needs open_predicate and openable_predicate");
  const auto constants = readStringMap(root, "constants", false);
  binding.constants.assign(constants.begin(), constants.end());
  binding.initial_facts = root.stringList("initial_facts", false);
  binding.label_facts = readListMap(root, "label_facts");
  diagnostics.throwIfAny();
  return binding;
}

SymbolicProblem buildSymbolicProblem(const Domain& domain, const DomainBinding& binding, const core::ObservedGraph& graph,
                                     const core::TaskSpec& spec, const Grounding& grounding, const std::string& problem_name) {
  checkBinding(binding, domain);
  Diagnostics diagnostics("BuildSymbolicProblem(" + problem_name + ")");
  ProblemWriter writer(domain, diagnostics);
  for (const auto& [name, type] : binding.constants) writer.declare(name, type, "constants." + name);
  for (const auto& fact : binding.initial_facts) writer.fact(fact);
  addRegions(graph, binding, writer, diagnostics);
  const core::ExpandedTask task = core::expandRoles(spec);
  const auto object_of = addGroundedObjects(graph, binding, grounding, writer, diagnostics);
  addPlacementsOnObjects(graph, binding, writer);
  addFunctionalFacts(spec, task, object_of, writer);
  addGoals(spec, task, object_of, writer, diagnostics);
  diagnostics.throwIfAny();

  std::string header = "; Built by BuildSymbolicProblem from " + binding.source + ". The grounding phi*:\n";
  for (const auto& [instance, object] : grounding) header += ";   " + instance + " -> " + object + "\n";
  SymbolicProblem result;
  result.text = writer.render(problem_name, header);
  result.problem = parseProblem(result.text, problem_name + ".pddl", domain);
  result.original_names = writer.originalNames();
  return result;
}

std::vector<PlanStep> withOriginalNames(const std::vector<PlanStep>& plan, const SymbolicProblem& problem) {
  std::vector<PlanStep> named = plan;
  for (auto& step : named)
    for (auto& arg : step.args) {
      const auto original = problem.original_names.find(arg);
      if (original != problem.original_names.end()) arg = original->second;
    }
  return named;
}

}  // namespace grab_tamp::planning
