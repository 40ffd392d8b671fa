#pragma once
// Private to the selectors (search_selector.cpp): the predicted beliefs
// Bel_{t+τ}, τ = 1, 2, ..., that `limited` and `full` score, and their sums
// over the observed sets O_k and the directed FOV sets.
//
// The numbers are PersonHmm::predict_into's (or, tracking the finer chain,
// FineChain::predict_into's, lumped onto nodes), and a sum adds its set's
// entries in the set's order, bit for bit; only the work differs. A belief
// is kept on the support D of support_tables.hpp alone (|D| doubles per
// step), predicted by its gather over P's rows, and the sums read the sets
// restricted to D. Steps are predicted when a sum first needs them, into
// memory kept from the decisions before: once the horizon has been as long
// before, a decision allocates nothing here.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/core/ids.hpp"
#include "foresight/runtime/search/fine_chain.hpp"
#include "foresight/runtime/search/person_hmm.hpp"
#include "search/support_tables.hpp"

namespace foresight::search::detail {

class BeliefHorizon {
 public:
  // A decision from `now` (tracking the finer chain: `fine_now`, predicted
  // instead of `now` and lumped). `shared` (may be null): tables built for
  // this map and model beforehand; used when they hold `now`, else the
  // horizon builds (and keeps) its own. All must outlive the decision.
  void start(const CompiledMap& map, const PersonHmm& hmm, const Belief& now, const FineBelief* fine_now,
             const SupportTables* shared);
  // Before the first sum: the sums will come in non-decreasing τ (limited's
  // sweep), so keep only the last two steps (no horizon in memory at all).
  void keep_last_two();

  const SupportTables& tables() const { return *tables_; }

  // Whether O_k holds a node that can carry belief (else its sums are 0).
  bool sees_belief(NodeId k) const {
    const SetTable::Range& r = tables_->visible.range[k.index()];
    return r.d_begin != r.d_end;
  }
  // Σ_{i∈O_k} Bel_{t+τ}(i), τ >= 1, adding O_k's entries in its order.
  double sum_visible(NodeId k, int tau) { return sum(tables_->visible, k.index(), tau); }
  // The same over the FOV set of driving `edge` away from its u (from_u) or v.
  double sum_fov(EdgeId edge, bool from_u, int tau) {
    return sum(tables_->fov, 2 * edge.index() + (from_u ? 0 : 1), tau);
  }

 private:
  void extend();
  const double* at(int tau) {
    while (steps_ < tau) extend();
    return values_.get() + row(tau) * tables_->nodes.size();
  }
  std::size_t row(int tau) const { return static_cast<std::size_t>(rolling_ ? tau % 2 : tau); }
  // Room for `rows` rows, keeping the first `keep` doubles.
  void reserve_rows(std::size_t rows, std::size_t keep);
  double sum(const SetTable& sets, std::size_t set, int tau) {
    const SetTable::Range& r = sets.range[set];
    if (r.d_begin == r.d_end) return 0.0;  // nothing of the set can carry belief
    const double* p = at(tau);
    double s = 0.0;
    for (std::uint32_t m = r.d_begin; m < r.d_end; ++m) s += p[sets.on_d[m]];
    return s;
  }

  const SupportTables* tables_ = nullptr;  // shared, or own_
  SupportTables own_;
  const FineBelief* fine_now_ = nullptr;
  bool rolling_ = false;
  // Row τ of values_ (|D| entries, positions in D) is Bel_{t+τ}, rows 0..steps_
  // (rolling: row τ mod 2); not zeroed on growth (every row is written before
  // it is read).
  std::unique_ptr<double[]> values_;
  std::size_t capacity_ = 0;      // doubles
  std::vector<FineBelief> fine_;  // fine_[τ - 1] (rolling: fine_[(τ - 1) mod 2]): the fine belief behind row τ
  int steps_ = 0;
};

}  // namespace foresight::search::detail
