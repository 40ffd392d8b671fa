#pragma once
// Synthetic maps for the compiler tests: a grid of w x h metres at `res`,
// all occupied; carve() frees rectangles, block() occupies them again (by
// cell centre, strictly inside the rectangle).
#include <cmath>
#include <cstddef>

#include "foresight/preprocess/map_source.hpp"

namespace foresight::test {

struct GridBuilder {
  LoadedMap map;
  GridBuilder(double w, double h, double res) {
    map.grid.resolution_m = res;
    map.grid.width_cells = static_cast<int>(std::lround(w / res));
    map.grid.height_cells = static_cast<int>(std::lround(h / res));
    map.grid.cells.assign(static_cast<std::size_t>(map.grid.width_cells) * map.grid.height_cells, CellState::kOccupied);
    map.source_path = "synthetic.yaml";
  }
  GridBuilder& set(double x0, double y0, double x1, double y1, CellState state) {
    auto& g = map.grid;
    for (int y = 0; y < g.height_cells; ++y) {
      for (int x = 0; x < g.width_cells; ++x) {
        const double cx = g.cell_center_x_m(x), cy = g.cell_center_y_m(y);
        if (cx > x0 && cx < x1 && cy > y0 && cy < y1) g.cells[g.index(x, y)] = state;
      }
    }
    return *this;
  }
  GridBuilder& carve(double x0, double y0, double x1, double y1) { return set(x0, y0, x1, y1, CellState::kFree); }
  GridBuilder& block(double x0, double y0, double x1, double y1) { return set(x0, y0, x1, y1, CellState::kOccupied); }
};

}  // namespace foresight::test
