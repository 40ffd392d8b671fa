#include "foresight/planning/learning/known_prediction.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace foresight {

namespace {

double step_duration_s(const KnownWorld& world) { return world.spec.grid.cell_m / world.spec.robot_speed_mps; }

// Point at arc length s along the polyline.
Point2 point_at(const std::vector<Point2>& pts, double s) {
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const double l = std::hypot(pts[i].x_m - pts[i - 1].x_m, pts[i].y_m - pts[i - 1].y_m);
    if (s <= l) {
      const double f = l > 0.0 ? s / l : 0.0;
      return {pts[i - 1].x_m + f * (pts[i].x_m - pts[i - 1].x_m), pts[i - 1].y_m + f * (pts[i].y_m - pts[i - 1].y_m)};
    }
    s -= l;
  }
  return pts.back();
}

int cell_of(const KnownWorld& world, Point2 p) {
  const int c = world.person_grid.cell_at(p);
  return c < 0 ? -1 : world.person_grid.nearest_passable(c);
}

struct Samples {
  std::vector<Point2> position;
  std::vector<double> travelled_m;
  int arrival = 0;
};

Samples sample(const KnownWorld& world, const KnownTrajectory& t, int extra_steps) {
  const double step_m = t.speed_mps * step_duration_s(world);
  const double length = t.length_m();
  Samples s;
  s.arrival = static_cast<int>(std::ceil(length / step_m - 1e-9));
  for (int k = 0; k <= s.arrival + extra_steps; ++k) {
    const double along = std::min(length, k * step_m);
    s.position.push_back(point_at(t.points, along));
    s.travelled_m.push_back(along);
  }
  return s;
}

double log_likelihood(const known::SoftMdp& mdp, const std::vector<std::vector<int>>& cells,
                      const std::vector<int>& goals) {
  double ll = 0.0;
  for (std::size_t k = 0; k < cells.size(); ++k) {
    const std::vector<int>& c = cells[k];
    for (std::size_t i = 1; i < c.size(); ++i) {
      if (c[i - 1] == mdp.goal_cell(goals[k])) break;
      for (int a = 0; a < known::kActionCount; ++a) {
        if (mdp.grid().move(c[i - 1], a) != c[i]) continue;
        ll += std::log(std::max(mdp.policy(goals[k], c[i - 1], a), 1e-300));
        break;
      }
    }
  }
  return ll;
}

}  // namespace

std::vector<int> person_cells(const KnownWorld& world, const KnownTrajectory& t) {
  const Samples s = sample(world, t, 0);
  std::vector<int> out;
  for (const Point2& p : s.position) out.push_back(cell_of(world, p));
  return out;
}

KnownPredictor train_known_predictor(const KnownWorld& world, const std::vector<KnownTrajectory>& training,
                                     const KnownPredictorOptions& options) {
  if (training.empty()) throw std::invalid_argument("predictor: no training trajectories");
  if (options.prediction_steps < 0) throw std::invalid_argument("predictor: prediction steps must be >= 0");
  std::vector<std::vector<int>> cells;
  std::vector<int> goals;
  for (const KnownTrajectory& t : training) {
    cells.push_back(person_cells(world, t));
    goals.push_back(t.to);
  }
  const std::size_t n = world.spec.locations.size();
  double best_ll = -std::numeric_limits<double>::infinity();
  known::SoftMdpReward best;
  bool found = false;
  for (const double step : options.step_costs_per_m) {
    for (const double obstacle : options.obstacle_weights) {
      const known::SoftMdpReward r{step, obstacle, options.obstacle_range_m};
      try {
        const known::SoftMdp mdp = known::SoftMdp::build(world.person_grid, world.location_cells, r);
        const double ll = log_likelihood(mdp, cells, goals);
        if (ll > best_ll) {
          best_ll = ll;
          best = r;
          found = true;
        }
      } catch (const std::invalid_argument&) {
        // Too weak a step cost: the soft values diverge; not a candidate.
      }
    }
  }
  if (!found) throw std::invalid_argument("predictor: no candidate reward weights converge");
  KnownPredictor p{
      known::SoftMdp::build(world.person_grid, world.location_cells, best), {}, options.prediction_steps, best_ll};
  p.priors.assign(n, std::vector<double>(n, 0.0));
  std::vector<double> from_count(n, 0.0);
  for (const KnownTrajectory& t : training) {
    p.priors[static_cast<std::size_t>(t.from)][static_cast<std::size_t>(t.to)] += 1.0;
    from_count[static_cast<std::size_t>(t.from)] += 1.0;
  }
  for (std::size_t f = 0; f < n; ++f) {
    for (double& v : p.priors[f]) v = from_count[f] > 0.0 ? v / from_count[f] : 0.0;
  }
  return p;
}

PersonTimeline make_person_timeline(const KnownWorld& world, const KnownPredictor& predictor,
                                    const KnownTrajectory& trajectory, int extra_steps) {
  const Samples s = sample(world, trajectory, extra_steps);
  PersonTimeline tl;
  tl.start = trajectory.from;
  tl.destination = trajectory.to;
  tl.destination_position = trajectory.points.back();
  tl.arrival_step = s.arrival;
  tl.position = s.position;
  tl.travelled_m = s.travelled_m;
  std::vector<int> prefix;
  const std::vector<double>& prior = predictor.priors[static_cast<std::size_t>(trajectory.from)];
  for (const Point2& p : s.position) {
    const int c = cell_of(world, p);
    if (c < 0) throw std::invalid_argument("predictor: the person left the grid");
    tl.cell.push_back(c);
    prefix.push_back(c);
    const std::vector<double> posterior = predictor.mdp.destination_posterior(prefix, prior);
    tl.predicted_cell.push_back(predictor.mdp.predict_cell(c, posterior, predictor.prediction_steps));
  }
  return tl;
}

}  // namespace foresight
