#pragma once
// The chapter-4 learning state (dissertation Eq. 28):
//   s_t = [x^h_t - x^r_t ; x^h_{t+i} - x^r_t]
// the person's cell and the person's predicted cell i steps ahead, both
// relative to the robot's cell, in whole cells of the grid world. On a
// W x H grid each offset lies in [-(W-1), W-1] x [-(H-1), H-1], so there are
// ((2W-1)(2H-1))^2 states (27225 on the 8 x 6 grid of Fig. 7), numbered
// densely for the Q-table.
#include "foresight/runtime/known/grid_world.hpp"

namespace foresight::known {

struct RelativeState {
  GridCell person;     // x^h_t - x^r_t, cells
  GridCell predicted;  // x^h_{t+i} - x^r_t, cells
};

inline bool operator==(const RelativeState& a, const RelativeState& b) {
  return a.person.x == b.person.x && a.person.y == b.person.y && a.predicted.x == b.predicted.x &&
         a.predicted.y == b.predicted.y;
}

class RelativeStateSpace {
 public:
  // Throws std::invalid_argument for a non-positive size.
  RelativeStateSpace(int width_cells, int height_cells);
  explicit RelativeStateSpace(const GridWorld& grid) : RelativeStateSpace(grid.width_cells(), grid.height_cells()) {}

  int state_count() const { return offsets_ * offsets_; }
  // Dense index; requires every offset within the grid's range (contains()).
  int encode(const RelativeState& s) const;
  RelativeState decode(int index) const;
  bool contains(const RelativeState& s) const;
  // The state of robot, person and predicted cells given as grid indices.
  int encode_cells(const GridWorld& grid, int robot_cell, int person_cell, int predicted_cell) const;

 private:
  int offset_index(GridCell d) const { return (d.y + height_ - 1) * (2 * width_ - 1) + (d.x + width_ - 1); }
  GridCell offset(int index) const {
    return {index % (2 * width_ - 1) - (width_ - 1), index / (2 * width_ - 1) - (height_ - 1)};
  }
  int width_, height_;
  int offsets_;  // (2W-1)(2H-1)
};

}  // namespace foresight::known
