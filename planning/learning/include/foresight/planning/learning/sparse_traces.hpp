#pragma once
// The learners' sparse eligibility traces (tabular and linear SARSA(λ)): a
// list of the active (pair, trace) entries, and per pair its index in the list
// or -1, so that a step touches only the pairs whose trace is above the cutoff.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace foresight {

class SparseTraces {
 public:
  struct Entry {
    std::size_t pair = 0;
    double trace = 0.0;
  };

  // No active trace, room for `pairs` pairs.
  void reset(std::size_t pairs) {
    slot_.assign(pairs, -1);
    active_.clear();
  }
  void reserve(std::size_t entries) { active_.reserve(entries); }

  std::size_t active_count() const { return active_.size(); }
  // The trace of `pair` (0 when not active).
  double trace(std::size_t pair) const {
    const std::int32_t s = slot_[pair];
    return s < 0 ? 0.0 : active_[static_cast<std::size_t>(s)].trace;
  }
  // The entry of `pair`, added with trace 0 when not active.
  Entry& activate(std::size_t pair) {
    std::int32_t& s = slot_[pair];
    if (s < 0) {
      s = static_cast<std::int32_t>(active_.size());
      active_.push_back({pair, 0.0});
    }
    return active_[static_cast<std::size_t>(s)];
  }

  // Calls f(entry) on every active entry, then drops it when its trace fell
  // below `cutoff`: the last entry, not yet visited, moves into its place.
  template <class F>
  void update_each(double cutoff, F&& f) {
    for (std::size_t i = 0; i < active_.size();) {
      f(active_[i]);
      if (active_[i].trace < cutoff) {
        drop(i);
      } else {
        ++i;
      }
    }
  }

  // Every trace to 0 (the end of an episode).
  void clear() {
    for (const Entry& e : active_) slot_[e.pair] = -1;
    active_.clear();
  }

 private:
  void drop(std::size_t i) {
    slot_[active_[i].pair] = -1;
    if (i + 1 != active_.size()) {
      active_[i] = active_.back();
      slot_[active_[i].pair] = static_cast<std::int32_t>(i);
    }
    active_.pop_back();
  }

  std::vector<Entry> active_;
  std::vector<std::int32_t> slot_;
};

}  // namespace foresight
