#include "foresight/runtime/known/soft_mdp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace foresight::known {

namespace {

constexpr double kNegInf = -std::numeric_limits<double>::infinity();
constexpr double kMinClearance_m = 0.05;

// log(e^a + e^b) without overflow; -inf is the neutral element.
double log_add(double a, double b) {
  if (a == kNegInf) return b;
  if (b == kNegInf) return a;
  const double hi = std::max(a, b);
  return hi + std::log1p(std::exp(std::min(a, b) - hi));
}

}  // namespace

SoftMdp SoftMdp::build(const GridWorld& person_grid, const std::vector<int>& goal_cells, const SoftMdpReward& reward,
                       const SoftValueIterationOptions& options) {
  if (!(reward.step_cost_per_m > 0.0) || !(reward.obstacle_weight >= 0.0) || !(reward.obstacle_range_m > 0.0)) {
    throw std::invalid_argument("soft MDP: step cost and obstacle range must be > 0, obstacle weight >= 0");
  }
  SoftMdp m;
  m.grid_ = person_grid;
  m.weights_ = reward;
  m.goals_ = goal_cells;
  const int n = person_grid.cell_count();
  for (const int g : goal_cells) {
    if (g < 0 || g >= n || !person_grid.passable(g)) {
      throw std::invalid_argument("soft MDP: goal cell " + std::to_string(g) + " is not a passable cell");
    }
  }
  m.penalty_.assign(static_cast<std::size_t>(n), 0.0);
  for (int c = 0; c < n; ++c) {
    const double d = std::max(person_grid.centre_clearance_m(c), kMinClearance_m);
    m.penalty_[static_cast<std::size_t>(c)] =
        reward.obstacle_weight * std::max(0.0, 1.0 / d - 1.0 / reward.obstacle_range_m);
  }
  m.values_.assign(goal_cells.size() * static_cast<std::size_t>(n), kNegInf);
  m.iterations_.assign(goal_cells.size(), 0);
  for (std::size_t g = 0; g < goal_cells.size(); ++g) {
    double* v = &m.values_[g * static_cast<std::size_t>(n)];
    v[goal_cells[g]] = 0.0;
    std::vector<double> next(static_cast<std::size_t>(n), kNegInf);
    bool converged = false;
    int it = 0;
    while (it < options.max_iterations && !converged) {
      ++it;
      double change = 0.0;
      for (int s = 0; s < n; ++s) {
        if (s == goal_cells[g] || !person_grid.passable(s)) {
          next[static_cast<std::size_t>(s)] = v[s];
          continue;
        }
        double acc = kNegInf;
        for (int a = 0; a < kActionCount; ++a) {
          const int t = person_grid.move(s, a);
          if (t < 0 || v[t] == kNegInf) continue;
          acc = log_add(acc, m.reward(s, a) + v[t]);
        }
        next[static_cast<std::size_t>(s)] = acc;
        if (acc != kNegInf) {
          // NOLINTNEXTLINE(bugprone-narrowing-conversions): clang-tidy 14 misreads infinity() in a conditional
          change = std::max(change, v[s] == kNegInf ? std::numeric_limits<double>::infinity() : std::abs(acc - v[s]));
        }
      }
      std::copy(next.begin(), next.end(), v);
      converged = change <= options.tolerance;
      if (!std::isfinite(change) && it > 2 * n + 2) break;  // still growing: a value went to +inf
    }
    if (!converged) {
      throw std::invalid_argument("soft MDP: value iteration does not converge (step cost " +
                                  std::to_string(reward.step_cost_per_m) +
                                  " per m too small for nine actions per cell)");
    }
    m.iterations_[g] = it;
  }
  return m;
}

double SoftMdp::reward(int cell, int action) const {
  const int t = grid_.move(cell, action);
  const double length = action == kStay ? grid_.cell_m() : grid_.action_length_m(action);
  return -weights_.step_cost_per_m * length - penalty_[static_cast<std::size_t>(t < 0 ? cell : t)];
}

double SoftMdp::transition_reward(int from, int to) const {
  for (int a = 0; a < kActionCount; ++a) {
    if (grid_.move(from, a) == to) return reward(from, a);
  }
  const Point2 p = grid_.centre(from), q = grid_.centre(to);
  return -weights_.step_cost_per_m * std::hypot(p.x_m - q.x_m, p.y_m - q.y_m) - penalty_[static_cast<std::size_t>(to)];
}

