// Grounding throughput on synthetic scenes: VerifyCandidates + GroundRoles
// (first grounding, or proof that none exists), as one Algorithm 1 round.
// Arguments: objects, role instances (roles of cardinality 2), relations.
#include <benchmark/benchmark.h>

#include <random>

#include "grab_tamp/core/grounding_pipeline.h"

namespace {

using namespace grab_tamp::core;

const PredicateRegistry& predicates() {
  static const PredicateRegistry registry = PredicateRegistry::load(std::string(GRAB_TAMP_CONFIG_DIR) + "/predicates.yaml");
  return registry;
}

struct Scene {
  TaskSpec spec;
  ObservedGraph graph;
};

Quantity measured(std::mt19937& rng, double lo, double hi) {
  return {std::uniform_real_distribution<double>(lo, hi)(rng), 0.001};
}

// Roles r0..r{k-1} of cardinality 2, each with its own category; relations
// chain neighbouring roles instance by instance, then skip ahead.
Scene makeScene(int objects, int instances, int relations, unsigned seed) {
  std::mt19937 rng(seed);
  const int roles = instances / 2;
  const std::vector<std::string> predicate_cycle{"INSERTABLE_IN", "REACHES_BOTTOM"};
  Json role_list = Json::array(), relation_list = Json::array();
  for (int r = 0; r < roles; ++r) {
    role_list.push_back({{"id", "r" + std::to_string(r)}, {"categories", {"c" + std::to_string(r)}}, {"cardinality", 2},
                         {"unary", {"OPEN_CAVITY"}}});
  }
  for (int e = 0; e < relations; ++e) {
    const int a = e % roles, b = (a + 1 + e / roles) % roles;
    relation_list.push_back({{"role_a", "r" + std::to_string(a)}, {"role_b", "r" + std::to_string(b == a ? (a + 1) % roles : b)},
                             {"predicate", predicate_cycle[e % 2]}, {"pairing", "per_instance"}});
  }
  Scene scene{taskSpecFromJson({{"roles", role_list}, {"relations", relation_list}}, "bench", predicates()), {}};
  std::vector<ObjectEvidence> list;
  for (int o = 0; o < objects; ++o) {
    ObjectEvidence e;
    e.id = "o" + std::to_string(o);
    e.label = "c" + std::to_string(o % roles);
    e.score = std::uniform_real_distribution<double>(0.3, 1.0)(rng);
    e.extents = {measured(rng, 0.10, 0.30), measured(rng, 0.01, 0.08), measured(rng, 0.02, 0.2)};
    e.cavity = {measured(rng, 0.03, 0.20), measured(rng, 0.02, 0.15)};
    list.push_back(e);
  }
  scene.graph.update(list);
  return scene;
}

void BM_VerifyAndGroundFirst(benchmark::State& state) {
  const Scene scene = makeScene(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
                                static_cast<int>(state.range(2)), 7);
  const ExpandedTask task = expandRoles(scene.spec);
  uint64_t found = 0, nodes = 0, checks = 0;
  for (auto _ : state) {
    const Verification v = verifyCandidates(scene.spec, scene.graph, predicates(), VerificationLevel::Binary, {});
    const GroundingSearch search = groundRoles({scene.spec, task, v, scene.graph, predicates()}, SearchMode::First);
    found = search.count;
    nodes = search.nodes;
    checks = v.checks.binary;
    benchmark::DoNotOptimize(search);
  }
  state.counters["sufficient"] = static_cast<double>(found);
  state.counters["search_nodes"] = static_cast<double>(nodes);
  state.counters["binary_checks"] = static_cast<double>(checks);
}

void sceneSizes(benchmark::internal::Benchmark* bench) {
  for (int objects : {10, 50, 200, 1000}) {
    for (int instances : {4, 8, 16, 32}) bench->Args({objects, instances, 12});
  }
}

BENCHMARK(BM_VerifyAndGroundFirst)->Apply(sceneSizes)->Unit(benchmark::kMillisecond)->ArgNames({"objects", "instances", "relations"});

}  // namespace

BENCHMARK_MAIN();
