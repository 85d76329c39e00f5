// GroundRoles against brute-force enumeration on random instances: the CSP
// must return exactly the assignments that satisfy every check when each
// check is evaluated directly from the predicates.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "test_support.h"

namespace grab_tamp::test {
namespace {

class RandomInstance {
 public:
  explicit RandomInstance(unsigned seed) : rng_(seed) {}

  Json spec() {
    const std::vector<std::string> categories{"a", "b", "c"};
    Json roles = Json::array(), relations = Json::array(), constraints = Json::array();
    const int role_count = uniform(1, 3);
    int instances = 0;
    for (int r = 0; r < role_count; ++r) {
      const int cardinality = (instances + 2 <= kMaxInstances && chance(0.4)) ? 2 : 1;
      instances += cardinality;
      Json unary = Json::array();
      if (chance(0.4)) unary.push_back("OPEN_CAVITY");
      if (chance(0.3)) unary.push_back("ELONGATED_OBJECT");
      roles.push_back({{"id", "r" + std::to_string(r)},
                       {"categories", {categories[uniform(0, 2)]}},
                       {"cardinality", cardinality},
                       {"unary", unary}});
      cardinalities_.push_back(cardinality);
    }
    const std::vector<std::string> binary{"INSERTABLE_IN", "REACHES_BOTTOM", "FITS_ON"};
    for (int a = 0; a < role_count; ++a) {
      for (int b = 0; b < role_count; ++b) {
        if (a == b || !chance(0.35)) continue;
        const bool aligned = cardinalities_[a] == 1 || cardinalities_[b] == 1 || cardinalities_[a] == cardinalities_[b];
        relations.push_back({{"role_a", "r" + std::to_string(a)}, {"role_b", "r" + std::to_string(b)},
                             {"predicate", binary[uniform(0, 2)]},
                             {"pairing", aligned && chance(0.5) ? "per_instance" : "all_instances"}});
      }
    }
    for (int r = 0; r < role_count; ++r) {
      const std::string other = "r" + std::to_string((r + 1) % role_count);
      const bool two_roles = role_count > 1 && chance(0.5);
      Json members = two_roles ? Json{"r" + std::to_string(r), other} : Json{"r" + std::to_string(r)};
      const int covered = cardinalities_[r] + (two_roles ? cardinalities_[(r + 1) % role_count] : 0);
      if (covered >= 2 && chance(0.25)) constraints.push_back({{"kind", chance(0.5) ? "may_share" : "reuse"}, {"roles", members}});
    }
    if (role_count > 1 && chance(0.25) && cardinalities_[0] == 1) {
      constraints.push_back({{"kind", "set_level"}, {"roles", {"r0", "r1"}}, {"predicate", "FITS_SET_ON"}});
    }
    return {{"roles", roles}, {"relations", relations}, {"constraints", constraints}};
  }

  std::vector<ObjectEvidence> objects() {
    const std::vector<std::string> labels{"a", "b", "c"};
    std::vector<ObjectEvidence> list;
    const int count = uniform(1, 5);
    for (int o = 0; o < count; ++o) {
      ObjectEvidence e = Evidence("o" + std::to_string(o), labels[uniform(0, 2)], real(0.3, 1.0));
      if (chance(0.9)) e.extents = {exact(real(0.05, 0.4)), exact(real(0.005, 0.12)), exact(0.05)};
      if (chance(0.8)) e.cavity = {exact(real(0.02, 0.2)), exact(real(0.01, 0.15))};
      if (chance(0.7)) {
        const double length = real(0.1, 1.0), width = real(0.1, 0.6);
        e.support = {exact(0.5), exact(length), exact(width), exact(length * width), exact(real(0.0, length * width))};
      }
      list.push_back(e);
    }
    return list;
  }

