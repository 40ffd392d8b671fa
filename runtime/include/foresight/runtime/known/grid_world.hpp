#pragma once
// The chapter-4 grid world (dissertation 4.4.1): the map cut into square
// cells of `cell_m` (0.6 m), nine actions per cell (stay + the eight
// neighbours), and collision checking that is independent of that coarse
// grid: a move is allowed only if a disc of the agent's radius, swept along
// the straight segment between the two cell centres and sampled every
// `collision_step_m` (3 cm), never overlaps a cell of the occupancy map that
// is not free (occupied, unknown or outside the map).
//
// Cell (0, 0) is the lower-left cell; its lower-left corner is the map's
// origin (REP-103, docs/maps-and-scenarios.md), and the cells run along the
// map's own axes (turned by its yaw in the world). Cells are indexed
// y * width + x. Cells and metres never mix: GridCell holds cell numbers,
// Point2 metres.
#include <array>
#include <vector>

#include "foresight/runtime/core/disc_collision.hpp"
#include "foresight/runtime/core/occupancy_grid.hpp"
#include "foresight/runtime/core/point2.hpp"

namespace foresight::known {

// Action 0 stays; 1..8 go E, NE, N, NW, W, SW, S, SE.
constexpr int kActionCount = 9;
constexpr int kStay = 0;
constexpr std::array<int, kActionCount> kActionDx = {0, 1, 1, 0, -1, -1, -1, 0, 1};
constexpr std::array<int, kActionCount> kActionDy = {0, 0, 1, 1, 1, 0, -1, -1, -1};

struct GridCell {
  int x = 0;
  int y = 0;
};

struct GridWorldOptions {
  double cell_m = 0.6;             // planning cell edge (4.4.1)
  double collision_step_m = 0.03;  // sampling step of the swept-disc check (4.4.1)
};

// The map-level disc checks (disc_collision.hpp), also under known::.
using foresight::clearance_m;
using foresight::disc_is_free;
using foresight::segment_is_free;

class GridWorld {
 public:
  // How a cell counts as passable for the agent.
  enum class CellRule {
    kCentre,    // the disc fits at the cell centre (the robot: it drives centre to centre)
    kAnywhere,  // the disc fits somewhere in the cell (the person, who walks freely)
  };

  // Cuts `map` into cells and checks every move. Throws std::invalid_argument
  // for a non-positive size, radius or step, or a map smaller than one cell.
  static GridWorld build(const OccupancyGrid& map, double radius_m, CellRule rule,
                         const GridWorldOptions& options = {});

  int width_cells() const { return width_; }
  int height_cells() const { return height_; }
  int cell_count() const { return width_ * height_; }
  double cell_m() const { return cell_m_; }
  double radius_m() const { return radius_m_; }

  int index(GridCell c) const { return c.y * width_ + c.x; }
  GridCell cell(int index) const { return {index % width_, index / width_}; }
  bool in_bounds(GridCell c) const { return c.x >= 0 && c.y >= 0 && c.x < width_ && c.y < height_; }
  Point2 centre(int index) const;
  // Cell containing p, or -1 outside the grid.
  int cell_at(Point2 p) const;

  bool passable(int index) const { return passable_[static_cast<std::size_t>(index)] != 0; }
  // Target of `action` from `index`, or -1 when the move is not allowed
  // (neighbour outside the grid or not passable, or the swept disc collides).
  // Stay is allowed in every passable cell.
  int move(int index, int action) const {
    return moves_[static_cast<std::size_t>(index) * kActionCount + static_cast<std::size_t>(action)];
  }
  // Metres driven by an action: 0 (stay), cell_m or sqrt(2) cell_m.
  double action_length_m(int action) const;

  // The passable cell nearest to `index` by centre distance (itself when
  // passable; ties to the lower index); -1 if no cell is passable.
  int nearest_passable(int index) const { return nearest_[static_cast<std::size_t>(index)]; }
  // Clearance of each cell centre to the nearest non-free map cell (capped at 2 m).
  double centre_clearance_m(int index) const { return clearance_[static_cast<std::size_t>(index)]; }

 private:
  int width_ = 0, height_ = 0;
  double cell_m_ = 0.6, radius_m_ = 0.0;
  // The map's frame: origin and yaw only (no cells), for world <-> grid frame.
  OccupancyGrid frame_;
  // A cell's centre in the map's own frame (centre() is its world position).
  Point2 grid_frame_centre(int index) const;
  std::vector<char> passable_;
  std::vector<int> moves_;  // cell_count * kActionCount
  std::vector<int> nearest_;
  std::vector<double> clearance_;
};

}  // namespace foresight::known
