#include "grab_tamp/core/task_spec.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>

#include "grab_tamp/core/text.h"

namespace grab_tamp::core {

const char* constraintKindName(ConstraintKind kind) {
  switch (kind) {
    case ConstraintKind::Distinct: return "distinct";
    case ConstraintKind::MayShare: return "may_share";
    case ConstraintKind::Reuse: return "reuse";
    case ConstraintKind::SetLevel: return "set_level";
  }
  return "distinct";
}

const Role* TaskSpec::findRole(const std::string& id) const {
  for (const auto& role : roles) {
    if (role.id == id) return &role;
  }
  return nullptr;
}

int TaskSpec::roleIndex(const std::string& id) const {
  const Role* role = findRole(id);
  return role ? static_cast<int>(role - roles.data()) : -1;
}

std::string instanceId(const std::string& role, int index, int cardinality) {
  return cardinality == 1 ? role : role + "#" + std::to_string(index);
}

std::string roleOfInstance(const std::string& instance) { return instance.substr(0, instance.rfind('#')); }

namespace {

// The schema's identifier, ^[A-Za-z][A-Za-z0-9_]*$, and its limits: a role's
// instances are searched jointly, so their number bounds the search.
constexpr size_t kMaxIdentifierLength = 64;
constexpr int kMaxCardinality = 32;

bool isIdentifier(const std::string& text) {
  const auto word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  return !text.empty() && text.size() <= kMaxIdentifierLength && std::isalpha(static_cast<unsigned char>(text[0])) &&
         std::all_of(text.begin(), text.end(), word);
}

class SpecParser {
 public:
  SpecParser(const std::string& source, const PredicateRegistry& predicates)
      : diagnostics_(source), predicates_(predicates) {}

  TaskSpec parse(const Json& document) {
    FieldReader root(document, "", diagnostics_);
    diagnostics_.throwIfAny();
    root.rejectUnknownKeys({"goal_text", "roles", "relations", "constraints", "goals", "constants", "vocabulary",
                            "region_order"});
    spec_.goal_text = root.optionalString("goal_text", "");
    readRoles(root);
    readRelations(root);
    readConstraints(root);
    spec_.constants = root.stringList("constants", false);
    readGoals(root);
    readVocabulary(root);
    spec_.region_order = root.stringList("region_order", false);
    checkUnique(spec_.region_order, "region_order", "region");
    checkContradictions();
    diagnostics_.throwIfAny();
    return spec_;
  }

 private:
  void readRoles(const FieldReader& root) {
    const Json& roles = root.array("roles", true);
    if (roles.empty() && root.has("roles")) diagnostics_.add("roles", "at least one role is required");
    std::set<std::string> ids;
    for (size_t i = 0; i < roles.size(); ++i) {
      FieldReader reader(roles[i], indexPath("roles", i), diagnostics_);
      if (!reader.isObject()) continue;
      reader.rejectUnknownKeys({"id", "categories", "cardinality", "unary"});
      Role role;
      role.id = reader.requiredString("id");
      if (role.id.find('#') != std::string::npos) {
        diagnostics_.add(childPath(reader.path(), "id"), "'#' is reserved for role instances (cup#2)");
      } else if (!role.id.empty() && !isIdentifier(role.id)) {
        diagnostics_.add(childPath(reader.path(), "id"), "must be a letter then letters, digits or '_', at most " +
                                                             std::to_string(kMaxIdentifierLength) + " characters");
      }
      if (!role.id.empty() && !ids.insert(role.id).second) {
        diagnostics_.add(childPath(reader.path(), "id"), "duplicate role id '" + role.id + "'");
      }
      role.categories = reader.stringList("categories", true);
      if (role.categories.empty() && reader.has("categories")) {
        diagnostics_.add(childPath(reader.path(), "categories"), "at least one category is required");
      }
      const long long cardinality = reader.optionalInteger("cardinality").value_or(1);
      if (cardinality < 1 || cardinality > kMaxCardinality) {
        diagnostics_.add(childPath(reader.path(), "cardinality"), "must be in [1, " + std::to_string(kMaxCardinality) +
                                                                      "] (got " + std::to_string(cardinality) + ")");
      }
      role.cardinality = static_cast<int>(std::clamp(cardinality, 1LL, static_cast<long long>(kMaxCardinality)));
      const Json& unary = reader.array("unary", false);
      for (size_t u = 0; u < unary.size(); ++u) {
        const std::string path = indexPath(childPath(reader.path(), "unary"), u);
        role.requirements.push_back(readRequirement(unary[u], path));
      }
      spec_.roles.push_back(std::move(role));
    }
  }

