#pragma once
// Private: the learners' sparse eligibility traces (tabular and linear
// SARSA(λ)): a list of active (pair, trace) entries and, per pair, its index
// in the list or -1.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace foresight::detail {

// Drops entry i (its trace fell below the cutoff): the last entry, not yet
// processed this step, moves into slot i.
template <class Trace>
void drop_trace(std::vector<Trace>& active, std::vector<std::int32_t>& slot, std::size_t i) {
  slot[active[i].pair] = -1;
  if (i + 1 != active.size()) {
    active[i] = active.back();
    slot[active[i].pair] = static_cast<std::int32_t>(i);
  }
  active.pop_back();
}

}  // namespace foresight::detail
