#include "simulated_walks.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "foresight/runtime/core/math.hpp"
#include "foresight/runtime/sim/person_walker.hpp"
#include "foresight/runtime/sim/rng.hpp"

namespace foresight::cli {
namespace {

constexpr double kDriftPerStep = 0.9;

}  // namespace

SimulatedWalks simulated_walks_csv(const CompiledMap& map, const SimulatedWalkOptions& o) {
  if (o.people < 1) throw std::invalid_argument("people must be >= 1");
  if (o.visits < 1) throw std::invalid_argument("visits must be >= 1");
  if (o.max_steps < 1) throw std::invalid_argument("max_steps must be >= 1");
  if (!(o.drift_m >= 0.0 && std::isfinite(o.drift_m))) throw std::invalid_argument("drift_m must be finite and >= 0");
  if (!(o.noise_m >= 0.0 && std::isfinite(o.noise_m))) throw std::invalid_argument("noise_m must be finite and >= 0");
  if (!(o.track_loss_per_s >= 0.0 && std::isfinite(o.track_loss_per_s)))
    throw std::invalid_argument("track_loss_per_s must be finite and >= 0");
  if (!(o.track_gap_min_s >= 0.0 && o.track_gap_min_s <= o.track_gap_max_s && std::isfinite(o.track_gap_max_s)))
    throw std::invalid_argument("the track gap must be 0 <= min <= max");
  if (!(o.missed_detection >= 0.0 && o.missed_detection < 1.0))
    throw std::invalid_argument("missed_detection must be in [0, 1)");
  if (o.view) {
    const std::array<double, 4>& v = *o.view;
    if (!(std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]) && std::isfinite(v[3]) && v[0] < v[2] &&
          v[1] < v[3]))
      throw std::invalid_argument("the view must be x_min,y_min,x_max,y_max with min < max");
  }
  const auto in_view = [&o](Point2 p) {
    return !o.view ||
           ((*o.view)[0] <= p.x_m && p.x_m <= (*o.view)[2] && (*o.view)[1] <= p.y_m && p.y_m <= (*o.view)[3]);
  };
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
    sim::Rng losses = sim::Rng(o.seed + 2).split(static_cast<std::uint64_t>(k));
    sim::Rng misses = sim::Rng(o.seed + 3).split(static_cast<std::uint64_t>(k));
    const double loss_per_step = 1.0 - std::exp(-o.track_loss_per_s * walker.dt_s());
    Point2 drift{0.0, 0.0};
    bool step_written = false;   // a loss needs a sample before it
    int returns = 0;             // tracks ended so far: the id's suffix
    int written_part = -1;       // the suffix of the last row written
    double lost_until_s = -1.0;  // while the time is below it, the tracker has lost the walker
    bool was_waiting = true;     // the walker waited at the last row
    struct HiddenRow {
      double t_s;
      Point2 seen, at;  // the sample, and where the walker was
    };
    std::optional<HiddenRow> waited_at;  // the last hidden row of a wait, while hidden
    auto write_row = [&](double t_s, Point2 seen) {
      if (returns != written_part) {  // a walker lost for good at its end makes no track
        written_part = returns;
        ++result.tracks;
      }
      csv << t_s << ",p" << k;
      if (returns > 0) csv << "." << returns;
      csv << "," << seen.x_m << "," << seen.y_m << "\n";
      step_written = true;
      ++result.rows;
    };
    // Out of sight (a hidden wait, or outside the view): the track ends.
    auto end_track = [&] {
      if (written_part == returns) ++returns;
    };
    auto row = [&] {
      drift = Point2{kDriftPerStep * drift.x_m + innovation_m * standard_normal_box_muller(noise),
                     kDriftPerStep * drift.y_m + innovation_m * standard_normal_box_muller(noise)};
      const double t_s = static_cast<double>(walker.step_count()) * walker.dt_s();
      const Point2 seen{walker.position().x_m + drift.x_m + o.noise_m * standard_normal_box_muller(noise),
                        walker.position().y_m + drift.y_m + o.noise_m * standard_normal_box_muller(noise)};
      // Hidden while waiting at a destination, but seen on the step that arrives there.
      const bool arrived_now = walker.waiting() && !was_waiting;
      was_waiting = walker.waiting();
      if (o.hide_waits && walker.waiting() && !arrived_now) {
        end_track();
        waited_at = HiddenRow{t_s, seen, walker.position()};
        return;
      }
      if (!in_view(walker.position())) {  // the camera sees where the person is; the tracker's noise is its own
        end_track();
        waited_at.reset();
        return;
      }
      if (t_s < lost_until_s) return;
      if (o.track_loss_per_s > 0.0 && step_written && losses.uniform01() < loss_per_step) {
        lost_until_s = t_s + o.track_gap_min_s + (o.track_gap_max_s - o.track_gap_min_s) * losses.uniform01();
        ++returns;
        return;
      }
      if (waited_at && in_view(waited_at->at)) write_row(waited_at->t_s, waited_at->seen);  // leaving the destination
      waited_at.reset();
      if (o.missed_detection > 0.0 && misses.uniform01() < o.missed_detection) return;
      write_row(t_s, seen);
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
