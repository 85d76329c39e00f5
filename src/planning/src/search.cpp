#include "grab_tamp/planning/search.h"

#include <algorithm>
#include <chrono>

#include <memory>

#include "grab_tamp/planning/state.h"
#include "grab_tamp/planning/stubborn_sets.h"
#include "grab_tamp/planning/successor_generator.h"

namespace grab_tamp::planning {
namespace {

using Clock = std::chrono::steady_clock;

// Buckets indexed by (primary, secondary) key, last in first out within a
// bucket, which dives along a plateau: (f, h) for A*, (h, 0) for greedy search.
class OpenList {
 public:
  void push(int primary, int secondary, StateId id) {
    if (static_cast<size_t>(primary) >= layers_.size()) layers_.resize(primary + 1);
    Layer& layer = layers_[primary];
    if (static_cast<size_t>(secondary) >= layer.buckets.size()) layer.buckets.resize(secondary + 1);
    layer.buckets[secondary].push_back(id);
    ++layer.size;
    ++size_;
    min_primary_ = std::min(min_primary_, static_cast<size_t>(primary));
  }

  bool empty() const { return size_ == 0; }

  StateId pop() {
    while (layers_[min_primary_].size == 0) ++min_primary_;
    Layer& layer = layers_[min_primary_];
    size_t secondary = 0;
    while (layer.buckets[secondary].empty()) ++secondary;
    const StateId id = layer.buckets[secondary].back();
    layer.buckets[secondary].pop_back();
    --layer.size;
    --size_;
    return id;
  }

 private:
  struct Layer {
    std::vector<std::vector<StateId>> buckets;
    size_t size = 0;
  };
  std::vector<Layer> layers_;
  size_t size_ = 0;
  size_t min_primary_ = 0;
};

constexpr StateId kNoParent = ~StateId{0};

struct SearchNode {
  int g = 0;
  int h = 0;
  StateId parent = kNoParent;
  OperatorId op = -1;
  bool closed = false;
};

class BestFirstSearch {
 public:
  BestFirstSearch(const Task& task, SearchAlgorithm algorithm, Heuristic& heuristic, const SearchLimits& limits,
                  const PruningSettings& pruning, const Deadline& deadline)
      : task_(task),
        algorithm_(algorithm),
        heuristic_(heuristic),
        limits_(limits),
        deadline_(deadline),
        successors_(task),
        pruning_(pruning),
        stubborn_sets_(pruning.method == Pruning::StubbornSets ? std::make_unique<StubbornSets>(task) : nullptr),
        registry_(task.numFacts()),
        successor_(registry_.words()) {}

  SearchResult run() {
    const auto start = Clock::now();
    SearchResult result;
    heuristic_.stopAt(&deadline_);
    try {
      if (task_.unreachable_goals.empty()) result.status = search(result);
    } catch (const DeadlinePassed&) {
      result.status = SearchStatus::LimitReached;
      result.limit = "time";
    }
    heuristic_.stopAt(nullptr);
    result.stats = stats_;
    result.stats.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return result;
  }

 private:
  SearchStatus search(SearchResult& result) {
    const std::vector<Word> init = packState(task_.init, task_.numFacts());
    const StateId root = registry_.insert(init.data()).first;
    nodes_.emplace_back();
    nodes_[root].h = evaluate(init.data());
    stats_.initial_h = nodes_[root].h;
    if (nodes_[root].h == Heuristic::kDeadEnd) return SearchStatus::Unsolvable;
    push(root);
    std::vector<OperatorId> applicable;
    while (!open_.empty()) {
      const StateId id = open_.pop();
      if (nodes_[id].closed) continue;  // a stale entry of a state expanded on a cheaper path
      if (isGoal(task_, registry_.get(id))) {
        result.plan = extractPlan(id);
        return SearchStatus::Solved;
      }
      if (limitReached(result.limit)) return SearchStatus::LimitReached;
      nodes_[id].closed = true;
      ++stats_.expanded;
      successors_.applicable(registry_.get(id), applicable);
      prune(id, applicable);
      for (OperatorId op : applicable) {
        if (deadline_.passed()) {  // one state's heuristic may take milliseconds, a state hundreds of successors
          result.limit = "time";
          return SearchStatus::LimitReached;
        }
        generate(id, op);
      }
    }
    return SearchStatus::Unsolvable;
  }

