// The MuJoCo world (build Release; scripts/bench/run-benchmarks.sh):
//  - physics with the robot moving (every arm and base actuator tracking a
//    sine), per domain, reported as simulated seconds per wall second;
//  - rendering the three scene views (RGB, depth and segmentation) at the
//    domain's image size with Mesa's software renderer.
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>

#include "grab_tamp/sim/sim_world.h"

namespace {

using namespace grab_tamp::sim;

const std::map<std::string, std::string> kVariants{
    {"kitchen", "k03_spread_out"}, {"living_room", "l01_sideboard"}, {"workshop", "w03_flat_distractor"}};

void BM_PhysicsRobotMoving(benchmark::State& state, const std::string& domain) {
  SimWorld world(GRAB_TAMP_SCENES_DIR, domain, kVariants.at(domain), 1);
  const mjModel* model = world.model();
  mjData* data = world.data();
  constexpr int kSteps = 500;  // one simulated second at 2 ms
  for (auto _ : state) {
    for (int i = 0; i < kSteps; ++i) {
      for (int u = 0; u < model->nu; ++u) {
        const double* range = model->actuator_ctrlrange + 2 * u;
        data->ctrl[u] = 0.5 * (range[0] + range[1]) + 0.2 * (range[1] - range[0]) * std::sin(data->time + u);
      }
      mj_step(model, data);
    }
  }
  state.counters["realtime_factor"] =
      benchmark::Counter(kSteps * model->opt.timestep, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["steps_per_s"] = benchmark::Counter(kSteps, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK_CAPTURE(BM_PhysicsRobotMoving, kitchen, std::string("kitchen"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PhysicsRobotMoving, living_room, std::string("living_room"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PhysicsRobotMoving, workshop, std::string("workshop"))->Unit(benchmark::kMillisecond);

void BM_RenderThreeViews(benchmark::State& state, const std::string& domain) {
  SimWorld world(GRAB_TAMP_SCENES_DIR, domain, kVariants.at(domain), 1);
  world.renderViews();  // makes the GL context and uploads the model once
  for (auto _ : state) benchmark::DoNotOptimize(world.renderViews());
  state.counters["width"] = world.domain().width;
  state.counters["height"] = world.domain().height;
}
BENCHMARK_CAPTURE(BM_RenderThreeViews, kitchen, std::string("kitchen"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RenderThreeViews, living_room, std::string("living_room"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RenderThreeViews, workshop, std::string("workshop"))->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
