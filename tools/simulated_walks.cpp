#include "simulated_walks.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "foresight/runtime/sim/person_walker.hpp"
#include "foresight/runtime/sim/rng.hpp"

namespace foresight::cli {
namespace {

constexpr double kDriftPerStep = 0.9;
constexpr double kTwoPi = 6.283185307179586476925286766559;

// Box-Muller: one standard normal draw from two uniforms.
double gaussian(sim::Rng& rng) {
  const double u = std::max(rng.uniform01(), 1e-300);
  return std::sqrt(-2.0 * std::log(u)) * std::cos(kTwoPi * rng.uniform01());
}

}  // namespace

SimulatedWalks simulated_walks_csv(const CompiledMap& map, const SimulatedWalkOptions& o) {
  if (o.people < 1) throw std::invalid_argument("people must be >= 1");
  if (o.visits < 1) throw std::invalid_argument("visits must be >= 1");
  if (o.max_steps < 1) throw std::invalid_argument("max_steps must be >= 1");
  if (!(o.drift_m >= 0.0 && std::isfinite(o.drift_m))) throw std::invalid_argument("drift_m must be finite and >= 0");
  if (!(o.noise_m >= 0.0 && std::isfinite(o.noise_m))) throw std::invalid_argument("noise_m must be finite and >= 0");
  // Innovation of the AR(1) drift whose stationary deviation is drift_m.
  const double innovation_m = o.drift_m * std::sqrt(1.0 - kDriftPerStep * kDriftPerStep);
  PersonModel model = map.person;
  model.human.visits = o.visits;
  SimulatedWalks result;
  std::ostringstream csv;
  csv.precision(10);
  csv << "t,person_id,x,y\n";
  for (int k = 0; k < o.people; ++k) {
    sim::PersonStartOptions start;
    start.initial_wait = sim::InitialWait::kFull;
    sim::PersonWalker walker(map, model, start, sim::Rng(o.seed).split(static_cast<std::uint64_t>(k)));
    sim::Rng noise = sim::Rng(o.seed + 1).split(static_cast<std::uint64_t>(k));
    Point2 drift{0.0, 0.0};
    auto row = [&] {
      drift = Point2{kDriftPerStep * drift.x_m + innovation_m * gaussian(noise),
                     kDriftPerStep * drift.y_m + innovation_m * gaussian(noise)};
      csv << static_cast<double>(walker.step_count()) * walker.dt_s() << ",p" << k << ","
          << walker.position().x_m + drift.x_m + o.noise_m * gaussian(noise) << ","
          << walker.position().y_m + drift.y_m + o.noise_m * gaussian(noise) << "\n";
      ++result.rows;
    };
    for (std::int64_t step = 0; step < o.max_steps && !walker.finished(); ++step) {
      row();
      walker.step();
    }
    row();
    result.longest_s = std::max(result.longest_s, static_cast<double>(walker.step_count()) * walker.dt_s());
  }
  result.csv = csv.str();
  return result;
}

}  // namespace foresight::cli
