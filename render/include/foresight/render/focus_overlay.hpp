#pragma once
// `render --node K`: what node K sees. O_k (the nodes visible within range,
// 360°) and the FOV set along K's first edge, drawn as rings round those
// nodes, K itself as a distinct marker; the areas behind them are the
// visibility layer (visibility_layer.hpp).
#include <string>
#include <vector>

#include "foresight/render/cairo_fwd.hpp"
#include "foresight/render/geometry.hpp"
#include "foresight/runtime/core/compiled_map.hpp"

namespace foresight::render {

struct Focus {
  bool active = false;  // false: no focus node, nothing drawn
  NodeId node;
  bool has_edge = false;        // K has an edge, hence a FOV set
  NodeId toward;                // the first edge's other end
  double heading_rad = 0.0;     // along the first piece of that edge; world frame, counter-clockwise from +x
  std::vector<NodeId> visible;  // O_k
  std::vector<NodeId> fov;      // the FOV set of the first edge, leaving K
};

// K's view (inactive for an invalid id). K must be a node of `map`.
Focus make_focus(const CompiledMap& map, NodeId k);

bool focus_sees(const Focus& f, NodeId id);    // in O_k
bool focus_in_fov(const Focus& f, NodeId id);  // in the FOV set

// The picture's subtitle line: counts, K's kind, position and name, the range and the FOV.
std::string focus_subtitle(const CompiledMap& map, const Focus& f);

// Rings round O_k (gold) and the FOV set (blue), drawn before the node dots so the dots sit on them.
void draw_focus_rings(cairo_t* cr, const CompiledMap& map, const RenderGeometry& geo, const Focus& f);
// K's marker, over the node dots.
void draw_focus_node(cairo_t* cr, const CompiledMap& map, const RenderGeometry& geo, const Focus& f);
// "K=<id>" below-right of the marker (destination names sit above-right).
void draw_focus_label(cairo_t* cr, const CompiledMap& map, const RenderGeometry& geo, const Focus& f);

}  // namespace foresight::render