  Requirement readRequirement(const Json& node, const std::string& path) {
    Requirement requirement;
    if (node.is_string()) {
      requirement.predicate = node.get<std::string>();
      checkPredicate(requirement.predicate, PredicateArity::Unary, path);
      return requirement;
    }
    FieldReader reader(node, path, diagnostics_);
    if (!reader.isObject()) return requirement;
    reader.rejectUnknownKeys({"predicate", "params"});
    requirement.predicate = reader.requiredString("predicate");
    if (checkPredicate(requirement.predicate, PredicateArity::Unary, childPath(path, "predicate"))) {
      requirement.params = readParams(reader, requirement.predicate);
    }
    return requirement;
  }

  void readRelations(const FieldReader& root) {
    const Json& relations = root.array("relations", false);
    for (size_t i = 0; i < relations.size(); ++i) {
      FieldReader reader(relations[i], indexPath("relations", i), diagnostics_);
      if (!reader.isObject()) continue;
      reader.rejectUnknownKeys({"role_a", "role_b", "predicate", "pairing", "params"});
      Relation relation;
      relation.role_a = reader.requiredString("role_a");
      relation.role_b = reader.requiredString("role_b");
      relation.predicate = reader.requiredString("predicate");
      const Role* a = checkRole(relation.role_a, childPath(reader.path(), "role_a"));
      const Role* b = checkRole(relation.role_b, childPath(reader.path(), "role_b"));
      if (checkPredicate(relation.predicate, PredicateArity::Binary, childPath(reader.path(), "predicate"))) {
        relation.params = readParams(reader, relation.predicate);
      }
      const std::string pairing = reader.optionalString("pairing", "per_instance");
      if (pairing == "all_instances") {
        relation.pairing = Pairing::AllInstances;
      } else if (pairing != "per_instance") {
        diagnostics_.add(childPath(reader.path(), "pairing"),
                         "unknown pairing '" + pairing + "' (expected per_instance or all_instances)");
      }
      if (a && b && relation.pairing == Pairing::PerInstance) {
        checkAligned({a, b}, childPath(reader.path(), "pairing"));
      }
      if (a && b && a == b) diagnostics_.add(reader.path(), "a relation needs two different roles");
      spec_.relations.push_back(std::move(relation));
    }
  }

  void readConstraints(const FieldReader& root) {
    static const std::map<std::string, ConstraintKind> kKinds{{"distinct", ConstraintKind::Distinct},
                                                              {"may_share", ConstraintKind::MayShare},
                                                              {"reuse", ConstraintKind::Reuse},
                                                              {"set_level", ConstraintKind::SetLevel}};
    const Json& constraints = root.array("constraints", false);
    for (size_t i = 0; i < constraints.size(); ++i) {
      FieldReader reader(constraints[i], indexPath("constraints", i), diagnostics_);
      if (!reader.isObject()) continue;
      reader.rejectUnknownKeys({"kind", "roles", "predicate", "params"});
      AssignmentConstraint constraint;
      const std::string kind = reader.requiredString("kind");
      auto found = kKinds.find(kind);
      if (found == kKinds.end() && !kind.empty()) {
        diagnostics_.add(childPath(reader.path(), "kind"),
                         "unknown constraint kind '" + kind + "' (expected distinct, may_share, reuse or set_level)");
      } else if (found != kKinds.end()) {
        constraint.kind = found->second;
      }
      constraint.roles = reader.stringList("roles", true);
      std::vector<const Role*> roles;
      for (size_t r = 0; r < constraint.roles.size(); ++r) {
        const Role* role = checkRole(constraint.roles[r], indexPath(childPath(reader.path(), "roles"), r));
        if (role) roles.push_back(role);
      }
      checkUnique(constraint.roles, childPath(reader.path(), "roles"), "role");
      if (constraint.kind == ConstraintKind::SetLevel) {
        constraint.predicate = reader.requiredString("predicate");
        if (checkPredicate(constraint.predicate, PredicateArity::Set, childPath(reader.path(), "predicate"))) {
          constraint.params = readParams(reader, constraint.predicate);
        }
        if (constraint.roles.size() < 2) {
          diagnostics_.add(childPath(reader.path(), "roles"), "a set-level constraint needs a support role and items");
        }
        // A single support takes all item instances; several supports pair with items instance by instance.
        if (roles.size() == constraint.roles.size() && !roles.empty() && roles.front()->cardinality > 1) {
          checkAligned(roles, childPath(reader.path(), "roles"));
        }
      } else {
        if (reader.has("predicate")) {
          diagnostics_.add(childPath(reader.path(), "predicate"), "only set_level constraints take a predicate");
        }
        int instances = 0;
        for (const Role* role : roles) instances += role->cardinality;
        if (roles.size() == constraint.roles.size() && instances < 2) {
          diagnostics_.add(childPath(reader.path(), "roles"),
                           "constrains fewer than two role instances, so it has no effect");
        }
      }
      spec_.constraints.push_back(std::move(constraint));
      constraint_paths_.push_back(reader.path());
    }
  }

