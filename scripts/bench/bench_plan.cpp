// A whole plan of any variant executed in MuJoCo (build Release;
// scripts/bench/run-benchmarks.sh), as test/motion/plan_runner.h runs it:
// perception region by region while the grounding is incomplete, grounding,
// the A* plan, every step by its motion primitive on the simulator, stepped
// as fast as it goes. Prints each step's outcome and times, the retries, the
// real-time factor (simulated over wall seconds of execution) and the goals
// the evaluator finds true; each phase's progress line names the objects
// that moved without the hand.
// `--variant NAME --seed N`: the seed jitters the scene and seeds the depth
// noise, the detector and the motions (OMPL and the standing-pose sampler).
// `--trial OUTPUT/trial.json` (with the trial's variant and seed) executes
// that trial's plan on its observed graph instead, closer looks and all,
// without perceiving again.
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "motion/plan_runner.h"

namespace {

using namespace grab_tamp;
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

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
  std::string variant, trial;
  unsigned seed = 0;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--variant") variant = argv[i + 1];
    else if (flag == "--seed") seed = static_cast<unsigned>(std::stoul(argv[i + 1]));
    else if (flag == "--trial") trial = argv[i + 1];
    else variant.clear(), i = argc;
  }
  if (variant.empty() || argc % 2 == 0) {
    std::fprintf(stderr, "usage: bench_plan --variant NAME [--seed N] [--trial OUTPUT/trial.json]\n");
    return 2;
  }
  const std::string domain = test::domainOf(variant);
  ompl::RNG::setSeed(seed);
  sim::SimWorld world(GRAB_TAMP_SCENES_DIR, domain, variant, seed);
  sim::ProcessModel process(world, sim::ProcessSettings::load(GRAB_TAMP_SCENES_DIR "/process.yaml"));
  std::printf("%s/%s, seed %u: ", domain.c_str(), variant.c_str(), seed);
  const test::GroundedPlan grounded =
      trial.empty() ? test::groundAndPlan(world, domain, seed) : test::recordedPlan(world, trial);
  if (grounded.plan.empty()) {
    std::printf("%s\n", grounded.failure.c_str());
    return 1;
  }
  std::printf("plan of %zu steps after inspecting %zu regions\n\n", grounded.plan.size(), grounded.inspected.size());
  test::PlanExecution execution(world, process, grounded, domain, seed);
  DisturbanceLog disturbances(world, process);
  execution.manipulator().onPhase([&](const std::string& phase) {
    std::fprintf(stderr, "  %.1f s: %s%s\n", world.data()->time, phase.c_str(), disturbances.noticedMoves().c_str());
  });

  std::printf("| step | action | outcome | simulated s | wall s |\n|---|---|---|---|---|\n");
  double simulated = 0, wall = 0, sim_start = world.data()->time;
  auto wall_start = Clock::now();
  int step_number = 0;
  const int executed = execution.run([&](const planning::PlanStep& step, const motion::Outcome& outcome) {
    const double step_sim = world.data()->time - sim_start, step_wall = secondsSince(wall_start);
    std::fprintf(stderr, "  %.1f s: step ends%s\n", world.data()->time, disturbances.noticedMoves().c_str());
    simulated += step_sim, wall += step_wall;
    std::printf("| %d | %s | %s | %.1f | %.2f |\n", ++step_number, planning::toString(step).c_str(),
                outcome ? "done" : (std::string(motion::toString(outcome.failure)) + ": " + outcome.detail).c_str(), step_sim,
                step_wall);
    std::fflush(stdout);
    sim_start = world.data()->time, wall_start = Clock::now();
  });
  const auto goals = execution.goals();
  int held = 0;
  for (const auto& goal : goals) held += goal.satisfied;
  std::printf("\n| measure | value |\n|---|---|\n");
  std::printf("| steps done | %d of %zu |\n", executed, grounded.plan.size());
  std::printf("| simulated time | %.1f s |\n| wall time of execution | %.1f s |\n", simulated, wall);
  std::printf("| real-time factor | %.1fx |\n", simulated / wall);
  const auto& retries = execution.executor().recoveries();
  std::printf("| retried motions | %zu |\n", retries.size());
  for (const auto& retry : retries) std::printf("|   retry | %s |\n", retry.c_str());
  std::printf("| goals true in the simulator | %d of %zu |\n", held, goals.size());
  for (const auto& goal : goals) std::printf("|   %s | %s |\n", goal.satisfied ? "holds" : "fails", goal.detail.c_str());
  return held == static_cast<int>(goals.size()) ? 0 : 1;
}