 private:
  static constexpr int kMaxInstances = 5;
  int uniform(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  double real(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  bool chance(double p) { return std::bernoulli_distribution(p)(rng_); }

  std::mt19937 rng_;
  std::vector<int> cardinalities_;
};

bool holds(const std::string& name, const EvidenceList& args, const Params& params) {
  const auto& registry = configuredPredicates();
  return registry.evaluate(*registry.find(name), args, registry.thresholds(name, params)).truth == Truth::Satisfied;
}

bool validByDefinition(const TaskSpec& spec, const ExpandedTask& task, const ObservedGraph& graph,
                       const std::vector<int>& objects) {
  const auto& o = graph.objects();
  for (size_t i = 0; i < objects.size(); ++i) {
    const Role& role = spec.roles[task.instances[i].role];
    if (!labelMatches(o[objects[i]].label, role.categories)) return false;
    for (const auto& requirement : role.requirements) {
      if (!holds(requirement.predicate, {&o[objects[i]]}, requirement.params)) return false;
    }
    for (size_t j = 0; j < objects.size(); ++j) {
      if (i == j) continue;
      if (task.share[i][j] == ShareRule::Distinct && objects[i] == objects[j]) return false;
      if (task.share[i][j] == ShareRule::MustShare && objects[i] != objects[j]) return false;
    }
  }
  for (const auto& relation : task.relations) {
    const Relation& r = spec.relations[relation.relation];
    if (!holds(r.predicate, {&o[objects[relation.a]], &o[objects[relation.b]]}, r.params)) return false;
  }
  for (const auto& set : task.set_constraints) {
    EvidenceList args;
    for (int i : set.instances) args.push_back(&o[objects[i]]);
    const auto& constraint = spec.constraints[set.constraint];
    if (!holds(constraint.predicate, args, constraint.params)) return false;
  }
  return true;
}

std::set<std::vector<int>> bruteForce(const TaskSpec& spec, const ExpandedTask& task, const ObservedGraph& graph) {
  std::set<std::vector<int>> solutions;
  const size_t n = task.instances.size(), m = graph.objects().size();
  std::vector<int> objects(n, 0);
  while (true) {
    if (validByDefinition(spec, task, graph, objects)) solutions.insert(objects);
    size_t i = 0;
    while (i < n && ++objects[i] == static_cast<int>(m)) objects[i++] = 0;
    if (i == n) return solutions;
  }
}

TEST(GroundingProperty, MatchesBruteForceOnAThousandRandomInstances) {
  constexpr int kInstances = 1000;
  int solvable = 0, with_set_constraints = 0;
  for (int seed = 0; seed < kInstances; ++seed) {
    RandomInstance random(static_cast<unsigned>(seed));
    const TaskSpec spec = taskSpecFromJson(random.spec(), "random", configuredPredicates());
    const ObservedGraph graph = graphOf(random.objects());
    const ExpandedTask task = expandRoles(spec);
    const Verification v = verifyCandidates(spec, graph, configuredPredicates(), VerificationLevel::Binary, {});
    const GroundingSearch search = groundRoles({spec, task, v, graph, configuredPredicates()}, SearchMode::All);
    const std::set<std::vector<int>> found(search.solutions.begin(), search.solutions.end());
    ASSERT_EQ(found.size(), search.solutions.size()) << "duplicate solutions, seed " << seed;
    ASSERT_EQ(found, bruteForce(spec, task, graph)) << "seed " << seed << "\n" << taskSpecToJson(spec).dump();
    const GroundingSearch first = groundRoles({spec, task, v, graph, configuredPredicates()}, SearchMode::First);
    ASSERT_EQ(first.count > 0, !found.empty()) << "seed " << seed;
    solvable += found.empty() ? 0 : 1;
    with_set_constraints += task.set_constraints.empty() ? 0 : 1;
  }
  // The generator must produce both outcomes and exercise set-level constraints.
  EXPECT_GT(solvable, kInstances / 10);
  EXPECT_LT(solvable, kInstances * 9 / 10);
  EXPECT_GT(with_set_constraints, kInstances / 50);
}

}  // namespace
}  // namespace grab_tamp::test
