#include "foresight/runtime/follow/tile_coding.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace foresight::follow {

TileCoding::TileCoding(std::vector<TileDimension> dimensions, int tilings)
    : dimensions_(std::move(dimensions)), tilings_(tilings) {
  if (tilings < 1) throw std::invalid_argument("tile coding: tilings must be >= 1");
  if (dimensions_.empty()) throw std::invalid_argument("tile coding: no dimension");
  for (const TileDimension& d : dimensions_) {
    if (!(d.high > d.low) || !(d.tile > 0.0) || !std::isfinite(d.low) || !std::isfinite(d.high))
      throw std::invalid_argument("tile coding: every dimension needs low < high and a tile width > 0");
    // One tile more than the range holds: the displaced tilings reach past its end.
    tiles_.push_back(static_cast<int>(std::ceil((d.high - d.low) / d.tile)) + 1);
  }
  stride_.assign(dimensions_.size(), 1);
  for (std::size_t d = 1; d < dimensions_.size(); ++d) stride_[d] = stride_[d - 1] * tiles_[d - 1];
  tiles_per_tiling_ = stride_.back() * tiles_.back();
}

void TileCoding::active(const double* point, int offset, std::vector<int>& out) const {
  for (int t = 0; t < tilings_; ++t) {
    int index = 0;
    for (std::size_t d = 0; d < dimensions_.size(); ++d) {
      const TileDimension& dim = dimensions_[d];
      const double x = std::clamp(point[d], dim.low, dim.high);
      const double shift = static_cast<double>(t * (2 * static_cast<int>(d) + 1) % tilings_) / tilings_;
      const int tile = std::clamp(static_cast<int>(std::floor((x - dim.low) / dim.tile + shift)), 0, tiles_[d] - 1);
      index += tile * stride_[d];
    }
    out.push_back(offset + t * tiles_per_tiling_ + index);
  }
}

}  // namespace foresight::follow
