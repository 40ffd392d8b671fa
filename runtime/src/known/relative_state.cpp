#include "foresight/runtime/known/relative_state.hpp"

#include <cstdlib>
#include <stdexcept>

namespace foresight::known {

RelativeStateSpace::RelativeStateSpace(int width_cells, int height_cells)
    : width_(width_cells), height_(height_cells), offsets_((2 * width_cells - 1) * (2 * height_cells - 1)) {
  if (width_cells < 1 || height_cells < 1) throw std::invalid_argument("relative states: grid size must be >= 1");
}

bool RelativeStateSpace::contains(const RelativeState& s) const {
  const auto in = [&](GridCell d) { return std::abs(d.x) < width_ && std::abs(d.y) < height_; };
  return in(s.person) && in(s.predicted);
}

int RelativeStateSpace::encode(const RelativeState& s) const {
  return offset_index(s.person) * offsets_ + offset_index(s.predicted);
}

RelativeState RelativeStateSpace::decode(int index) const {
  return {offset(index / offsets_), offset(index % offsets_)};
}

int RelativeStateSpace::encode_cells(const GridWorld& grid, int robot_cell, int person_cell, int predicted_cell) const {
  const GridCell r = grid.cell(robot_cell), h = grid.cell(person_cell), p = grid.cell(predicted_cell);
  return encode({{h.x - r.x, h.y - r.y}, {p.x - r.x, p.y - r.y}});
}

}  // namespace foresight::known
