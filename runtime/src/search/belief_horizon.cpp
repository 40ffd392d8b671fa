// The belief horizon of the selectors (belief_horizon.hpp).
#include "search/belief_horizon.hpp"

#include <algorithm>
#include <stdexcept>

namespace foresight::search::detail {

void BeliefHorizon::start(const CompiledMap& map, const PersonHmm& hmm, const Belief& now, const FineBelief* fine_now,
                          const SupportTables* shared) {
  // With a fine belief `now` is not predicted; the fine states' nodes are on every D.
  auto usable = [&](const SupportTables& t) { return t.fits(map, hmm) && (fine_now != nullptr || t.holds(now)); };
  if (shared != nullptr && usable(*shared)) {
    tables_ = shared;
  } else if (usable(own_)) {
    tables_ = &own_;
  } else {
    const SupportTables* previous = own_.fits(map, hmm) ? &own_ : nullptr;
    if (previous == nullptr && shared != nullptr && shared->fits(map, hmm)) previous = shared;
    own_.build(map, hmm, &now, previous);
    tables_ = &own_;
  }
  fine_now_ = fine_now;
  rolling_ = false;
  steps_ = 0;
  const std::vector<std::uint32_t>& nodes = tables_->nodes;
  reserve_rows(2, 0);
  if (fine_now == nullptr) {
    for (std::size_t r = 0; r < nodes.size(); ++r) values_[r] = now[static_cast<Eigen::Index>(nodes[r])];
  }
}

void BeliefHorizon::keep_last_two() {
  if (steps_ != 0) throw std::logic_error("BeliefHorizon::keep_last_two after a step was predicted");
  rolling_ = true;
}

void BeliefHorizon::reserve_rows(std::size_t rows, std::size_t keep) {
  const std::size_t need = rows * tables_->nodes.size();
  if (need <= capacity_) return;
  // At least 64 steps, then doubling: few regrowths, and the memory is kept for later decisions.
  const std::size_t capacity = std::max({need, 2 * capacity_, 64 * tables_->nodes.size()});
  std::unique_ptr<double[]> grown(new double[capacity]);
  if (keep > 0) std::copy(values_.get(), values_.get() + keep, grown.get());
  values_ = std::move(grown);
  capacity_ = capacity;
}

void BeliefHorizon::extend() {
  const std::size_t m = tables_->nodes.size();
  const auto t = static_cast<std::size_t>(steps_);
  if (!rolling_) reserve_rows(t + 2, (t + 1) * m);
  double* next = values_.get() + row(steps_ + 1) * m;
  if (fine_now_ != nullptr) {
    const std::size_t f_next = rolling_ ? t % 2 : t;  // fine_ index of step t + 1
    if (fine_.size() <= f_next) fine_.resize(f_next + 1);
    tables_->hmm->fine_chain().predict_into(t == 0 ? *fine_now_ : fine_[rolling_ ? (t - 1) % 2 : t - 1], fine_[f_next]);
    std::fill(next, next + m, 0.0);  // FineChain::lump_into, on D
    const double* f = fine_[f_next].data();
    const std::vector<std::uint32_t>& at = tables_->fine_local;
    for (std::size_t s = 0; s < at.size(); ++s) next[at[s]] += f[s];
  } else {
    tables_->predict(values_.get() + row(steps_) * m, next);
  }
  ++steps_;
}

}  // namespace foresight::search::detail
