#pragma once
// The occupancy grid (free white, occupied dark grey, unknown hatched grey)
// and the free-space outline the compiler traced round it.
#include "foresight/render/cairo_fwd.hpp"
#include "foresight/render/encoding.hpp"
#include "foresight/render/geometry.hpp"
#include "foresight/runtime/core/compiled_map.hpp"

namespace foresight::render {

// Image pixels per grid cell: 1 for PNG; for SVG about the cell's size on
// screen, since SVG viewers smooth embedded images when they scale them up.
int grid_block_px(const CompiledMap& map, const RenderGeometry& geo, ImageFormat format);

// The grid as an image, `block` pixels per cell, painted scaled with
// nearest-neighbour filtering; rows flipped so the top row is the world's top.
void draw_grid(cairo_t* cr, const CompiledMap& map, const RenderGeometry& geo, int block);

void draw_free_space_outline(cairo_t* cr, const CompiledMap& map, const RenderGeometry& geo);

}  // namespace foresight::render
