#pragma once
// The planner's wall-clock limit, one for grounding, pruning set-up and
// search together: each checks it often enough (per binding, per state)
// that a run ends within a fraction of a second of it.
#include <chrono>
#include <optional>
#include <stdexcept>
#include <string>

namespace grab_tamp::planning {

class Deadline {
 public:
  using Clock = std::chrono::steady_clock;

  // `seconds` from now; 0 (or less) is no limit, and so is more than a year.
  explicit Deadline(double seconds = 0.0) {
    constexpr double kYear = 3.2e7;
    if (seconds > 0 && seconds < kYear)
      end_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  }
  bool passed() const { return end_ && Clock::now() > *end_; }

 private:
  std::optional<Clock::time_point> end_;
};

// Thrown where the deadline passes outside the search: while grounding.
struct DeadlinePassed : std::runtime_error {
  explicit DeadlinePassed(const std::string& phase) : std::runtime_error("time limit reached while " + phase) {}
};

}  // namespace grab_tamp::planning
