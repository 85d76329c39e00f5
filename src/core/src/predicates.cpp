#include "grab_tamp/core/predicates.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace grab_tamp::core {

const char* truthName(Truth truth) {
  switch (truth) {
    case Truth::Satisfied: return "satisfied";
    case Truth::Violated: return "violated";
    case Truth::Unknown: return "unknown";
  }
  return "unknown";
}

const char* arityName(PredicateArity arity) {
  switch (arity) {
    case PredicateArity::Unary: return "unary";
    case PredicateArity::Binary: return "binary";
    case PredicateArity::Set: return "set";
  }
  return "unary";
}

namespace {

template <typename... Args>
std::string format(const char* pattern, Args... args) {
  char text[200];
  std::snprintf(text, sizeof(text), pattern, args...);
  return text;
}

// Accumulates the conditions of one predicate into a three-valued result.
class Conditions {
 public:
  explicit Conditions(double z) : z_(z) {}

  // Requires lhs <= rhs (e.g. "utensil width + clearance" <= "opening").
  Conditions& atMost(const std::string& what, const MaybeQuantity& lhs, const MaybeQuantity& rhs, const char* unit) {
    return compare(what, lhs, rhs, unit, "<=");
  }
  Conditions& atLeast(const std::string& what, const MaybeQuantity& lhs, const MaybeQuantity& rhs, const char* unit) {
    return compare(what, lhs, rhs, unit, ">=");
  }
  // Recognition now and then reads another type than there is. Two readings
  // that agree are unlikely both wrong; a disagreement is one misreading
  // away, and refutes only once each side is read the same way more often.
  Conditions& sameType(const std::string& what, const Tip& a, const Tip& b) {
    if (a.type.empty() || b.type.empty()) return unknown("no " + what + " evidence");
    const std::string both = what + " '" + a.type + "' vs '" + b.type + "'";
    if (a.type == b.type) return satisfied(both + " matches", 1.0);
    if (!tipTypeSettled(a) || !tipTypeSettled(b))
      return unknown(both + " differs, but one misreading may explain it: another look may settle it");
    return violated(both + " does not match", -1.0);
  }

  CheckResult result() const {
    if (!violated_.empty()) return {Truth::Violated, margin_, violated_};
    if (!unknown_.empty()) return {Truth::Unknown, 0.0, unknown_};
    return {Truth::Satisfied, margin_, tightest_};
  }

 private:
  Conditions& compare(const std::string& what, const MaybeQuantity& lhs, const MaybeQuantity& rhs, const char* unit,
                      const char* relation) {
    if (!lhs || !rhs) return unknown("no evidence for " + what);
    const bool at_most = relation[0] == '<';
    const double slack = at_most ? rhs->value - lhs->value : lhs->value - rhs->value;
    const double stddev = std::hypot(lhs->stddev, rhs->stddev);
    const std::string values = what + format(" = %.4g vs %.4g %s", lhs->value, rhs->value, unit);
    if (std::abs(slack) < z_ * stddev) {
      return unknown(values + format(" is too uncertain (slack %.4g, stddev %.4g)", slack, stddev));
    }
    const double relative = slack / std::max(std::abs(rhs->value), 1e-9);
    if (slack >= 0.0) return satisfied(values + " (" + relation + " holds)", relative);
    return violated(values + format(" (needs %s, off by %.4g %s)", relation, -slack, unit), relative);
  }
  Conditions& satisfied(const std::string& detail, double margin) {
    if (margin < margin_) {
      margin_ = margin;
      tightest_ = detail;
    }
    return *this;
  }
  Conditions& violated(const std::string& detail, double margin) {
    if (!violated_.empty()) violated_ += "; ";
    violated_ += detail;
    margin_ = std::min(margin_, margin);
    return *this;
  }
  Conditions& unknown(const std::string& detail) {
    if (!unknown_.empty()) unknown_ += "; ";
    unknown_ += detail;
    return *this;
  }

