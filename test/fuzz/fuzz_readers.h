#pragma once
// The input readers a hostile file reaches, each run on raw bytes: the task
// spec, the observed graph, the scene variant, and a PDDL domain or problem
// together with its grounding. A reader may refuse its input with an
// InputError (or, grounding, with the deadline): that is its answer to bad
// bytes. Anything else escapes, and the fuzzer or the mutation test reports
// it. Each returns whether the input was read (not refused).
#include <string>

#include "grab_tamp/core/document.h"
#include "grab_tamp/core/input_error.h"
#include "grab_tamp/core/observed_graph.h"
#include "grab_tamp/core/predicates.h"
#include "grab_tamp/core/task_spec.h"
#include "grab_tamp/planning/grounder.h"
#include "grab_tamp/planning/pddl.h"
#include "grab_tamp/sim/scene.h"

namespace grab_tamp::fuzz {

// Grounding a problem read from a fuzzed file stops here, seconds.
constexpr double kGroundingSeconds = 1.0;

template <typename Read>
bool readOrRefuse(Read read) {
  try {
    read();
    return true;
  } catch (const core::InputError&) {
  } catch (const planning::DeadlinePassed&) {
  }
  return false;
}

inline const core::PredicateRegistry& predicates() {
  static const core::PredicateRegistry registry = core::PredicateRegistry::load(GRAB_TAMP_CONFIG_DIR "/predicates.yaml");
  return registry;
}

inline bool readTaskSpec(const std::string& bytes) {
  return readOrRefuse([&] { core::taskSpecFromJson(core::parseYamlText(bytes, "spec.yaml"), "spec.yaml", predicates()); });
}

inline bool readObservedGraph(const std::string& bytes) {
  return readOrRefuse([&] { core::graphFromJson(core::parseJsonText(bytes, "graph.json"), "graph.json"); });
}

inline bool readVariant(const std::string& bytes) {
  static const sim::SceneDomain kitchen = sim::SceneDomain::load(GRAB_TAMP_SCENES_DIR, "kitchen");
  return readOrRefuse([&] { sim::Variant::fromDocument(core::parseYamlText(bytes, "k99.yaml"), "k99.yaml", kitchen); });
}

inline const std::string& gripperDomain() {
  static const std::string text = core::readTextFile(GRAB_TAMP_PDDL_DIR "/gripper-domain.pddl");
  return text;
}

inline const std::string& gripperProblem() {
  static const std::string text = core::readTextFile(GRAB_TAMP_PDDL_DIR "/gripper-4.pddl");
  return text;
}

inline bool groundPddl(const std::string& domain_text, const std::string& problem_text) {
  return readOrRefuse([&] {
    const planning::Domain domain = planning::parseDomain(domain_text, "d.pddl");
    planning::groundTask(domain, planning::parseProblem(problem_text, "p.pddl", domain), planning::Deadline(kGroundingSeconds));
  });
}

// A fuzzed domain with gripper's problem, and gripper's domain with a fuzzed problem.
inline bool readPddlDomain(const std::string& bytes) { return groundPddl(bytes, gripperProblem()); }
inline bool readPddlProblem(const std::string& bytes) { return groundPddl(gripperDomain(), bytes); }

}  // namespace grab_tamp::fuzz
