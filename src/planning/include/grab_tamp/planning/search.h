#pragma once
// Best-first search over a grounded task: A* (optimal with an admissible
// heuristic; closed states are reopened when a cheaper path turns up) and
// greedy best-first search (satisficing). Unit action costs. Both prove a
// task unsolvable by exhausting the reachable states, and stop at the limits.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "grab_tamp/planning/deadline.h"
#include "grab_tamp/planning/heuristic.h"
#include "grab_tamp/planning/task.h"

namespace grab_tamp::planning {

enum class SearchAlgorithm { AStar, GreedyBestFirst };
std::optional<SearchAlgorithm> parseSearchAlgorithm(const std::string& name);  // "astar" | "gbfs"
const char* toString(SearchAlgorithm algorithm);

// Partial-order reduction (stubborn_sets.h); it keeps A* optimal. Where it
// prunes little it costs more than it saves, so after `check_after`
// expansions it turns itself off if it removed less than `min_ratio` of the
// successors (as Fast Downward does).
enum class Pruning { None, StubbornSets };
std::optional<Pruning> parsePruning(const std::string& name);  // "none" | "stubborn_sets"
const char* toString(Pruning pruning);

struct PruningSettings {
  Pruning method = Pruning::StubbornSets;
  double min_ratio = 0.2;
  uint64_t check_after = 1000;
};

struct SearchLimits {
  double time_limit = 0.0;      // seconds; 0: none
  uint64_t max_expansions = 0;  // 0: none
};

enum class SearchStatus { Solved, Unsolvable, LimitReached };
const char* toString(SearchStatus status);

struct SearchStatistics {
  uint64_t expanded = 0;
  uint64_t generated = 0;
  uint64_t evaluated = 0;
  uint64_t reopened = 0;
  uint64_t dead_ends = 0;
  uint64_t pruned = 0;  // successors the stubborn sets left out
  int initial_h = 0;
  double seconds = 0.0;
};

struct SearchResult {
  SearchStatus status = SearchStatus::Unsolvable;
  std::string limit;  // "time" or "expansions" when a limit was reached
  std::vector<OperatorId> plan;
  SearchStatistics stats;
};

// The time limit counts from the call.
SearchResult runSearch(const Task& task, SearchAlgorithm algorithm, Heuristic& heuristic, const SearchLimits& limits,
                       const PruningSettings& pruning = {});
// The time limit is `deadline`, checked at every state generated.
SearchResult runSearch(const Task& task, SearchAlgorithm algorithm, Heuristic& heuristic, const SearchLimits& limits,
                       const PruningSettings& pruning, const Deadline& deadline);

}  // namespace grab_tamp::planning
