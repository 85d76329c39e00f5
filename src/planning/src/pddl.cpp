#include "grab_tamp/planning/pddl.h"

#include <algorithm>
#include <set>

#include "grab_tamp/core/document.h"

namespace grab_tamp::planning {
namespace {

const std::set<std::string> kSupportedRequirements = {":strips", ":typing", ":negative-preconditions", ":equality"};
const std::set<std::string> kKnownRequirements = {
    ":disjunctive-preconditions", ":existential-preconditions", ":universal-preconditions",
    ":quantified-preconditions", ":conditional-effects", ":adl", ":fluents", ":numeric-fluents",
    ":object-fluents", ":durative-actions", ":duration-inequalities", ":continuous-effects",
    ":derived-predicates", ":timed-initial-literals", ":preferences", ":constraints", ":action-costs"};

// Collects "file:line:column: problem" messages and throws them together.
class Problems {
 public:
  explicit Problems(std::string source) : source_(std::move(source)) {}
  void add(SourcePos pos, const std::string& problem) {
    messages_.push_back(source_ + ":" + std::to_string(pos.line) + ":" + std::to_string(pos.column) + ": " + problem);
  }
  void throwIfAny() const {
    if (!messages_.empty()) throw core::InputError(messages_);
  }

 private:
  std::string source_;
  std::vector<std::string> messages_;
};

bool isVariable(const std::string& name) { return !name.empty() && name[0] == '?'; }

bool isName(const SExpr& expression) { return !expression.is_list && !expression.atom.empty() && expression.atom[0] != ':'; }

// What both parsers share: typed lists, literals and the requirement gates.
class ParserBase {
 protected:
  explicit ParserBase(const std::string& source) : problems_(source) {}

  void readRequirements(const SExpr& section, std::vector<std::string>& requirements) {
    for (size_t i = 1; i < section.items.size(); ++i) {
      const SExpr& item = section.items[i];
      if (item.is_list) {
        problems_.add(item.pos, "expected a requirement such as :strips");
        continue;
      }
      if (kSupportedRequirements.count(item.atom)) {
        requirements.push_back(item.atom);
      } else if (kKnownRequirements.count(item.atom)) {
        problems_.add(item.pos, "requirement " + item.atom + " is not supported (supported: :strips, :typing, "
                                ":negative-preconditions, :equality)");
      } else {
        problems_.add(item.pos, "unknown requirement '" + item.atom + "'");
      }
    }
  }

  bool has(const std::string& requirement) const {
    return std::find(requirements_->begin(), requirements_->end(), requirement) != requirements_->end();
  }

  // "a b - t c": names with an optional type; untyped names are objects.
  std::vector<TypedName> readTypedList(const std::vector<SExpr>& items, size_t first, const char* what) {
    std::vector<TypedName> list;
    size_t untyped_from = 0;
    for (size_t i = first; i < items.size(); ++i) {
      const SExpr& item = items[i];
      if (item.isAtom("-")) {
        if (!has(":typing")) problems_.add(item.pos, "typed " + std::string(what) + " need requirement :typing");
        if (i + 1 >= items.size()) {
          problems_.add(item.pos, "'-' must be followed by a type");
          break;
        }
        const SExpr& type = items[++i];
        if (type.is_list) {
          problems_.add(type.pos, type.head() == "either" ? "(either ...) types are not supported"
                                                          : "expected a type name after '-'");
          continue;
        }
        for (size_t k = untyped_from; k < list.size(); ++k) list[k].type = type.atom;
        untyped_from = list.size();
        continue;
      }
      if (!isName(item)) {
        problems_.add(item.pos, "expected a name in the list of " + std::string(what) + ", found " + toString(item));
        continue;
      }
      list.push_back({item.atom, kRootType, item.pos});
    }
    return list;
  }

  // A name without '?' among parameters would silently be one more parameter.
  void requireVariables(const std::vector<TypedName>& names, const std::string& of) {
    for (const auto& name : names)
      if (name.name.empty() || name.name[0] != '?')
        problems_.add(name.pos, "'" + name.name + "' in the parameters of " + of + " is no variable: a parameter starts with '?'");
  }

  void rejectDuplicates(const std::vector<TypedName>& names, const char* what) {
    std::set<std::string> seen;
    for (const auto& name : names)
      if (!seen.insert(name.name).second) problems_.add(name.pos, "duplicate " + std::string(what) + " '" + name.name + "'");
  }

