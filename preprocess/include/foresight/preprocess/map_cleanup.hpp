#pragma once
// Map cleanup before skeletonisation (docs/map-compiler.md, "Map cleanup").
// Specks are small non-free blobs inside free space: SLAM noise, chair legs.
// They are left out of the grid the skeleton is computed on, so the medial
// axis follows rooms and corridors instead of looping round every speck;
// everything else (walkable regions, edge paths, passability, visibility)
// still sees them. Unknown cells are the one exception where cleanup changes
// the map: small enclosed unknown holes, or all of them, can read as free.
#include <cstdint>

#include "foresight/runtime/core/agent_parameters.hpp"
#include "foresight/runtime/core/occupancy_grid.hpp"

namespace foresight {

struct SpeckCleanup {
  OccupancyGrid skeleton_grid;  // the input with every speck turned free
  std::size_t specks = 0;       // blobs removed
  std::int64_t speck_cells = 0;
};

// 8-connected blobs of non-free cells that do not touch the map border and
// cover less than `speck_area_m2`.
SpeckCleanup remove_specks(const OccupancyGrid& grid, double speck_area_m2);

struct UnknownCleanup {
  std::size_t specks = 0;            // enclosed unknown blobs read as free
  std::int64_t cells_made_free = 0;  // by those and by unknown_is_free
};

// In place: unknown blobs enclosed by free cells smaller than
// cleanup.unknown_speck_area_m2 become free; then, with
// cleanup.unknown_is_free, every unknown cell.
UnknownCleanup apply_unknown_policy(OccupancyGrid& grid, const MapCleanupParameters& cleanup);

}  // namespace foresight
