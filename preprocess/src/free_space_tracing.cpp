#include <cstdint>

#include "free_space_geometry.hpp"

namespace foresight::detail {
namespace {

// Directions of boundary edges between cell corners.
enum Dir : int { kEast = 0, kNorth = 1, kWest = 2, kSouth = 3 };
constexpr int kDx[4] = {1, 0, -1, 0};
constexpr int kDy[4] = {0, 1, 0, -1};

}  // namespace

std::vector<Ring> trace_free_space_rings(const OccupancyGrid& grid, const FreeComponents& components) {
  const int w = grid.width_cells, h = grid.height_cells;
  const int vw = w + 1;  // corner vertices per row
  auto kept = [&](int x, int y) { return grid.in_bounds(x, y) && components.kept(grid.index(x, y)); };
  // Outgoing boundary edges per corner, one bit per direction; free on the left.
  std::vector<std::uint8_t> out(static_cast<std::size_t>(vw) * (h + 1), 0);
  auto vid = [&](int x, int y) { return static_cast<std::size_t>(y) * vw + x; };
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (!kept(x, y)) continue;
      if (!kept(x, y - 1)) out[vid(x, y)] |= 1 << kEast;
      if (!kept(x + 1, y)) out[vid(x + 1, y)] |= 1 << kNorth;
      if (!kept(x, y + 1)) out[vid(x + 1, y + 1)] |= 1 << kWest;
      if (!kept(x - 1, y)) out[vid(x, y + 1)] |= 1 << kSouth;
    }
  }
  std::vector<Ring> rings;
  for (std::size_t s = 0; s < out.size(); ++s) {
    while (out[s]) {
      int d0 = 0;
      while (!(out[s] & (1 << d0))) ++d0;
      const int sx = static_cast<int>(s % vw), sy = static_cast<int>(s / vw);
      std::vector<std::pair<int, int>> corners;
      out[s] &= ~(1 << d0);
      int x = sx + kDx[d0], y = sy + kDy[d0], d = d0;
      corners.push_back({sx, sy});
      while (true) {
        const std::size_t v = vid(x, y);
        int candidates = out[v];
        if (v == s) candidates |= 1 << d0;
        // Prefer turning left, then straight, then right: keeps the free cell
        // being followed on the left and splits diagonal pinches.
        int next = -1;
        for (int turn : {1, 0, 3}) {
          const int nd = (d + turn) % 4;
          if (candidates & (1 << nd)) {
            next = nd;
            break;
          }
        }
        if (next < 0) break;  // cannot happen on a consistent boundary
        if (v == s && next == d0) break;
        if (next != d) corners.push_back({x, y});
        out[v] &= ~(1 << next);
        d = next;
        x += kDx[d];
        y += kDy[d];
      }
      // The start corner is a real corner only if the ring turns there.
      if (corners.size() >= 2 && d == d0) corners.erase(corners.begin());
      if (corners.size() < 3) continue;
      Ring ring;
      ring.reserve(corners.size());
      for (const auto& [cx, cy] : corners) {
        ring.push_back({grid.origin_x_m + cx * grid.resolution_m, grid.origin_y_m + cy * grid.resolution_m});
      }
      rings.push_back(std::move(ring));
    }
  }
  return rings;
}

}  // namespace foresight::detail
