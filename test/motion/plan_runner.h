#pragma once
// A variant's whole trial in one process, for the plan benchmark and the
// tests that run plans to their goals: perception of the rendered views,
// region by region in the FM's order (pi_R, then the domain's) while the
// grounding is incomplete, as a trial inspects them; grounding, the A*
// plan, then every step by its motion primitive on the simulator. Closer
// looks with the head camera (a trial's REOBSERVE) are not taken: a variant
// that needs one ends as a grounding failure.
#include <filesystem>
#include <functional>
#include <stdexcept>

#include "grab_tamp/core/grounding_pipeline.h"
#include "grab_tamp/planning/planner.h"
#include "grab_tamp/planning/problem_builder.h"
#include "grab_tamp/sim/goal_checker.h"
#include "motion/sim_controller.h"

namespace grab_tamp::test {

constexpr double kSeatReach = 1.0;  // metres from a seat's centre its person reaches: the sim bridge's ~seat_reach

// The domain whose variants/ folder holds NAME.yaml.
inline std::string domainOf(const std::string& variant) {
  for (const auto& entry : std::filesystem::directory_iterator(GRAB_TAMP_SCENES_DIR))
    if (std::filesystem::exists(entry.path() / "variants" / (variant + ".yaml"))) return entry.path().filename().string();
  throw std::runtime_error("no scenes/*/variants/" + variant + ".yaml");
}

struct GroundedPlan {
  PerceivedScene scene;
  std::vector<planning::PlanStep> plan;
  std::vector<std::string> inspected;
  std::string failure;  // why there is no plan
};

inline GroundedPlan groundAndPlan(sim::SimWorld& world, const std::string& domain_name, unsigned seed) {
  const std::string config = GRAB_TAMP_CONFIG_DIR;
  const auto predicates = core::PredicateRegistry::load(config + "/predicates.yaml");
  const auto spec = core::loadTaskSpec(config + "/specs/" + domain_name + ".yaml", predicates);
  const auto settings = core::GroundingSettings::load(config + "/grounding.yaml");
  std::vector<std::string> order = spec.region_order;
  for (const auto& region : world.domain().regions) order.push_back(region.id);
  GroundedPlan result;
  const auto inspectable = [&](const std::string& id) {
    const sim::RegionSpec* region = world.domain().findRegion(id);
    return region && !region->joint.empty() &&
           std::find(result.inspected.begin(), result.inspected.end(), id) == result.inspected.end();
  };
  for (auto next = order.begin();; ++next) {
    result.scene = perceiveScene(world, spec.vocabulary, seed, result.inspected);
    const auto grounding = core::groundTask(spec, result.scene.graph, predicates, settings, core::VerificationLevel::Binary, false);
    if (grounding.sufficient) {
      const auto domain = planning::loadDomain(config + "/domains/" + domain_name + ".pddl");
      const auto binding = planning::DomainBinding::load(config + "/domains/" + domain_name + ".yaml");
      const auto problem = planning::buildSymbolicProblem(domain, binding, result.scene.graph, spec, grounding.grounding, "plan");
      const auto outcome = planning::solve(domain, problem.problem, planning::PlannerSettings::load(config + "/planner.yaml"));
      result.plan = planning::withOriginalNames(outcome.plan, problem);
      if (result.plan.empty()) result.failure = "planning failed";
      return result;
    }
    while (next != order.end() && !inspectable(*next)) ++next;
    if (next == order.end()) {
      result.failure = "grounding failed: " + grounding.reason.text();
      return result;
    }
    world.openRegion(*next);
    result.inspected.push_back(*next);
  }
}

// A trial's plan on the observed graph it was made from (its trial.json),
// in a world of its variant and seed with the regions open as the trial
// left them before planning: its execution again, without its perception.
inline GroundedPlan recordedPlan(sim::SimWorld& world, const std::string& trial_json) {
  const core::Json trial = core::loadDocument(trial_json);
  GroundedPlan result;
  result.scene.graph = core::graphFromJson(trial.at("observed_graph"), trial_json + ": observed_graph");
  for (const auto& object : result.scene.graph.objects()) result.scene.belief.objects[object.id] = object;
  std::string plan_text;
  for (const auto& step : trial.at("plan")) plan_text += step.get<std::string>() + "\n";
  result.plan = planning::parsePlan(plan_text, trial_json + ": plan");
  const auto closed = trial.value("regions_closed", std::vector<std::string>{});
  for (const std::string region : trial.at("regions_inspected"))
    if (std::find(closed.begin(), closed.end(), region) == closed.end()) {
      world.openRegion(region);
      result.inspected.push_back(region);
    }
  result.scene.belief.regions = regionsOf(world);
  if (result.plan.empty()) result.failure = trial_json + " holds no plan";
  return result;
}

// The plan's steps on the simulator, each reported to `on_step` with its
// outcome; stops at the first that fails. The motions are seeded by `seed`.
class PlanExecution {
 public:
  PlanExecution(sim::SimWorld& world, sim::ProcessModel& process, const GroundedPlan& grounded, const std::string& domain,
                unsigned seed)
      : world_(world),
        process_(process),
        controller_(world, &process),
        primitives_(motion::PrimitiveSettings::load(GRAB_TAMP_CONFIG_DIR "/primitives.yaml")),
        manipulator_(world.model(), motion::MotionSettings::load(GRAB_TAMP_CONFIG_DIR "/motion.yaml"), controller_, seed),
        executor_(manipulator_, grounded.scene.belief, primitives_, domain),
        plan_(grounded.plan) {}

  motion::Manipulator& manipulator() { return manipulator_; }
  const motion::ActionExecutor& executor() const { return executor_; }

  // The number of steps that succeeded.
  int run(const std::function<void(const planning::PlanStep&, const motion::Outcome&)>& on_step = {}) {
    int done = 0;
    for (const auto& step : plan_) {
      const motion::Outcome outcome = executor_.execute(step.action, step.args);
      if (on_step) on_step(step, outcome);
      if (!outcome) break;
      ++done;
    }
    world_.step(1.0);  // what was let go of comes to rest
    return done;
  }

  std::vector<sim::GoalResult> goals() const { return sim::checkGoals(world_, process_, kSeatReach); }

 private:
  sim::SimWorld& world_;
  sim::ProcessModel& process_;
  SimController controller_;
  motion::PrimitiveSettings primitives_;
  motion::Manipulator manipulator_;
  motion::ActionExecutor executor_;
  std::vector<planning::PlanStep> plan_;
};

}  // namespace grab_tamp::test
