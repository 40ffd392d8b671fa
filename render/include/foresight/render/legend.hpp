#pragma once
// The legend under the map: one swatch and label per thing the picture
// shows (only those it shows), flowed into rows inside a light box. The
// swatches are drawn with the layers' own glyphs (markers.hpp).
#include <optional>
#include <string>
#include <vector>

#include "foresight/render/cairo_fwd.hpp"
#include "foresight/render/color.hpp"
#include "foresight/render/focus_overlay.hpp"
#include "foresight/render/graph_facts.hpp"
#include "foresight/render/map_options.hpp"
#include "foresight/runtime/core/compiled_map.hpp"

namespace foresight::render {

enum class Swatch {
  kFree,
  kOccupied,
  kUnknown,
  kOutline,
  kRobotEdge,
  kHumanOnlyEdge,
  kImpassableEdge,
  kCorridor,
  kJunction,
  kRoom,
  kDestination,
  kVisibility,
  kRange,
  kVisibleRing,
  kFovCone,
  kFovRing,
  kFocusNode,
  kFaded,
  kGradient,
  kNoValue,
  kRobot,
  kPerson,
  kPersonPath,
  kGoal,
  kRoute,
  kRotateAt,
  kShapeBlockedEdge,
  kFootprint,
  kIsland,
  kLostAt,
  kSeenAgainAt,
};

struct LegendItem {
  Swatch swatch;
  std::string label;
  double x = 0.0, y = 0.0;                 // top-left of the swatch, set by flow_legend()
  std::optional<Rgb> tint = std::nullopt;  // kRobot: a team robot's colour (its path and marker)
};

struct LegendBox {
  double x = 0.0, y = 0.0, w = 0.0, h = 0.0;
  std::vector<LegendItem> items;
};

// The swatch's stable name ("robot_edge", ...): the viewer page draws the same glyphs by these names.
const char* swatch_name(Swatch s);
// What the legend says for a swatch, without the counts and values a picture
// appends (" (12)"): the picture's legend and the viewer page's share these words.
std::string swatch_wording(Swatch s, const CompiledMap& map);
// Every swatch, in the enum's order.
std::vector<Swatch> all_swatches();

// The items of a map picture: grid and edges always; the route's; the
// belief overlay's (its scale runs 0 .. value_max) or the node kinds and
// islands; the focus node's.
std::vector<LegendItem> map_legend_items(const CompiledMap& map, const RenderOptions& options, const Focus& focus,
                                         const NodeComponents& components, double value_max);

// Places box.items in rows within box.w (text measured on `measure`) and sets box.h.
void flow_legend(LegendBox& box, cairo_t* measure);

void draw_legend(cairo_t* cr, const LegendBox& box);

}  // namespace foresight::render