  void generate(StateId parent, OperatorId op) {
    applyOperator(task_.operators[op], registry_.get(parent), successor_.data(), registry_.words());
    ++stats_.generated;
    const auto [id, is_new] = registry_.insert(successor_.data());
    const int g = nodes_[parent].g + 1;
    if (is_new) {
      nodes_.emplace_back();
      nodes_[id].h = evaluate(registry_.get(id));
      if (nodes_[id].h == Heuristic::kDeadEnd) {
        ++stats_.dead_ends;
        nodes_[id].closed = true;
        return;
      }
    } else if (algorithm_ == SearchAlgorithm::GreedyBestFirst || g >= nodes_[id].g || nodes_[id].h == Heuristic::kDeadEnd) {
      return;
    } else if (nodes_[id].closed) {
      nodes_[id].closed = false;
      ++stats_.reopened;
    }
    SearchNode& node = nodes_[id];
    node.g = g;
    node.parent = parent;
    node.op = op;
    push(id);
  }

  void prune(StateId id, std::vector<OperatorId>& applicable) {
    if (!stubborn_sets_) return;
    stats_.pruned += stubborn_sets_->prune(registry_.get(id), applicable);
    if (stats_.expanded != pruning_.check_after) return;
    const double ratio = static_cast<double>(stats_.pruned) / static_cast<double>(stats_.pruned + stats_.generated);
    if (ratio < pruning_.min_ratio) stubborn_sets_.reset();
  }

  int evaluate(const Word* state) {
    ++stats_.evaluated;
    return heuristic_.evaluate(state);
  }

  void push(StateId id) {
    const SearchNode& node = nodes_[id];
    if (algorithm_ == SearchAlgorithm::AStar) open_.push(node.g + node.h, node.h, id);
    else open_.push(node.h, 0, id);
  }

  bool limitReached(std::string& which) const {
    if (limits_.max_expansions && stats_.expanded >= limits_.max_expansions) {
      which = "expansions";
      return true;
    }
    if (deadline_.passed()) {
      which = "time";
      return true;
    }
    return false;
  }

  std::vector<OperatorId> extractPlan(StateId goal) const {
    std::vector<OperatorId> plan;
    for (StateId id = goal; nodes_[id].parent != kNoParent; id = nodes_[id].parent) plan.push_back(nodes_[id].op);
    std::reverse(plan.begin(), plan.end());
    return plan;
  }

  const Task& task_;
  SearchAlgorithm algorithm_;
  Heuristic& heuristic_;
  SearchLimits limits_;
  Deadline deadline_;
  SuccessorGenerator successors_;
  PruningSettings pruning_;
  std::unique_ptr<StubbornSets> stubborn_sets_;
  StateRegistry registry_;
  std::vector<SearchNode> nodes_;
  OpenList open_;
  std::vector<Word> successor_;
  SearchStatistics stats_;
};

}  // namespace

std::optional<SearchAlgorithm> parseSearchAlgorithm(const std::string& name) {
  if (name == "astar") return SearchAlgorithm::AStar;
  if (name == "gbfs") return SearchAlgorithm::GreedyBestFirst;
  return std::nullopt;
}

const char* toString(SearchAlgorithm algorithm) { return algorithm == SearchAlgorithm::AStar ? "astar" : "gbfs"; }

std::optional<Pruning> parsePruning(const std::string& name) {
  if (name == "none") return Pruning::None;
  if (name == "stubborn_sets") return Pruning::StubbornSets;
  return std::nullopt;
}

const char* toString(Pruning pruning) { return pruning == Pruning::None ? "none" : "stubborn_sets"; }

const char* toString(SearchStatus status) {
  switch (status) {
    case SearchStatus::Solved: return "solved";
    case SearchStatus::Unsolvable: return "unsolvable";
    case SearchStatus::LimitReached: return "limit reached";
  }
  return "?";
}

SearchResult runSearch(const Task& task, SearchAlgorithm algorithm, Heuristic& heuristic, const SearchLimits& limits,
                       const PruningSettings& pruning) {
  return runSearch(task, algorithm, heuristic, limits, pruning, Deadline(limits.time_limit));
}

SearchResult runSearch(const Task& task, SearchAlgorithm algorithm, Heuristic& heuristic, const SearchLimits& limits,
                       const PruningSettings& pruning, const Deadline& deadline) {
  return BestFirstSearch(task, algorithm, heuristic, limits, pruning, deadline).run();
}

}  // namespace grab_tamp::planning