  double z_;
  double margin_ = std::numeric_limits<double>::infinity();
  std::string tightest_, violated_, unknown_;
};

MaybeQuantity constant(double value) { return Quantity{value, 0.0}; }

MaybeQuantity footprintArea(const ObjectEvidence& e) {
  if (!e.extents.length || !e.extents.width) return std::nullopt;
  return *e.extents.length * *e.extents.width;
}

MaybeQuantity planarDistance(const ObjectEvidence& a, const ObjectEvidence& b) {
  return constant(std::hypot(a.position[0] - b.position[0], a.position[1] - b.position[1]));
}

MaybeQuantity plus(const MaybeQuantity& q, double offset) {
  if (!q) return std::nullopt;
  return Quantity{q->value + offset, q->stddev};
}

MaybeQuantity ratio(const MaybeQuantity& a, const MaybeQuantity& b) {
  if (!a || !b || b->value <= 0.0) return std::nullopt;
  return *a / *b;
}

MaybeQuantity absoluteDifference(const MaybeQuantity& a, const MaybeQuantity& b) {
  if (!a || !b) return std::nullopt;
  Quantity difference = *a - *b;
  difference.value = std::abs(difference.value);
  return difference;
}

// Each item fits the support's top and all items together fit its free area.
CheckResult fitsSetOn(const EvidenceList& args, const Params& p, double z) {
  Conditions conditions(z);
  const ObjectEvidence& support = *args.front();
  EvidenceList items;
  for (size_t i = 1; i < args.size(); ++i) {
    if (std::find(items.begin(), items.end(), args[i]) == items.end()) items.push_back(args[i]);
  }
  MaybeQuantity total_area = constant(0.0);
  for (const ObjectEvidence* item : items) {
    conditions.atMost(item->id + " length + edge margin", plus(item->extents.length, p.at("edge_margin")),
                      support.support.length, "m");
    conditions.atMost(item->id + " width + edge margin", plus(item->extents.width, p.at("edge_margin")),
                      support.support.width, "m");
    const MaybeQuantity area = footprintArea(*item);
    total_area = (total_area && area) ? MaybeQuantity(*total_area + *area) : std::nullopt;
  }
  const MaybeQuantity needed =
      total_area ? MaybeQuantity((1.0 / p.at("packing_efficiency")) * *total_area) : std::nullopt;
  conditions.atMost("footprint of the set / packing efficiency", needed, support.support.free_area, "m^2");
  return conditions.result();
}

std::vector<PredicateDefinition> makeBuiltins() {
  using A = PredicateArity;
  std::vector<PredicateDefinition> list;
  list.push_back({"OPEN_CAVITY", A::Unary, "has an open cavity with a wide enough opening and deep enough inside",
                  {"min_opening", "min_inner_depth"},
                  [](const EvidenceList& o, const Params& p, double z) {
                    return Conditions(z)
                        .atLeast("opening", o[0]->cavity.opening, constant(p.at("min_opening")), "m")
                        .atLeast("inner depth", o[0]->cavity.inner_depth, constant(p.at("min_inner_depth")), "m")
                        .result();
                  }});
  list.push_back({"ELONGATED_OBJECT", A::Unary, "is long and slender (length and length/width ratio)",
                  {"min_length", "min_elongation"},
                  [](const EvidenceList& o, const Params& p, double z) {
                    const Extents& e = o[0]->extents;
                    return Conditions(z)
                        .atLeast("length", e.length, constant(p.at("min_length")), "m")
                        .atLeast("length/width", ratio(e.length, e.width), constant(p.at("min_elongation")), "")
                        .result();
                  }});
  list.push_back({"PLANAR_SUPPORT", A::Unary, "has a flat top large enough to place things on, at a usable height",
                  {"min_area", "min_height", "max_height"},
                  [](const EvidenceList& o, const Params& p, double z) {
                    const SupportTop& s = o[0]->support;
                    return Conditions(z)
                        .atLeast("top area", s.area, constant(p.at("min_area")), "m^2")
                        .atLeast("top height", s.height, constant(p.at("min_height")), "m")
                        .atMost("top height", s.height, constant(p.at("max_height")), "m")
                        .result();
                  }});
  list.push_back({"GRASPABLE", A::Unary, "has a part the parallel gripper can close on",
                  {"min_grasp_width", "max_grasp_width"},
                  [](const EvidenceList& o, const Params& p, double z) {
                    return Conditions(z)
                        .atLeast("grasp width", o[0]->grasp_width, constant(p.at("min_grasp_width")), "m")
                        .atMost("grasp width", o[0]->grasp_width, constant(p.at("max_grasp_width")), "m")
                        .result();
                  }});
  list.push_back({"INSERTABLE_IN", A::Binary, "the first object's cross-section passes the second's opening",
                  {"clearance"},
                  [](const EvidenceList& o, const Params& p, double z) {
                    return Conditions(z)
                        .atMost("width + clearance vs opening", plus(o[0]->extents.width, p.at("clearance")),
                                o[1]->cavity.opening, "m")
                        .result();
                  }});
  list.push_back({"REACHES_BOTTOM", A::Binary,
                  "the first object is long enough to reach the second's bottom and still be held above the rim",
                  {"min_protrusion"},
                  [](const EvidenceList& o, const Params& p, double z) {
                    return Conditions(z)
                        .atLeast("length vs inner depth + protrusion", o[0]->extents.length,
                                 plus(o[1]->cavity.inner_depth, p.at("min_protrusion")), "m")
                        .result();
                  }});
  list.push_back({"FITS_ON", A::Binary, "the first object's footprint fits the second's top surface",
                  {"edge_margin"},
                  [](const EvidenceList& o, const Params& p, double z) {
                    const SupportTop& s = o[1]->support;
                    return Conditions(z)
                        .atMost("length + edge margin vs top length", plus(o[0]->extents.length, p.at("edge_margin")),
                                s.length, "m")
                        .atMost("width + edge margin vs top width", plus(o[0]->extents.width, p.at("edge_margin")),
                                s.width, "m")
                        .atMost("footprint vs free area", footprintArea(*o[0]), s.free_area, "m^2")
                        .result();
                  }});
  list.push_back({"NEAR_SEAT", A::Binary, "the first object (a support) is within reach of the second (a seat)",
                  {"max_distance"},
                  [](const EvidenceList& o, const Params& p, double z) {
                    return Conditions(z)
                        .atMost("planar distance", planarDistance(*o[0], *o[1]), constant(p.at("max_distance")), "m")
                        .result();
                  }});
  list.push_back({"FITS_TOOL_HEAD", A::Binary, "the first object's tip matches the second's head in type and size",
                  {"size_tolerance"},
                  [](const EvidenceList& o, const Params& p, double z) {
                    return Conditions(z)
                        .sameType("tip type", o[0]->tip, o[1]->tip)
                        .atMost("tip size difference", absoluteDifference(o[0]->tip.size, o[1]->tip.size),
                                constant(p.at("size_tolerance")), "m")
                        .result();
                  }});
  list.push_back({"FITS_IN", A::Binary, "the first object's shank fits the second's hole with little play",
                  {"max_clearance"},
                  [](const EvidenceList& o, const Params& p, double z) {
                    const MaybeQuantity &shank = o[0]->nominal_size, &hole = o[1]->nominal_size;
                    const MaybeQuantity loosest = hole ? MaybeQuantity(plus(hole, -p.at("max_clearance"))) : std::nullopt;
                    return Conditions(z)
                        .atMost("shank size vs hole size", shank, hole, "m")
                        .atLeast("shank size vs hole size - max clearance", shank, loosest, "m")
                        .result();
                  }});
  list.push_back({"NEAR_WORKPIECE", A::Binary, "the first object is within working distance of the second",
                  {"max_distance"},
                  [](const EvidenceList& o, const Params& p, double z) {
                    return Conditions(z)
                        .atMost("planar distance", planarDistance(*o[0], *o[1]), constant(p.at("max_distance")), "m")
                        .result();
                  }});
  list.push_back({"FITS_SET_ON", A::Set,
                  "the objects of the other roles fit together on the first role's support",
                  {"edge_margin", "packing_efficiency"}, fitsSetOn});
  return list;
}

}  // namespace

