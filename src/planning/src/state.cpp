#include "grab_tamp/planning/state.h"

#include <algorithm>

namespace grab_tamp::planning {

void applyOperator(const Operator& op, const Word* state, Word* out, int words) {
  std::copy(state, state + words, out);
  for (FactId fact : op.del) clearFact(out, fact);
  for (FactId fact : op.add) setFact(out, fact);
}

bool isApplicable(const Operator& op, const Word* state) {
  for (FactId fact : op.pre)
    if (!hasFact(state, fact)) return false;
  return true;
}

bool isGoal(const Task& task, const Word* state) {
  for (FactId fact : task.goal)
    if (!hasFact(state, fact)) return false;
  return true;
}

std::vector<Word> packState(const std::vector<FactId>& facts, int num_facts) {
  std::vector<Word> state(wordsFor(num_facts), 0);
  for (FactId fact : facts) setFact(state.data(), fact);
  return state;
}

StateRegistry::StateRegistry(int num_facts) : words_(std::max(1, wordsFor(num_facts))) {
  slots_.assign(1024, 0);
  slot_hashes_.assign(1024, 0);
}

uint64_t StateRegistry::hash(const Word* state) const {
  uint64_t h = 0x9e3779b97f4a7c15ULL;
  for (int i = 0; i < words_; ++i) {
    uint64_t x = state[i] + h;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;  // splitmix64 finalizer
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    h = x ^ (x >> 31);
  }
  return h;
}

bool StateRegistry::equal(const Word* a, const Word* b) const { return std::equal(a, a + words_, b); }

std::pair<StateId, bool> StateRegistry::insert(const Word* state) {
  if ((count_ + 1) * 2 > slots_.size()) grow();
  const uint64_t h = hash(state);
  const auto short_hash = static_cast<uint32_t>(h >> 32);
  const size_t mask = slots_.size() - 1;
  for (size_t slot = h & mask;; slot = (slot + 1) & mask) {
    if (slots_[slot] == 0) {
      const auto id = static_cast<StateId>(count_++);
      buffer_.insert(buffer_.end(), state, state + words_);
      slots_[slot] = id + 1;
      slot_hashes_[slot] = short_hash;
      return {id, true};
    }
    if (slot_hashes_[slot] == short_hash && equal(get(slots_[slot] - 1), state)) return {slots_[slot] - 1, false};
  }
}

void StateRegistry::grow() {
  const std::vector<StateId> previous = std::move(slots_);
  slots_.assign(previous.size() * 2, 0);
  slot_hashes_.assign(previous.size() * 2, 0);
  const size_t mask = slots_.size() - 1;
  for (StateId stored : previous) {
    if (stored == 0) continue;
    const uint64_t h = hash(get(stored - 1));
    size_t slot = h & mask;
    while (slots_[slot] != 0) slot = (slot + 1) & mask;
    slots_[slot] = stored;
    slot_hashes_[slot] = static_cast<uint32_t>(h >> 32);
  }
}

}  // namespace grab_tamp::planning
