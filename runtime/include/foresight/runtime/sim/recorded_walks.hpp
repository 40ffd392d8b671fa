#pragma once
// Recorded walks of real people, replayed as the simulated person
// (`find-bench --replay`, docs/habits.md): each walk is a timed polyline in
// the map's frame, as a motion-capture system or a tracker wrote it.
#include <vector>

#include "foresight/runtime/core/point2.hpp"

namespace foresight::sim {

struct RecordedWalk {
  std::vector<double> time_s;     // ascending, time_s.front() is the walk's start
  std::vector<Point2> positions;  // same size as time_s, at least 1

  double duration_s() const { return time_s.empty() ? 0.0 : time_s.back() - time_s.front(); }
  // Position `t` seconds after the start, linear between samples, held at the ends.
  Point2 at(double t) const;
};

struct RecordedWalks {
  std::vector<RecordedWalk> walks;
  // After a walk (and a wait) the person goes on with a walk that starts
  // within this distance of where they stand.
  double chain_radius_m = 1.5;
  // Waits between walks and walks per episode: the replay's own, so that
  // scenarios compared on one replay meet the same person.
  double wait_min_s = 10.0, wait_max_s = 60.0;
  int visits = 4;
};

}  // namespace foresight::sim
