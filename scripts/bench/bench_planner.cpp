// Planner throughput (build Release; scripts/bench/run_planner_bench.sh):
//  - blind A* expansions per second on scaled classic problems;
//  - A* + LM-cut on scaled classic problems;
//  - every task-domain problem (each grounding of the example graphs, and
//    the kitchen with a source in a closed cabinet) solved optimally,
//    parsing and grounding included, with the default settings.
#include <benchmark/benchmark.h>

#include <fstream>
#include <map>

#include "../../test/planning/classic_problems.h"
#include "grab_tamp/core/grounding_pipeline.h"
#include "grab_tamp/planning/planner.h"
#include "grab_tamp/planning/problem_builder.h"

namespace {

using namespace grab_tamp;
using namespace grab_tamp::planning;

std::string config(const std::string& relative) { return std::string(GRAB_TAMP_CONFIG_DIR) + "/" + relative; }
std::string testPddl(const std::string& name) { return std::string(GRAB_TAMP_TEST_PDDL_DIR) + "/" + name + ".pddl"; }

PlannerSettings settings(const std::string& heuristic, Pruning pruning) {
  PlannerSettings settings = PlannerSettings::load(config("planner.yaml"));
  settings.heuristic = heuristic;
  settings.pruning.method = pruning;
  settings.limits.time_limit = 0;
  return settings;
}

void reportSearch(benchmark::State& state, const PlanOutcome& outcome) {
  if (outcome.status != SearchStatus::Solved) state.SkipWithError("not solved");
  state.counters["expanded"] = static_cast<double>(outcome.stats.expanded);
  state.counters["plan_length"] = static_cast<double>(outcome.plan.size());
  state.counters["expansions_per_s"] =
      benchmark::Counter(static_cast<double>(outcome.stats.expanded), benchmark::Counter::kIsIterationInvariantRate);
}

void classicSearch(benchmark::State& state, const std::string& domain_file, const std::string& problem_text,
                   const PlannerSettings& planner) {
  const Domain domain = loadDomain(testPddl(domain_file));
  const Problem problem = parseProblem(problem_text, "generated", domain);
  PlanOutcome outcome;
  for (auto _ : state) outcome = solve(domain, problem, planner);
  reportSearch(state, outcome);
}

void BM_BlindGripper(benchmark::State& state) {
  classicSearch(state, "gripper-domain", test::gripperProblem(static_cast<int>(state.range(0))),
                settings("blind", Pruning::None));
}
BENCHMARK(BM_BlindGripper)->Arg(8)->Arg(10)->Arg(12)->Unit(benchmark::kMillisecond);

void BM_BlindReverseTower(benchmark::State& state) {
  classicSearch(state, "blocksworld-domain", test::reverseTowerProblem(static_cast<int>(state.range(0))),
                settings("blind", Pruning::None));
}
BENCHMARK(BM_BlindReverseTower)->Arg(8)->Arg(9)->Unit(benchmark::kMillisecond);

void BM_LmCutGripper(benchmark::State& state) {
  classicSearch(state, "gripper-domain", test::gripperProblem(static_cast<int>(state.range(0))),
                settings("lmcut", Pruning::StubbornSets));
}
BENCHMARK(BM_LmCutGripper)->Arg(8)->Arg(10)->Unit(benchmark::kMillisecond);

// The PDDL texts of a task domain and of the problems its example groundings give.
struct TaskProblems {
  std::string domain_text, domain_path;
  std::vector<std::string> problems;
};

TaskProblems taskProblems(const std::string& name, const std::string& graph_file, size_t max_groundings) {
  const auto predicates = core::PredicateRegistry::load(config("predicates.yaml"));
  const auto spec = core::loadTaskSpec(config("specs/" + name + ".yaml"), predicates);
  const auto graph = core::loadObservedGraph(config("examples/" + graph_file + ".json"));
  const auto binding = DomainBinding::load(config("domains/" + name + ".yaml"));
  const Domain domain = loadDomain(binding.domain_path);
  const auto outcome =
      core::groundTask(spec, graph, predicates, core::GroundingSettings::load(config("grounding.yaml")),
                       core::VerificationLevel::Binary, true);
  TaskProblems task;
  task.domain_path = binding.domain_path;
  for (size_t i = 0; i < outcome.all_groundings.size() && i < max_groundings; ++i)
    task.problems.push_back(buildSymbolicProblem(domain, binding, graph, spec, outcome.all_groundings[i], name).text);
  return task;
}

// Parses domain and problem text, grounds and searches: what a planner call costs.
void solveTaskProblems(benchmark::State& state, const TaskProblems& task) {
  const PlannerSettings planner = PlannerSettings::load(config("planner.yaml"));
  const std::string domain_text = [&] {
    std::ifstream in(task.domain_path);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }();
  size_t index = 0;
  PlanOutcome outcome;
  for (auto _ : state) {
    const Domain domain = parseDomain(domain_text, task.domain_path);
    const Problem problem = parseProblem(task.problems[index++ % task.problems.size()], "problem", domain);
    outcome = solve(domain, problem, planner);
  }
  reportSearch(state, outcome);
  state.counters["problems"] = static_cast<double>(task.problems.size());
}

void BM_TaskDomain(benchmark::State& state, const std::string& name, const std::string& graph) {
  static std::map<std::string, TaskProblems> cache;
  if (!cache.count(name + graph)) cache[name + graph] = taskProblems(name, graph, 16);
  solveTaskProblems(state, cache[name + graph]);
}
BENCHMARK_CAPTURE(BM_TaskDomain, kitchen, std::string("kitchen"), std::string("kitchen_after_d1"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_TaskDomain, living_room, std::string("living_room"), std::string("living_room"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_TaskDomain, workshop, std::string("workshop"), std::string("workshop_after_cabinet"))
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
