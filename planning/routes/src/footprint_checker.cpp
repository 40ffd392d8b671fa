#include "foresight/planning/routes/footprint_checker.hpp"

#include <algorithm>
#include <cmath>

#include "foresight/runtime/core/math.hpp"

namespace foresight {
namespace {

struct Box {
  double x0, y0, x1, y1;
};

double point_box_distance_m(Point2 p, const Box& b) {
  const double dx = std::max({b.x0 - p.x_m, 0.0, p.x_m - b.x1});
  const double dy = std::max({b.y0 - p.y_m, 0.0, p.y_m - b.y1});
  return std::hypot(dx, dy);
}

// Liang-Barsky: does the segment a-b meet the closed box?
bool segment_meets_box(Point2 a, Point2 b, const Box& box) {
  double t0 = 0.0, t1 = 1.0;
  const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {a.x_m - box.x0, box.x1 - a.x_m, a.y_m - box.y0, box.y1 - a.y_m};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;
    } else {
      const double t = q[i] / p[i];
      if (p[i] < 0.0) {
        t0 = std::max(t0, t);
      } else {
        t1 = std::min(t1, t);
      }
      if (t0 > t1) return false;
    }
  }
  return true;
}

double segment_box_distance_m(Point2 a, Point2 b, const Box& box) {
  if (segment_meets_box(a, b, box)) return 0.0;
  double d = std::min(point_box_distance_m(a, box), point_box_distance_m(b, box));
  const Point2 corners[4] = {{box.x0, box.y0}, {box.x1, box.y0}, {box.x0, box.y1}, {box.x1, box.y1}};
  for (const Point2& c : corners) d = std::min(d, point_segment_distance_m(c, a, b));
  return d;
}

}  // namespace

FootprintChecker::FootprintChecker(const ClearanceField& field, RobotFootprint footprint, double extra_margin_m)
    : field_(&field), footprint_(std::move(footprint)), extra_margin_m_(std::max(0.0, extra_margin_m)) {
  polygon_margin_m_ = footprint_.inflation_m() + extra_margin_m_;
  const OccupancyGrid& g = field.grid();
  boundary_.assign(g.cell_count(), 0);
  for (int y = 0; y < g.height_cells; ++y) {
    for (int x = 0; x < g.width_cells; ++x) {
      if (g.is_free(x, y)) continue;
      bool near_free = false;
      for (int dy = -1; dy <= 1 && !near_free; ++dy) {
        for (int dx = -1; dx <= 1 && !near_free; ++dx) near_free = g.is_free(x + dx, y + dy);
      }
      boundary_[g.index(x, y)] = near_free ? 1 : 0;
    }
  }
}

bool FootprintChecker::point_is_free(Point2 p) const {
  const OccupancyGrid& g = field_->grid();
  const CellCoord c = g.cell_of(p);
  return g.is_free(c.x, c.y);
}

bool FootprintChecker::is_free(const Waypoint& world_pose) const {
  const OccupancyGrid& g = field_->grid();
  // The cell arithmetic below is in the grid's own frame (the world one
  // unless the map is rotated).
  const Point2 at = g.to_grid_frame({world_pose.x_m, world_pose.y_m});
  const Waypoint pose{at.x_m, at.y_m, world_pose.yaw_rad - g.origin_yaw_rad};
  const int cx = g.world_to_cell_x(pose.x_m), cy = g.world_to_cell_y(pose.y_m);
  if (!g.is_free(cx, cy)) return false;
  // Bounds on the exact distance from the origin to the nearest non-free square.
  const double offset = std::hypot(pose.x_m - g.cell_center_x_m(cx), pose.y_m - g.cell_center_y_m(cy));
  const double centre = field_->cell_clearance_m(cx, cy);
  const double lower = centre - ClearanceField::kCentreSlackCells * g.resolution_m - offset;
  const double upper = centre + offset;
  const double reach = reach_m();
  const double inscribed =
      footprint_.inscribed_radius_m() > 0.0 ? footprint_.inscribed_radius_m() + extra_margin_m_ : 0.0;
  if (lower > reach) return true;
  if (upper < inscribed) return false;
  if (footprint_.is_circle()) {
    const Point2 p{world_pose.x_m, world_pose.y_m};
    return field_->point_clearance_m(p, reach + g.resolution_m) > reach;
  }
  return polygon_is_free(pose);
}

bool FootprintChecker::polygon_is_free(const Waypoint& grid_frame_pose) const {
  const OccupancyGrid& g = field_->grid();
  const std::vector<Point2> body = footprint_.placed(grid_frame_pose);
  const double m = polygon_margin_m_;
  double x0 = body[0].x_m, x1 = x0, y0 = body[0].y_m, y1 = y0;
  for (const Point2& p : body) {
    x0 = std::min(x0, p.x_m);
    x1 = std::max(x1, p.x_m);
    y0 = std::min(y0, p.y_m);
    y1 = std::max(y1, p.y_m);
  }
  // Only non-free cells touching free space can be the first one the body
  // reaches (the body is connected and its origin cell is free); cells beyond
  // the map's one-cell rim are never such cells.
  const int ix0 = std::max(-1, g.world_to_cell_x(x0 - m)), ix1 = std::min(g.width_cells, g.world_to_cell_x(x1 + m));
  const int iy0 = std::max(-1, g.world_to_cell_y(y0 - m)), iy1 = std::min(g.height_cells, g.world_to_cell_y(y1 + m));
  for (int y = iy0; y <= iy1; ++y) {
    for (int x = ix0; x <= ix1; ++x) {
      if (g.in_bounds(x, y) && !boundary_[g.index(x, y)]) continue;
      const Box box{g.origin_x_m + x * g.resolution_m, g.origin_y_m + y * g.resolution_m,
                    g.origin_x_m + (x + 1) * g.resolution_m, g.origin_y_m + (y + 1) * g.resolution_m};
      if (polygon_contains(body, {0.5 * (box.x0 + box.x1), 0.5 * (box.y0 + box.y1)})) return false;
      for (std::size_t i = 0; i < body.size(); ++i) {
        if (segment_box_distance_m(body[i], body[(i + 1) % body.size()], box) <= m) return false;
      }
    }
  }
  return true;
}

}  // namespace foresight