  // A goal description: a conjunction of atoms, negated atoms and equalities.
  void readCondition(const SExpr& expression, std::vector<Literal>& literals, const char* where) {
    if (!expression.is_list) {
      problems_.add(expression.pos, std::string("expected a condition in ") + where + ", found '" + expression.atom + "'");
      return;
    }
    if (expression.items.empty()) return;  // "()" is the empty conjunction
    const std::string& head = expression.head();
    if (head == "and") {
      for (size_t i = 1; i < expression.items.size(); ++i) readCondition(expression.items[i], literals, where);
      return;
    }
    if (head == "or" || head == "imply") return refuse(expression, ":disjunctive-preconditions");
    if (head == "exists") return refuse(expression, ":existential-preconditions");
    if (head == "forall") return refuse(expression, ":universal-preconditions");
    if (head == "not") {
      if (expression.items.size() != 2 || !expression.items[1].is_list) {
        problems_.add(expression.pos, "(not ...) takes exactly one atom");
        return;
      }
      auto literal = readAtom(expression.items[1]);
      if (!literal) return;
      literal->negated = true;
      if (!literal->isEquality() && !has(":negative-preconditions"))
        problems_.add(expression.pos, "negative condition " + toString(*literal) + " needs requirement :negative-preconditions");
      literals.push_back(*literal);
      return;
    }
    if (auto literal = readAtom(expression)) literals.push_back(*literal);
  }

  std::optional<Literal> readAtom(const SExpr& expression) {
    const std::string& head = expression.head();
    if (head.empty()) {
      problems_.add(expression.pos, "expected an atom (predicate arg ...), found " + toString(expression));
      return std::nullopt;
    }
    Literal literal;
    literal.predicate = head;
    literal.pos = expression.pos;
    for (size_t i = 1; i < expression.items.size(); ++i) {
      const SExpr& arg = expression.items[i];
      if (!isName(arg)) {
        problems_.add(arg.pos, "expected a variable or object name in " + toString(expression));
        return std::nullopt;
      }
      literal.args.push_back(arg.atom);
    }
    if (literal.isEquality()) {
      if (!has(":equality")) problems_.add(expression.pos, "equality needs requirement :equality");
      if (literal.args.size() != 2) problems_.add(expression.pos, "(= a b) takes exactly two terms");
    }
    return literal;
  }

  // Checks the predicate, arity and argument types of an atom; `types` holds
  // each argument's type ("" when it is not defined). A variable's type may
  // also be a supertype of the parameter's (the atom then holds for some
  // bindings only); an object's type must fit.
  void checkAtom(const Domain& domain, const Literal& literal, const std::vector<std::string>& types, bool of_objects,
                 const std::string& context) {
    const PredicateSchema* predicate = domain.findPredicate(literal.predicate);
    if (!predicate) {
      problems_.add(literal.pos, "undefined predicate '" + literal.predicate + "'" + context);
      return;
    }
    if (predicate->parameters.size() != literal.args.size()) {
      problems_.add(literal.pos, "predicate '" + literal.predicate + "' takes " + std::to_string(predicate->parameters.size()) +
                                     " arguments, " + toString(literal) + " has " + std::to_string(literal.args.size()) + context);
      return;
    }
    for (size_t i = 0; i < types.size(); ++i) {
      const std::string& expected = predicate->parameters[i].type;
      if (types[i].empty() || domain.isSubtype(types[i], expected) || (!of_objects && domain.isSubtype(expected, types[i])))
        continue;
      problems_.add(literal.pos, literal.args[i] + " has type " + types[i] + " but argument " + std::to_string(i + 1) + " of '" +
                                     literal.predicate + "' has type " + expected + context);
    }
  }

  void refuse(const SExpr& expression, const char* requirement) {
    problems_.add(expression.pos, "(" + expression.head() + " ...) needs requirement " + requirement + ", which is not supported");
  }

  Problems problems_;
  const std::vector<std::string>* requirements_ = nullptr;
};

const SExpr& expectDefine(const std::vector<SExpr>& expressions, const std::string& source, const char* kind) {
  Problems problems(source);
  if (expressions.size() != 1 || expressions[0].head() != "define" || expressions[0].items.size() < 2 ||
      expressions[0].items[1].head() != kind || expressions[0].items[1].items.size() != 2) {
    problems.add(expressions.empty() ? SourcePos{} : expressions[0].pos,
                 std::string("expected exactly one (define (") + kind + " NAME) ...)");
    problems.throwIfAny();
  }
  return expressions[0];
}

class DomainParser : ParserBase {
 public:
  explicit DomainParser(const std::string& source) : ParserBase(source) { domain_.source = source; }

