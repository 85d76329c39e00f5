#pragma once
// Builders shared by the core tests: evidence, specs from YAML text, and the
// project's own predicate configuration.
#include <string>

#include "grab_tamp/core/grounding_pipeline.h"

namespace grab_tamp::test {

using namespace grab_tamp::core;

inline const PredicateRegistry& configuredPredicates() {
  static const PredicateRegistry registry = PredicateRegistry::load(std::string(GRAB_TAMP_CONFIG_DIR) + "/predicates.yaml");
  return registry;
}

inline GroundingSettings configuredSettings() {
  return GroundingSettings::load(std::string(GRAB_TAMP_CONFIG_DIR) + "/grounding.yaml");
}

inline TaskSpec specFromYaml(const std::string& yaml, const PredicateRegistry& predicates = configuredPredicates()) {
  return taskSpecFromJson(parseYamlText(yaml, "test.yaml"), "test.yaml", predicates);
}

inline Quantity exact(double value) { return {value, 0.0}; }

// A fluent builder for one object's evidence, seen on the counter unless
// another region is named.
class Evidence {
 public:
  Evidence(const std::string& id, const std::string& label, double score = 0.9) {
    e_.id = id;
    e_.label = label;
    e_.score = score;
    e_.region = "counter";
  }
  Evidence& extents(double length, double width, double height = 0.05) {
    e_.extents = {exact(length), exact(width), exact(height)};
    return *this;
  }
  Evidence& cavity(double opening, double inner_depth) {
    e_.cavity = {exact(opening), exact(inner_depth)};
    return *this;
  }
  Evidence& support(double height, double length, double width, double free_area) {
    e_.support = {exact(height), exact(length), exact(width), exact(length * width), exact(free_area)};
    return *this;
  }
  // A tip of `type` read `times` times.
  Evidence& tip(const std::string& type, double size, int times = 1) {
    e_.tip = {type, exact(size), {}};
    if (times > 1) e_.tip.readings = {{type, times}};
    return *this;
  }
  Evidence& tip(const Tip& tip) {
    e_.tip = tip;
    return *this;
  }
  Evidence& graspWidth(double width) {
    e_.grasp_width = exact(width);
    return *this;
  }
  Evidence& nominalSize(double size) {
    e_.nominal_size = exact(size);
    return *this;
  }
  Evidence& at(double x, double y, double z = 0.0) {
    e_.position = {x, y, z};
    return *this;
  }
  Evidence& region(const std::string& region) {
    e_.region = region;
    return *this;
  }
  operator ObjectEvidence() const { return e_; }

 private:
  ObjectEvidence e_;
};

inline ObservedGraph graphOf(const std::vector<ObjectEvidence>& objects) {
  ObservedGraph graph;
  graph.update(objects);
  return graph;
}

// Grounds at the binary level with the project's settings.
inline GroundingOutcome ground(const TaskSpec& spec, const ObservedGraph& graph,
                               VerificationLevel level = VerificationLevel::Binary, bool list_all = true) {
  return groundTask(spec, graph, configuredPredicates(), configuredSettings(), level, list_all);
}

inline std::string assigned(const GroundingOutcome& outcome, const std::string& instance) {
  for (const auto& [role, object] : outcome.grounding) {
    if (role == instance) return object;
  }
  return "";
}

// The messages of the InputError that `parse` throws, or "" if it throws none.
template <typename Parse>
std::string inputErrorOf(Parse parse) {
  try {
    parse();
  } catch (const core::InputError& error) {
    return error.what();
  }
  return "";
}

}  // namespace grab_tamp::test