const std::vector<PredicateDefinition>& builtinPredicates() {
  static const std::vector<PredicateDefinition> kBuiltins = makeBuiltins();
  return kBuiltins;
}

PredicateRegistry PredicateRegistry::fromDocument(const Json& document, const std::string& source) {
  Diagnostics diagnostics(source);
  PredicateRegistry registry;
  registry.definitions_ = builtinPredicates();
  FieldReader root(document, "", diagnostics);
  diagnostics.throwIfAny();
  root.rejectUnknownKeys({"uncertainty", "predicates"});

  if (root.has("uncertainty")) {
    FieldReader uncertainty(document.at("uncertainty"), "uncertainty", diagnostics);
    uncertainty.rejectUnknownKeys({"z"});
    registry.z_ = uncertainty.optionalNumber("z", 0.0);
    if (registry.z_ < 0.0) diagnostics.add("uncertainty.z", "must be >= 0");
  } else {
    diagnostics.add("uncertainty", "required field is missing");
  }

  const Json empty = Json::object();
  const Json& predicates = root.has("predicates") ? document.at("predicates") : empty;
  if (!root.has("predicates")) diagnostics.add("predicates", "required field is missing");
  FieldReader table(predicates, "predicates", diagnostics);
  std::vector<std::string> names;
  for (const auto& definition : registry.definitions_) names.push_back(definition.name);
  table.rejectUnknownKeys(names);
  for (const auto& definition : registry.definitions_) {
    const std::string path = childPath("predicates", definition.name);
    if (!table.has(definition.name)) {
      diagnostics.add(path, "thresholds missing for predicate");
      continue;
    }
    FieldReader entry(predicates.at(definition.name), path, diagnostics);
    entry.rejectUnknownKeys(definition.threshold_names);
    Params& params = registry.thresholds_[definition.name];
    for (const auto& threshold : definition.threshold_names) {
      auto value = entry.optionalNumber(threshold);
      if (!value) {
        if (!entry.has(threshold)) diagnostics.add(childPath(path, threshold), "required threshold is missing");
        continue;
      }
      params[threshold] = *value;
    }
  }
  diagnostics.throwIfAny();
  return registry;
}

PredicateRegistry PredicateRegistry::load(const std::string& path) { return fromDocument(loadDocument(path), path); }

const PredicateDefinition* PredicateRegistry::find(const std::string& name) const {
  for (const auto& definition : definitions_) {
    if (definition.name == name) return &definition;
  }
  return nullptr;
}

std::vector<std::string> PredicateRegistry::names() const {
  std::vector<std::string> list;
  for (const auto& definition : definitions_) list.push_back(definition.name);
  return list;
}

Params PredicateRegistry::thresholds(const std::string& name, const Params& overrides) const {
  Params merged = thresholds_.at(name);
  for (const auto& [key, value] : overrides) merged[key] = value;
  return merged;
}

CheckResult PredicateRegistry::evaluate(const PredicateDefinition& predicate, const EvidenceList& args,
                                        const Params& params) const {
  return predicate.evaluate(args, params, z_);
}

}  // namespace grab_tamp::core