  Domain parse(const std::vector<SExpr>& expressions) {
    const SExpr& define = expectDefine(expressions, domain_.source, "domain");
    domain_.name = define.items[1].items[1].atom;
    requirements_ = &domain_.requirements;
    domain_.type_parent[kRootType] = "";
    for (size_t i = 2; i < define.items.size(); ++i) readSection(define.items[i]);
    problems_.throwIfAny();  // the checks below rely on a well-formed structure
    checkTypes();
    checkPredicates();
    for (const auto& action : domain_.actions) checkAction(action);
    problems_.throwIfAny();
    return domain_;
  }

 private:
  void readSection(const SExpr& section) {
    const std::string& head = section.head();
    if (head == ":requirements") return readRequirements(section, domain_.requirements);
    if (head == ":types") return readTypes(section);
    if (head == ":constants") {
      auto constants = readTypedList(section.items, 1, "constants");
      domain_.constants.insert(domain_.constants.end(), constants.begin(), constants.end());
      return;
    }
    if (head == ":predicates") return readPredicates(section);
    if (head == ":action") return readAction(section);
    if (head == ":functions") return refuse(section, ":numeric-fluents");
    if (head == ":derived") return refuse(section, ":derived-predicates");
    if (head == ":durative-action") return refuse(section, ":durative-actions");
    if (head == ":constraints") return refuse(section, ":constraints");
    problems_.add(section.pos, "unknown domain section " + (head.empty() ? toString(section) : "'" + head + "'"));
  }

  void readTypes(const SExpr& section) {
    if (!has(":typing")) problems_.add(section.pos, ":types needs requirement :typing");
    for (const auto& type : readTypedList(section.items, 1, "types")) {
      if (type.name == kRootType) continue;
      if (!domain_.type_parent.emplace(type.name, type.type).second)
        problems_.add(type.pos, "duplicate type '" + type.name + "'");
      type_pos_[type.name] = type.pos;
    }
  }

  void readPredicates(const SExpr& section) {
    for (size_t i = 1; i < section.items.size(); ++i) {
      const SExpr& item = section.items[i];
      if (item.head().empty()) {
        problems_.add(item.pos, "expected a predicate (name ?x - type ...)");
        continue;
      }
      // Only the parameters' number and types count: a name may repeat, as in
      // (in ?obj ?obj), which IPC domains contain and Fast Downward accepts.
      PredicateSchema predicate{item.head(), readTypedList(item.items, 1, "parameters"), item.pos};
      requireVariables(predicate.parameters, "predicate '" + predicate.name + "'");
      if (domain_.findPredicate(predicate.name)) problems_.add(item.pos, "duplicate predicate '" + predicate.name + "'");
      domain_.predicates.push_back(predicate);
    }
  }

  void readAction(const SExpr& section) {
    ActionSchema action;
    action.pos = section.pos;
    if (section.items.size() < 2 || !isName(section.items[1])) {
      problems_.add(section.pos, "(:action NAME ...) needs a name");
      return;
    }
    action.name = section.items[1].atom;
    std::set<std::string> keys;
    for (size_t i = 2; i < section.items.size(); i += 2) {
      const SExpr& key = section.items[i];
      if (key.is_list || i + 1 >= section.items.size()) {
        problems_.add(key.pos, "expected ':parameters', ':precondition' or ':effect' followed by its value");
        break;
      }
      if (!keys.insert(key.atom).second) problems_.add(key.pos, "duplicate " + key.atom + " in action " + action.name);
      const SExpr& value = section.items[i + 1];
      if (key.atom == ":parameters") {
        action.parameters = value.is_list ? readTypedList(value.items, 0, "parameters") : std::vector<TypedName>{};
        requireVariables(action.parameters, "action '" + action.name + "'");
        rejectDuplicates(action.parameters, "parameter");
      } else if (key.atom == ":precondition") {
        readCondition(value, action.precondition, "a precondition");
      } else if (key.atom == ":effect") {
        readEffect(value, action);
      } else {
        problems_.add(key.pos, "unknown action key '" + key.atom + "'");
      }
    }
    if (domain_.findAction(action.name)) problems_.add(section.pos, "duplicate action '" + action.name + "'");
    domain_.actions.push_back(action);
  }

