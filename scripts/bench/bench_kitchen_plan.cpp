// A whole Kitchen plan executed in MuJoCo (build Release;
// scripts/bench/run-benchmarks.sh). Variant k01 with drawer D1 inspected:
// perception of the rendered views, grounding, the A* plan, then every step
// by its motion primitive on the simulator, stepped as fast as it goes.
// Prints each step's outcome and times, the real-time factor (simulated
// over wall seconds of execution) and the goals the evaluator finds true;
// each phase's progress line names the objects that moved without the hand.
// --seed N seeds the motions (OMPL and the standing-pose sampler); the
// scene and its perception stay the same.
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "grab_tamp/core/grounding_pipeline.h"
#include "grab_tamp/planning/planner.h"
#include "grab_tamp/planning/problem_builder.h"
#include "grab_tamp/sim/goal_checker.h"
#include "motion/sim_controller.h"

namespace {

using namespace grab_tamp;
using Clock = std::chrono::steady_clock;

const std::vector<std::string> kLabels{"cup", "mug", "bowl", "spoon", "stirrer", "coffee jar", "pitcher", "pot"};

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

std::vector<planning::PlanStep> planFor(const core::ObservedGraph& graph) {
  const auto predicates = core::PredicateRegistry::load(GRAB_TAMP_CONFIG_DIR "/predicates.yaml");
  const auto spec = core::loadTaskSpec(GRAB_TAMP_CONFIG_DIR "/specs/kitchen.yaml", predicates);
  const auto grounding = core::groundTask(spec, graph, predicates, core::GroundingSettings::load(GRAB_TAMP_CONFIG_DIR "/grounding.yaml"),
                                          core::VerificationLevel::Binary, false);
  if (!grounding.sufficient) {
    std::printf("grounding failed: %s\n", grounding.reason.text().c_str());
    return {};
  }
  const auto domain = planning::loadDomain(GRAB_TAMP_CONFIG_DIR "/domains/kitchen.pddl");
  const auto binding = planning::DomainBinding::load(GRAB_TAMP_CONFIG_DIR "/domains/kitchen.yaml");
  const auto problem = planning::buildSymbolicProblem(domain, binding, graph, spec, grounding.grounding, "bench");
  const auto outcome = planning::solve(domain, problem.problem, planning::PlannerSettings::load(GRAB_TAMP_CONFIG_DIR "/planner.yaml"));
  return planning::withOriginalNames(outcome.plan, problem);
}

// Which objects the hand does not hold moved since they were last let go
// of or reported, and how far: what a motion knocked on its way.
class DisturbanceLog {
 public:
  DisturbanceLog(const sim::SimWorld& world, const sim::ProcessModel& process) : world_(world), process_(process) {
    noticedMoves();
  }

  std::string noticedMoves() {
    std::string moved;
    for (const auto& object : world_.variant().objects) {
      const double* now = world_.data()->xpos + 3 * sim::requireId(world_.model(), mjOBJ_BODY, object.id);
      auto& last = last_[object.id];
      const double distance = std::hypot(now[0] - last[0], now[1] - last[1], now[2] - last[2]);
      const bool held = process_.state(object.id).held;
      if (distance > kNoticed && !held) {
        char line[64];
        std::snprintf(line, sizeof line, " %s %.1f cm", object.id.c_str(), 100 * distance);
        moved += line;
      }
      if (held || distance > kNoticed) last = {now[0], now[1], now[2]};  // small moves add up until noticed
    }
    return moved.empty() ? "" : " (moved:" + moved + ")";
  }

 private:
  static constexpr double kNoticed = 0.005;
  const sim::SimWorld& world_;
  const sim::ProcessModel& process_;
  std::map<std::string, std::array<double, 3>> last_;
};

}  // namespace

int main(int argc, char** argv) {
  unsigned seed = 2026;
  if (argc == 3 && std::string(argv[1]) == "--seed") seed = static_cast<unsigned>(std::stoul(argv[2]));
  else if (argc != 1) {
    std::fprintf(stderr, "usage: bench_kitchen_plan [--seed N]\n");
    return 2;
  }
  ompl::RNG::setSeed(seed);
  sim::SimWorld world(GRAB_TAMP_SCENES_DIR, "kitchen", "k01_counter_and_d1", 2);
  sim::ProcessModel process(world, sim::ProcessSettings::load(GRAB_TAMP_SCENES_DIR "/process.yaml"));
  world.openRegion("D1");
  auto scene = test::perceiveScene(world, kLabels, 5, {"D1"});
  const auto plan = planFor(scene.graph);
  if (plan.empty()) return 1;
  test::SimController controller(world, &process);
  const auto primitives = motion::PrimitiveSettings::load(GRAB_TAMP_CONFIG_DIR "/primitives.yaml");
  motion::Manipulator manipulator(world.model(), motion::MotionSettings::load(GRAB_TAMP_CONFIG_DIR "/motion.yaml"), controller, seed);
  motion::ActionExecutor executor(manipulator, scene.belief, primitives, "kitchen");
  DisturbanceLog disturbances(world, process);
  manipulator.onPhase([&](const std::string& phase) {
    std::fprintf(stderr, "  %.1f s: %s%s\n", world.data()->time, phase.c_str(), disturbances.noticedMoves().c_str());
  });

  std::printf("| step | action | outcome | simulated s | wall s |\n|---|---|---|---|---|\n");
  double simulated = 0, wall = 0;
  int executed = 0;
  for (const auto& step : plan) {
    const double sim_start = world.data()->time;
    const auto wall_start = Clock::now();
    const motion::Outcome outcome = executor.execute(step.action, step.args);
    const double step_sim = world.data()->time - sim_start, step_wall = secondsSince(wall_start);
    std::fprintf(stderr, "  %.1f s: step ends%s\n", world.data()->time, disturbances.noticedMoves().c_str());
    simulated += step_sim, wall += step_wall;
    std::printf("| %d | %s | %s | %.1f | %.2f |\n", ++executed, planning::toString(step).c_str(),
                outcome ? "done" : (std::string(motion::toString(outcome.failure)) + ": " + outcome.detail).c_str(), step_sim,
                step_wall);
    std::fflush(stdout);
    if (!outcome) break;
  }
  world.step(1.0);
  const auto goals = sim::checkGoals(world, process, 0.6);
  int held = 0;
  for (const auto& goal : goals) held += goal.satisfied;
  std::printf("\n| measure | value |\n|---|---|\n");
  std::printf("| steps executed | %d of %zu |\n", executed, plan.size());
  std::printf("| simulated time | %.1f s |\n| wall time of execution | %.1f s |\n", simulated, wall);
  std::printf("| real-time factor | %.1fx |\n", simulated / wall);
  std::printf("| goals true in the simulator | %d of %zu |\n", held, goals.size());
  for (const auto& goal : goals) std::printf("|   %s | %s |\n", goal.satisfied ? "holds" : "fails", goal.detail.c_str());
  return held == static_cast<int>(goals.size()) ? 0 : 1;
}