  void readGoals(const FieldReader& root) {
    const Json& goals = root.array("goals", false);
    for (size_t i = 0; i < goals.size(); ++i) {
      FieldReader reader(goals[i], indexPath("goals", i), diagnostics_);
      if (!reader.isObject()) continue;
      reader.rejectUnknownKeys({"predicate", "args"});
      GoalAtom goal;
      goal.predicate = reader.requiredString("predicate");
      goal.args = reader.stringList("args", true);
      std::vector<const Role*> roles;
      for (size_t a = 0; a < goal.args.size(); ++a) {
        const std::string path = indexPath(childPath(reader.path(), "args"), a);
        const std::string& arg = goal.args[a];
        if (const Role* role = spec_.findRole(arg)) {
          roles.push_back(role);
        } else if (!isInstanceOfRole(arg) &&
                   std::find(spec_.constants.begin(), spec_.constants.end(), arg) == spec_.constants.end()) {
          diagnostics_.add(path, "unknown role, role instance or constant '" + arg + "'");
        }
      }
      checkAligned(roles, childPath(reader.path(), "args"));
      spec_.goals.push_back(std::move(goal));
    }
  }

  void readVocabulary(const FieldReader& root) {
    spec_.vocabulary = root.stringList("vocabulary", false);
    if (!spec_.vocabulary.empty()) return;
    for (const auto& role : spec_.roles) {
      for (const auto& category : role.categories) {
        if (std::find(spec_.vocabulary.begin(), spec_.vocabulary.end(), category) == spec_.vocabulary.end()) {
          spec_.vocabulary.push_back(category);
        }
      }
    }
  }

  Params readParams(const FieldReader& parent, const std::string& predicate) {
    Params params;
    if (!parent.has("params")) return params;
    FieldReader reader(parent.node().at("params"), childPath(parent.path(), "params"), diagnostics_);
    if (!reader.isObject()) return params;
    const PredicateDefinition* definition = predicates_.find(predicate);
    reader.rejectUnknownKeys(definition->threshold_names);
    for (const auto& name : definition->threshold_names) {
      if (auto value = reader.optionalNumber(name)) params[name] = *value;
    }
    return params;
  }

  bool checkPredicate(const std::string& name, PredicateArity arity, const std::string& path) {
    if (name.empty()) return false;
    const PredicateDefinition* definition = predicates_.find(name);
    if (!definition) {
      diagnostics_.add(path, "unknown predicate '" + name + "' (vocabulary: " + joined(predicates_.names()) + ")");
      return false;
    }
    if (definition->arity != arity) {
      diagnostics_.add(path, "predicate '" + name + "' is " + arityName(definition->arity) + ", but a " +
                                 arityName(arity) + " predicate is needed here");
      return false;
    }
    return true;
  }

  const Role* checkRole(const std::string& id, const std::string& path) {
    if (id.empty()) return nullptr;
    const Role* role = spec_.findRole(id);
    if (!role) diagnostics_.add(path, "unknown role '" + id + "'");
    return role;
  }

  bool isInstanceOfRole(const std::string& arg) const {
    const size_t hash = arg.rfind('#');
    if (hash == std::string::npos) return false;
    const Role* role = spec_.findRole(arg.substr(0, hash));
    if (!role || role->cardinality < 2) return false;
    try {
      const int index = std::stoi(arg.substr(hash + 1));
      return index >= 1 && index <= role->cardinality && std::to_string(index) == arg.substr(hash + 1);
    } catch (const std::exception&) {
      return false;
    }
  }

