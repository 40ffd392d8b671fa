#include "foresight/render/grid_layer.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "foresight/render/palette.hpp"
#include "foresight/render/surface.hpp"

namespace foresight::render {

int grid_block_px(const CompiledMap& map, const RenderGeometry& geo, ImageFormat format) {
  if (format != ImageFormat::kSvg) return 1;
  const int longest = std::max(map.grid.width_cells, map.grid.height_cells);
  const int cell_px = static_cast<int>(std::lround(geo.scale_px_per_m * map.grid.resolution_m));
  return std::clamp(cell_px, 1, std::max(1, 8192 / longest));
}

void draw_grid(cairo_t* cr, const CompiledMap& map, const RenderGeometry& geo, int block) {
  const OccupancyGrid& g = map.grid;
  SurfacePtr img(cairo_image_surface_create(CAIRO_FORMAT_RGB24, g.width_cells * block, g.height_cells * block),
                 cairo_surface_destroy);
  SurfacePtr unknown(cairo_image_surface_create(CAIRO_FORMAT_A8, g.width_cells * block, g.height_cells * block),
                     cairo_surface_destroy);
  check_cairo(cairo_surface_status(img.get()), "grid image");
  check_cairo(cairo_surface_status(unknown.get()), "unknown mask");
  cairo_surface_flush(img.get());
  cairo_surface_flush(unknown.get());
  unsigned char* data = cairo_image_surface_get_data(img.get());
  unsigned char* mask = cairo_image_surface_get_data(unknown.get());
  const int stride = cairo_image_surface_get_stride(img.get());
  const int mask_stride = cairo_image_surface_get_stride(unknown.get());
  bool any_unknown = false;
  for (int row = 0; row < g.height_cells * block; ++row) {
    const int cy = g.height_cells - 1 - row / block;
    auto* px = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(row) * stride);
    unsigned char* m = mask + static_cast<std::ptrdiff_t>(row) * mask_stride;
    for (int col = 0; col < g.width_cells * block; ++col) {
      const CellState state = g.at(col / block, cy);
      const std::uint32_t v = state == CellState::kFree       ? kFreeGrey
                              : state == CellState::kOccupied ? kOccupiedGrey
                                                              : kUnknownGrey;
      px[col] = 0xff000000u | (v << 16) | (v << 8) | v;
      m[col] = state == CellState::kUnknown ? 0xff : 0x00;
      any_unknown = any_unknown || state == CellState::kUnknown;
    }
  }
  cairo_surface_mark_dirty(img.get());
  cairo_surface_mark_dirty(unknown.get());

  const double image_px = geo.scale_px_per_m * g.resolution_m / block;
  cairo_matrix_t to_cells;  // device -> grid image space
  if (!g.rotated()) {
    cairo_matrix_init_scale(&to_cells, 1.0 / image_px, 1.0 / image_px);
    cairo_matrix_translate(&to_cells, -geo.map_left_px, -geo.map_top_px);
  } else {
    // Device px -> world (north up) -> the grid's frame (turned back by the
    // yaw about the origin corner) -> image columns and rows (rows top down).
    const double c = std::cos(g.origin_yaw_rad), s = std::sin(g.origin_yaw_rad);
    const double k = block / g.resolution_m, per_px = 1.0 / geo.scale_px_per_m;
    const double cx0 = geo.origin_x_m - g.origin_x_m, cy0 = geo.top_y_m - g.origin_y_m;
    const double xx = k * c * per_px, xy = -k * s * per_px, yx = k * s * per_px, yy = k * c * per_px;
    const double x0 = k * (c * cx0 + s * cy0) - xx * geo.map_left_px - xy * geo.map_top_px;
    const double y0 = k * (g.height_m() + s * cx0 - c * cy0) - yx * geo.map_left_px - yy * geo.map_top_px;
    cairo_matrix_init(&to_cells, xx, yx, xy, yy, x0, y0);
  }

  PatternPtr grid_pattern(cairo_pattern_create_for_surface(img.get()), cairo_pattern_destroy);
  cairo_pattern_set_filter(grid_pattern.get(), CAIRO_FILTER_NEAREST);
  cairo_pattern_set_matrix(grid_pattern.get(), &to_cells);
  cairo_set_source(cr, grid_pattern.get());
  cairo_rectangle(cr, geo.map_left_px, geo.map_top_px, geo.map_width_px, geo.map_height_px);
  cairo_fill(cr);

  if (any_unknown) {
    // Diagonal hatching over unknown cells, in screen space (8 px period).
    SurfacePtr hatch(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 8, 8), cairo_surface_destroy);
    {
      ContextPtr hc(cairo_create(hatch.get()), cairo_destroy);
      set_color(hc.get(), kColorUnknownHatch);
      cairo_set_line_width(hc.get(), 1.2);
      for (const double o : {-8.0, 0.0, 8.0}) {
        cairo_move_to(hc.get(), o, 8.0);
        cairo_line_to(hc.get(), o + 8.0, 0.0);
      }
      cairo_stroke(hc.get());
    }
    PatternPtr hatch_pattern(cairo_pattern_create_for_surface(hatch.get()), cairo_pattern_destroy);
    cairo_pattern_set_extend(hatch_pattern.get(), CAIRO_EXTEND_REPEAT);
    PatternPtr mask_pattern(cairo_pattern_create_for_surface(unknown.get()), cairo_pattern_destroy);
    cairo_pattern_set_filter(mask_pattern.get(), CAIRO_FILTER_NEAREST);
    cairo_pattern_set_matrix(mask_pattern.get(), &to_cells);
    cairo_set_source(cr, hatch_pattern.get());
    cairo_mask(cr, mask_pattern.get());
  }
}

void draw_free_space_outline(cairo_t* cr, const CompiledMap& map, const RenderGeometry& geo) {
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (const auto& r : map.free_space_rings) polygon_path(cr, geo, r);
  set_color(cr, kColorOutline, 0.9);
  cairo_set_line_width(cr, 1.5);
  cairo_stroke(cr);
}

}  // namespace foresight::render
