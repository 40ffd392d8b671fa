#include "foresight/runtime/sim/recorded_walks.hpp"

#include <algorithm>

namespace foresight::sim {

Point2 RecordedWalk::at(double t) const {
  if (positions.empty()) return Point2{};
  const double when = time_s.front() + t;
  if (when <= time_s.front()) return positions.front();
  if (when >= time_s.back()) return positions.back();
  const std::size_t hi =
      static_cast<std::size_t>(std::upper_bound(time_s.begin(), time_s.end(), when) - time_s.begin());
  const std::size_t lo = hi - 1;
  const double span = time_s[hi] - time_s[lo];
  const double f = span > 0.0 ? (when - time_s[lo]) / span : 0.0;
  return Point2{positions[lo].x_m + f * (positions[hi].x_m - positions[lo].x_m),
                positions[lo].y_m + f * (positions[hi].y_m - positions[lo].y_m)};
}

}  // namespace foresight::sim