  void readEffect(const SExpr& expression, ActionSchema& action) {
    const std::string& head = expression.head();
    if (expression.is_list && expression.items.empty()) return;
    if (head == "and") {
      for (size_t i = 1; i < expression.items.size(); ++i) readEffect(expression.items[i], action);
      return;
    }
    if (head == "when") return refuse(expression, ":conditional-effects");
    if (head == "forall") return refuse(expression, ":conditional-effects");
    if (head == "increase" || head == "decrease" || head == "assign") return refuse(expression, ":action-costs");
    const bool negated = head == "not";
    if (negated && (expression.items.size() != 2 || !expression.items[1].is_list)) {
      problems_.add(expression.pos, "(not ...) takes exactly one atom");
      return;
    }
    auto literal = readAtom(negated ? expression.items[1] : expression);
    if (!literal) return;
    if (literal->isEquality()) problems_.add(literal->pos, "an effect cannot be an equality");
    else (negated ? action.del : action.add).push_back(*literal);
  }

  void checkTypes() {
    for (const auto& [type, parent] : domain_.type_parent) {
      if (type == kRootType) continue;
      if (!domain_.hasType(parent)) {
        problems_.add(type_pos_[type], "type '" + type + "' has undefined parent type '" + parent + "'");
        continue;
      }
      std::string ancestor = parent;
      for (size_t depth = 0; !ancestor.empty() && depth <= domain_.type_parent.size(); ++depth) {
        if (ancestor == type) {
          problems_.add(type_pos_[type], "type '" + type + "' is its own ancestor");
          break;
        }
        ancestor = domain_.hasType(ancestor) ? domain_.type_parent.at(ancestor) : "";
      }
    }
    for (const auto& constant : domain_.constants) checkTypeName(constant);
    rejectDuplicates(domain_.constants, "constant");
  }

  void checkTypeName(const TypedName& name) {
    if (!domain_.hasType(name.type)) problems_.add(name.pos, "undefined type '" + name.type + "' of '" + name.name + "'");
  }

  void checkPredicates() {
    for (const auto& predicate : domain_.predicates)
      for (const auto& parameter : predicate.parameters) checkTypeName(parameter);
  }

  void checkAction(const ActionSchema& action) {
    for (const auto& parameter : action.parameters) checkTypeName(parameter);
    const auto check = [&](const Literal& literal) { checkLiteral(literal, action); };
    std::for_each(action.precondition.begin(), action.precondition.end(), check);
    std::for_each(action.add.begin(), action.add.end(), check);
    std::for_each(action.del.begin(), action.del.end(), check);
  }

  void checkLiteral(const Literal& literal, const ActionSchema& action) {
    const std::string context = " in action " + action.name;
    std::vector<std::string> types;
    for (const auto& arg : literal.args) {
      const std::string type = termType(arg, action);
      if (type.empty()) {
        problems_.add(literal.pos, (isVariable(arg) ? "unbound variable " : "undefined constant ") + arg + " in " +
                                       toString(literal) + context);
      }
      types.push_back(type);
    }
    if (!literal.isEquality()) checkAtom(domain_, literal, types, false, context);
  }

  // The type of a variable or constant, or "" when it is not defined.
  std::string termType(const std::string& term, const ActionSchema& action) const {
    const auto& names = isVariable(term) ? action.parameters : domain_.constants;
    for (const auto& name : names)
      if (name.name == term) return name.type;
    return "";
  }

  Domain domain_;
  std::map<std::string, SourcePos> type_pos_;
};

class ProblemParser : ParserBase {
 public:
  ProblemParser(const std::string& source, const Domain& domain) : ParserBase(source), domain_(domain) {
    problem_.source = source;
  }

  Problem parse(const std::vector<SExpr>& expressions) {
    const SExpr& define = expectDefine(expressions, problem_.source, "problem");
    problem_.name = define.items[1].items[1].atom;
    requirements_ = &requirements_storage_;
    requirements_storage_ = domain_.requirements;
    bool has_goal = false;
    for (size_t i = 2; i < define.items.size(); ++i) has_goal |= readSection(define.items[i]);
    if (!has_goal) problems_.add(define.pos, "the problem has no (:goal ...)");
    problems_.throwIfAny();
    checkObjects();
    for (const auto& atom : problem_.init) checkGround(atom, "the initial state");
    for (const auto& literal : problem_.goal) checkGround(literal, "the goal");
    problems_.throwIfAny();
    return problem_;
  }

