#pragma once
// Debug pictures of a compiled map with Cairo: occupancy grid, free-space
// outline, graph (edges coloured by passability, nodes by kind, destinations
// named) and, for one focus node K, its visibility polygon, O_k, a FOV cone
// along its first edge and the FOV set. PNG or SVG, chosen by the extension.
#include <string>

#include "foresight/runtime/compiled_map.hpp"

namespace foresight {

struct RenderOptions {
  double scale_px_per_m = 0.0;  // 0: automatic (longer side ~1600 px, at least 4 px per cell)
  NodeId focus;                 // invalid: no focus node
  bool labels = true;           // node ids and destination names
  std::string title;            // first words of the title line, e.g. the map's file name
};

enum class ImageFormat { kPng, kSvg };

// Where the map lands in the picture: world (x_m, y_m) -> pixel (x_px, y_px),
// y pointing down in the picture and up in the world.
struct RenderGeometry {
  double scale_px_per_m = 0.0;
  double map_left_px = 0.0;  // pixel x of the grid's left edge (world origin_x_m)
  double map_top_px = 0.0;   // pixel y of the grid's top edge (world origin_y_m + height_m)
  int width_px = 0;
  int height_px = 0;
  double origin_x_m = 0.0;
  double top_y_m = 0.0;  // world y of the grid's top edge
  double x_px(double x_m) const { return map_left_px + (x_m - origin_x_m) * scale_px_per_m; }
  double y_px(double y_m) const { return map_top_px + (top_y_m - y_m) * scale_px_per_m; }
};

// Largest picture side accepted (Cairo's image surfaces stop at 32767).
constexpr int kMaxImageSidePx = 30000;

// px/m that makes the longer side of the map ~1600 px, at least 4 px per cell,
// and never more than kMaxImageSidePx.
double default_scale_px_per_m(const OccupancyGrid& grid);

// The layout render_map() uses. Throws std::invalid_argument for an empty grid,
// a non-positive scale, a picture larger than kMaxImageSidePx or a focus node
// out of range.
RenderGeometry render_geometry(const CompiledMap& map, const RenderOptions& options);

// The encoded picture (PNG or SVG bytes). Throws like render_geometry().
std::string render_map_bytes(const CompiledMap& map, const RenderOptions& options, ImageFormat format);

// Format from the extension of `path` (.png / .svg, any case), or throws
// std::invalid_argument.
ImageFormat image_format_for(const std::string& path);

// Renders and writes `path` atomically (write_file_atomically); throws
// std::invalid_argument for bad options, ArtifactError(kCannotWrite) when the
// file cannot be written (no partial file is left).
void render_map(const CompiledMap& map, const RenderOptions& options, const std::string& path);

}  // namespace foresight