  void checkAligned(const std::vector<const Role*>& roles, const std::string& path) {
    int cardinality = 1;
    for (const Role* role : roles) {
      if (role->cardinality == 1) continue;
      if (cardinality != 1 && role->cardinality != cardinality) {
        diagnostics_.add(path, "roles of cardinality " + std::to_string(cardinality) + " and " +
                                   std::to_string(role->cardinality) +
                                   " cannot be paired instance by instance (use all_instances, or equal cardinalities)");
        return;
      }
      cardinality = role->cardinality;
    }
  }

  void checkUnique(const std::vector<std::string>& items, const std::string& path, const std::string& what) {
    std::set<std::string> seen;
    for (const auto& item : items) {
      if (!seen.insert(item).second) diagnostics_.add(path, "duplicate " + what + " '" + item + "'");
    }
  }

  // Instances shared by two constraints: overlapping distinct and sharing
  // constraints would demand and forbid the same object for one pair.
  void checkContradictions() {
    for (size_t i = 0; i < spec_.constraints.size(); ++i) {
      if (spec_.constraints[i].kind != ConstraintKind::Distinct) continue;
      for (size_t j = 0; j < spec_.constraints.size(); ++j) {
        const auto kind = spec_.constraints[j].kind;
        if (kind != ConstraintKind::MayShare && kind != ConstraintKind::Reuse) continue;
        int shared_instances = 0;
        for (const auto& id : spec_.constraints[i].roles) {
          const auto& other = spec_.constraints[j].roles;
          const Role* role = spec_.findRole(id);
          if (role && std::find(other.begin(), other.end(), id) != other.end()) shared_instances += role->cardinality;
        }
        if (shared_instances >= 2) {
          diagnostics_.add(constraint_paths_[i], std::string("contradicts ") + constraint_paths_[j] +
                                                     ": the same role instances are both distinct and " +
                                                     constraintKindName(kind));
        }
      }
    }
  }

  Diagnostics diagnostics_;
  const PredicateRegistry& predicates_;
  TaskSpec spec_;
  std::vector<std::string> constraint_paths_;
};

Json paramsToJson(const Params& params) {
  Json object = Json::object();
  for (const auto& [key, value] : params) object[key] = value;
  return object;
}

}  // namespace

TaskSpec taskSpecFromJson(const Json& document, const std::string& source, const PredicateRegistry& predicates) {
  return SpecParser(source, predicates).parse(document);
}

TaskSpec loadTaskSpec(const std::string& path, const PredicateRegistry& predicates) {
  return taskSpecFromJson(loadDocument(path), path, predicates);
}

Json taskSpecToJson(const TaskSpec& spec) {
  Json roles = Json::array(), relations = Json::array(), constraints = Json::array(), goals = Json::array();
  for (const auto& role : spec.roles) {
    Json unary = Json::array();
    for (const auto& requirement : role.requirements) {
      unary.push_back({{"predicate", requirement.predicate}, {"params", paramsToJson(requirement.params)}});
    }
    roles.push_back({{"id", role.id}, {"categories", role.categories}, {"cardinality", role.cardinality},
                     {"unary", unary}});
  }
  for (const auto& relation : spec.relations) {
    relations.push_back({{"role_a", relation.role_a}, {"role_b", relation.role_b}, {"predicate", relation.predicate},
                         {"pairing", relation.pairing == Pairing::PerInstance ? "per_instance" : "all_instances"},
                         {"params", paramsToJson(relation.params)}});
  }
  for (const auto& constraint : spec.constraints) {
    Json object{{"kind", constraintKindName(constraint.kind)}, {"roles", constraint.roles}};
    if (constraint.kind == ConstraintKind::SetLevel) {
      object["predicate"] = constraint.predicate;
      object["params"] = paramsToJson(constraint.params);
    }
    constraints.push_back(object);
  }
  for (const auto& goal : spec.goals) goals.push_back({{"predicate", goal.predicate}, {"args", goal.args}});
  return {{"goal_text", spec.goal_text}, {"roles", roles}, {"relations", relations}, {"constraints", constraints},
          {"goals", goals}, {"constants", spec.constants}, {"vocabulary", spec.vocabulary},
          {"region_order", spec.region_order}};
}

}  // namespace grab_tamp::core