 private:
  // Returns true for the goal section.
  bool readSection(const SExpr& section) {
    const std::string& head = section.head();
    if (head == ":domain") {
      if (section.items.size() != 2 || section.items[1].atom != domain_.name)
        problems_.add(section.pos, "the problem is for domain '" + (section.items.size() > 1 ? section.items[1].atom : "") +
                                       "', not '" + domain_.name + "' (" + domain_.source + ")");
      problem_.domain_name = domain_.name;
    } else if (head == ":requirements") {
      readRequirements(section, requirements_storage_);
    } else if (head == ":objects") {
      auto objects = readTypedList(section.items, 1, "objects");
      problem_.objects.insert(problem_.objects.end(), objects.begin(), objects.end());
    } else if (head == ":init") {
      readInit(section);
    } else if (head == ":goal") {
      if (section.items.size() != 2) problems_.add(section.pos, "(:goal ...) takes exactly one condition");
      else readCondition(section.items[1], problem_.goal, "the goal");
      return true;
    } else if (head == ":metric") {
      refuse(section, ":action-costs");
    } else if (head == ":constraints") {
      refuse(section, ":constraints");
    } else {
      problems_.add(section.pos, "unknown problem section " + (head.empty() ? toString(section) : "'" + head + "'"));
    }
    return false;
  }

  void readInit(const SExpr& section) {
    for (size_t i = 1; i < section.items.size(); ++i) {
      const SExpr& item = section.items[i];
      const bool timed = item.head() == "at" && item.items.size() == 3 && item.items[2].is_list;
      if (timed) {
        refuse(item, ":timed-initial-literals");
      } else if (item.head() == "not" || item.head() == "=") {
        problems_.add(item.pos, "the initial state lists true atoms only, found " + toString(item));
      } else if (auto atom = readAtom(item)) {
        problem_.init.push_back(*atom);
      }
    }
  }

  void checkObjects() {
    std::vector<TypedName> all = domain_.constants;
    all.insert(all.end(), problem_.objects.begin(), problem_.objects.end());
    rejectDuplicates(all, "object");
    for (const auto& object : problem_.objects) {
      if (!domain_.hasType(object.type)) problems_.add(object.pos, "undefined type '" + object.type + "' of '" + object.name + "'");
      types_[object.name] = object.type;
    }
    for (const auto& constant : domain_.constants) types_[constant.name] = constant.type;
  }

  void checkGround(const Literal& literal, const char* where) {
    std::vector<std::string> types;
    for (const auto& arg : literal.args) {
      const auto type = types_.find(arg);
      if (type == types_.end())
        problems_.add(literal.pos, (isVariable(arg) ? "variable " : "undefined object ") + arg + " in " + where + ": " + toString(literal));
      types.push_back(type == types_.end() ? "" : type->second);
    }
    if (!literal.isEquality()) checkAtom(domain_, literal, types, true, std::string(" in ") + where);
  }

  const Domain& domain_;
  Problem problem_;
  std::vector<std::string> requirements_storage_;
  std::map<std::string, std::string> types_;
};

}  // namespace

const PredicateSchema* Domain::findPredicate(const std::string& name) const {
  for (const auto& predicate : predicates)
    if (predicate.name == name) return &predicate;
  return nullptr;
}

const ActionSchema* Domain::findAction(const std::string& name) const {
  for (const auto& action : actions)
    if (action.name == name) return &action;
  return nullptr;
}

bool Domain::hasType(const std::string& type) const { return type_parent.count(type) > 0; }

bool Domain::isSubtype(const std::string& type, const std::string& ancestor) const {
  std::string current = type;
  for (size_t depth = 0; depth <= type_parent.size(); ++depth) {
    if (current == ancestor) return true;
    const auto parent = type_parent.find(current);
    if (parent == type_parent.end() || parent->second.empty()) return false;
    current = parent->second;
  }
  return false;
}

Domain parseDomain(const std::string& text, const std::string& source) {
  return DomainParser(source).parse(readSExprs(text, source));
}

Problem parseProblem(const std::string& text, const std::string& source, const Domain& domain) {
  return ProblemParser(source, domain).parse(readSExprs(text, source));
}

Domain loadDomain(const std::string& path) { return parseDomain(core::readTextFile(path), path); }

Problem loadProblem(const std::string& path, const Domain& domain) { return parseProblem(core::readTextFile(path), path, domain); }

std::vector<TypedName> allObjects(const Domain& domain, const Problem& problem) {
  std::vector<TypedName> objects = domain.constants;
  objects.insert(objects.end(), problem.objects.begin(), problem.objects.end());
  return objects;
}

Literal substitute(const Literal& literal, const std::map<std::string, std::string>& binding) {
  Literal ground = literal;
  for (auto& arg : ground.args) {
    const auto value = binding.find(arg);
    if (value != binding.end()) arg = value->second;
  }
  return ground;
}

std::string toString(const Literal& literal) {
  std::string text = "(" + literal.predicate;
  for (const auto& arg : literal.args) text += " " + arg;
  text += ")";
  return literal.negated ? "(not " + text + ")" : text;
}

}  // namespace grab_tamp::planning
