#pragma once
// Compact states: one bit per fluent fact, packed into 64-bit words, stored
// back to back in one registry that hands out dense ids and detects
// duplicates by hashing (open addressing, linear probing).
#include <cstdint>
#include <utility>
#include <vector>

#include "grab_tamp/planning/task.h"

namespace grab_tamp::planning {

using Word = uint64_t;
using StateId = uint32_t;

inline bool hasFact(const Word* state, FactId fact) { return (state[fact >> 6] >> (fact & 63)) & 1U; }
inline void setFact(Word* state, FactId fact) { state[fact >> 6] |= Word{1} << (fact & 63); }
inline void clearFact(Word* state, FactId fact) { state[fact >> 6] &= ~(Word{1} << (fact & 63)); }

inline int wordsFor(int num_facts) { return (num_facts + 63) / 64; }

// Writes the successor of `state` under `op` into `out` (both `words` long).
void applyOperator(const Operator& op, const Word* state, Word* out, int words);
bool isApplicable(const Operator& op, const Word* state);
bool isGoal(const Task& task, const Word* state);
std::vector<Word> packState(const std::vector<FactId>& facts, int num_facts);

class StateRegistry {
 public:
  explicit StateRegistry(int num_facts);

  // The id of `state`, and whether it was new.
  std::pair<StateId, bool> insert(const Word* state);
  const Word* get(StateId id) const { return &buffer_[static_cast<size_t>(id) * words_]; }
  size_t size() const { return count_; }
  int words() const { return words_; }

 private:
  uint64_t hash(const Word* state) const;
  bool equal(const Word* a, const Word* b) const;
  void grow();

  int words_;
  size_t count_ = 0;
  std::vector<Word> buffer_;
  std::vector<StateId> slots_;  // id + 1; 0 is empty
  std::vector<uint32_t> slot_hashes_;
};

}  // namespace grab_tamp::planning