double SoftMdp::trajectory_reward(const std::vector<int>& cells) const {
  double r = 0.0;
  for (std::size_t i = 1; i < cells.size(); ++i) r += transition_reward(cells[i - 1], cells[i]);
  return r;
}

double SoftMdp::q(int goal, int cell, int action) const {
  const int t = grid_.move(cell, action);
  if (t < 0) return kNegInf;
  return reward(cell, action) + value(goal, t);
}

double SoftMdp::policy(int goal, int cell, int action) const {
  if (cell == goal_cell(goal)) return action == kStay ? 1.0 : 0.0;
  const double v = value(goal, cell);
  if (v == kNegInf) return action == kStay ? 1.0 : 0.0;  // cannot reach C: nothing to predict
  const double qa = q(goal, cell, action);
  return qa == kNegInf ? 0.0 : std::exp(qa - v);
}

std::vector<double> SoftMdp::destination_posterior(const std::vector<int>& prefix,
                                                   const std::vector<double>& priors) const {
  if (prefix.empty()) throw std::invalid_argument("soft MDP: empty observed trajectory");
  if (priors.size() != goals_.size()) throw std::invalid_argument("soft MDP: one prior per destination needed");
  const double r = trajectory_reward(prefix);
  std::vector<double> log_w(goals_.size(), kNegInf);
  double hi = kNegInf;
  for (std::size_t g = 0; g < goals_.size(); ++g) {
    const double va = value(static_cast<int>(g), prefix.front());
    const double vb = value(static_cast<int>(g), prefix.back());
    if (!(priors[g] > 0.0) || va == kNegInf || vb == kNegInf) continue;
    log_w[g] = r + vb - va + std::log(priors[g]);
    hi = std::max(hi, log_w[g]);
  }
  std::vector<double> p(goals_.size(), 0.0);
  if (hi == kNegInf) return p;
  double sum = 0.0;
  for (std::size_t g = 0; g < goals_.size(); ++g) {
    p[g] = log_w[g] == kNegInf ? 0.0 : std::exp(log_w[g] - hi);
    sum += p[g];
  }
  for (double& x : p) x /= sum;
  return p;
}

std::vector<double> SoftMdp::future_cell_distribution(int current, const std::vector<double>& posterior,
                                                      int steps) const {
  const int n = grid_.cell_count();
  std::vector<double> mix(static_cast<std::size_t>(n), 0.0);
  std::vector<double> p(static_cast<std::size_t>(n)), q_next(static_cast<std::size_t>(n));
  for (std::size_t g = 0; g < goals_.size() && g < posterior.size(); ++g) {
    if (!(posterior[g] > 0.0)) continue;
    std::fill(p.begin(), p.end(), 0.0);
    p[static_cast<std::size_t>(current)] = 1.0;
    for (int k = 0; k < steps; ++k) {
      std::fill(q_next.begin(), q_next.end(), 0.0);
      for (int s = 0; s < n; ++s) {
        const double ps = p[static_cast<std::size_t>(s)];
        if (ps == 0.0) continue;
        for (int a = 0; a < kActionCount; ++a) {
          const double pa = policy(static_cast<int>(g), s, a);
          if (pa > 0.0) q_next[static_cast<std::size_t>(a == kStay ? s : grid_.move(s, a))] += ps * pa;
        }
      }
      std::swap(p, q_next);
    }
    for (int s = 0; s < n; ++s) mix[static_cast<std::size_t>(s)] += posterior[g] * p[static_cast<std::size_t>(s)];
  }
  return mix;
}

int SoftMdp::predict_cell(int current, const std::vector<double>& posterior, int steps) const {
  const std::vector<double> d = future_cell_distribution(current, posterior, steps);
  int best = current;
  double best_p = 0.0;
  for (int s = 0; s < static_cast<int>(d.size()); ++s) {
    if (d[static_cast<std::size_t>(s)] > best_p + 1e-15) {
      best_p = d[static_cast<std::size_t>(s)];
      best = s;
    }
  }
  return best;
}

}  // namespace foresight::known
