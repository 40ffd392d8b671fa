#pragma once
// Tile coding (Sutton & Barto, Reinforcement Learning, 2nd ed., 9.5.4): a
// point of a few continuous variables becomes one active binary feature per
// tiling; the tilings are grids of the same tile width, each displaced by a
// fraction of a tile (asymmetrically: tiling t is shifted by t (2d + 1) / T
// tiles along dimension d), so nearby points share most features and far
// ones none. Values outside a dimension's range fall into its edge tiles.
// A linear value function over these features generalises between nearby
// states; its memory is the feature count, whatever the map.
#include <cstddef>
#include <vector>

namespace foresight::follow {

struct TileDimension {
  double low = 0.0;   // the range covered by tiles (values outside clamp to the edge tiles)
  double high = 1.0;  // > low
  double tile = 0.1;  // tile width, > 0
};

class TileCoding {
 public:
  // `tilings` >= 1; std::invalid_argument for a bad dimension.
  TileCoding(std::vector<TileDimension> dimensions, int tilings);

  int tilings() const { return tilings_; }
  // Features of all tilings together.
  int feature_count() const { return tilings_ * tiles_per_tiling_; }
  // Appends the `tilings()` active features of `point` (one value per
  // dimension), each plus `offset`.
  void active(const double* point, int offset, std::vector<int>& out) const;

 private:
  std::vector<TileDimension> dimensions_;
  std::vector<int> tiles_;   // per dimension: tiles per tiling
  std::vector<int> stride_;  // per dimension: index stride within a tiling
  int tilings_ = 1;
  int tiles_per_tiling_ = 1;
};

}  // namespace foresight::follow
