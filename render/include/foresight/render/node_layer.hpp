#pragma once
// The graph's nodes: a marker per node by kind (islands of the human graph
// in their own colours), small node ids (the numbers --node takes) and bold
// destination names. With a focus node, nodes K cannot see are faded and the
// ids step outside the focus rings.
#include "foresight/render/cairo_fwd.hpp"
#include "foresight/render/focus_overlay.hpp"
#include "foresight/render/geometry.hpp"
#include "foresight/render/graph_facts.hpp"
#include "foresight/runtime/core/compiled_map.hpp"

namespace foresight::render {

void draw_nodes(cairo_t* cr, const CompiledMap& map, const RenderGeometry& geo, const Focus& focus,
                const NodeComponents& components);

void draw_node_labels(cairo_t* cr, const CompiledMap& map, const RenderGeometry& geo, const Focus& focus);

}  // namespace foresight::render
