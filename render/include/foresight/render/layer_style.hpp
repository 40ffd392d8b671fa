#pragma once
// How the map layers look, in one place for the picture (Cairo, the layers
// in this folder) and the viewer page (its canvas, web/viewer.js, which gets
// these values from view_style.hpp): the layers in drawing order, each
// edge class's colour, width and dashes, and the node glyphs' sizes. Widths
// and lengths are in picture pixels at mark() == 1 (RenderGeometry::mark()).
#include <cstddef>
#include <cstdint>

#include "foresight/render/color.hpp"
#include "foresight/runtime/core/compiled_map.hpp"

namespace foresight::render {

// The map's layers, bottom to top (map_render.cpp draws them in this order).
enum class MapLayer : std::uint8_t {
  kGrid,
  kVisibility,  // a focus node's visibility polygon
  kOutline,     // the free-space outline
  kEdges,
  kRoute,
  kValues,  // node values: a belief, l_k, particles
  kNodes,
  kLabels,
};
constexpr MapLayer kMapLayers[] = {MapLayer::kGrid,  MapLayer::kVisibility, MapLayer::kOutline, MapLayer::kEdges,
                                   MapLayer::kRoute, MapLayer::kValues,     MapLayer::kNodes,   MapLayer::kLabels};
const char* to_string(MapLayer layer);  // "grid", "visibility", ...

// Edges by what may pass them; drawn in this order (impassable underneath).
enum class EdgeClass : std::uint8_t {
  kImpassable = 0,    // too narrow for both
  kRobot = 1,         // robot-passable (and human)
  kHumanOnly = 2,     // too narrow for the robot
  kShapeBlocked = 3,  // robot-impassable because of the footprint's shape (a human-only or impassable edge)
};
constexpr EdgeClass kEdgeClasses[] = {EdgeClass::kImpassable, EdgeClass::kRobot, EdgeClass::kHumanOnly,
                                      EdgeClass::kShapeBlocked};
const char* to_string(EdgeClass c);  // "impassable", "robot", "human_only", "shape_blocked"
EdgeClass edge_class(const CompiledMap& map, std::size_t edge);

struct EdgeStyle {
  Rgb color;
  double width = 1.0;
  bool dotted = false;  // round dots `gap` apart
  double dash = 0.0;    // dashes of this length `gap` apart (0: solid unless dotted)
  double gap = 0.0;
  bool fades = false;  // takes the layer's alpha (faded under an overlay); human-only and shape-blocked never fade
};
EdgeStyle edge_style(EdgeClass c);

// Node glyphs (markers.hpp): a dot of this radius, a destination's diamond.
constexpr double kNodeDotRadius = 3.4;
constexpr double kDestinationRadius = 7.5;

}  // namespace foresight::render
