#include "view_style.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "foresight/render/graph_facts.hpp"
#include "foresight/render/layer_style.hpp"
#include "foresight/render/legend.hpp"
#include "foresight/render/palette.hpp"

namespace foresight::render {
namespace {

using json = nlohmann::ordered_json;

std::string css(Rgb c) {
  const auto byte = [](double v) { return static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); };
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", byte(c.r), byte(c.g), byte(c.b));
  return buf;
}

std::string grey(std::uint8_t level) { return css({level / 255.0, level / 255.0, level / 255.0}); }

}  // namespace

json view_style_json(const CompiledMap& map) {
  json colors = {{"free", grey(kFreeGrey)},
                 {"occupied", grey(kOccupiedGrey)},
                 {"unknown", grey(kUnknownGrey)},
                 {"unknown_hatch", css(kColorUnknownHatch)},
                 {"outline", css(kColorOutline)},
                 {"corridor", css(kColorCorridor)},
                 {"junction", css(kColorJunction)},
                 {"room", css(kColorRoom)},
                 {"destination", css(kColorDestination)},
                 {"visibility_fill", css(kColorVisibilityFill)},
                 {"visibility_line", css(kColorVisibilityLine)},
                 {"visible_ring", css(kColorVisibleRing)},
                 {"fov", css(kColorFov)},
                 {"focus", css(kColorFocus)},
                 {"text", css(kColorText)},
                 {"id_text", css(kColorIdText)},
                 {"subtitle", css(kColorSubtitle)},
                 {"frame", css(kColorFrame)},
                 {"legend_fill", css(kColorLegendFill)},
                 {"white", css(kColorWhite)},
                 {"robot", css(kColorRobot)},
                 {"person", css(kColorPerson)},
                 {"goal", css(kColorGoal)},
                 {"route", css(kColorRoute)},
                 {"footprint", css(kColorFootprint)},
                 {"no_value", css(kColorNoValue)},
                 {"value_edge", css(kColorValueEdge)},
                 {"lost", css(kColorLost)},
                 {"seen_again", css(kColorSeenAgain)}};
  json scale = json::array();
  for (const Rgb& c : kScaleStops) scale.push_back(css(c));
  json islands = json::array();
  for (const Rgb& c : kIslandColors) islands.push_back(css(c));
  json moves = json::array();
  for (const Rgb& c : kMoveActionColors) moves.push_back(css(c));
  const json actions = {{"wait", css(kColorWaitAction)}, {"observe", css(kColorObserveAction)}, {"moves", moves}};
  json edges = json::array();
  for (const EdgeClass c : kEdgeClasses) {
    const EdgeStyle s = edge_style(c);
    edges.push_back({{"class", to_string(c)},
                     {"color", css(s.color)},
                     {"width", s.width},
                     {"dotted", s.dotted},
                     {"dash", s.dash},
                     {"gap", s.gap},
                     {"fades", s.fades}});
  }
  json layers = json::array();
  for (const MapLayer l : kMapLayers) layers.push_back(to_string(l));
  json wording = json::object();
  for (const Swatch s : all_swatches()) wording[swatch_name(s)] = swatch_wording(s, map);
  // The picture's own legend for this map (no overlay): the page shows the same items.
  json legend = json::array();
  const NodeComponents components = human_components(map);
  for (const LegendItem& it : map_legend_items(map, RenderOptions{}, Focus{}, components, 0.0))
    legend.push_back({{"swatch", swatch_name(it.swatch)}, {"label", it.label}});
  return {{"colors", colors},
          {"scale", scale},
          {"islands", islands},
          {"actions", actions},
          {"edges", edges},
          {"node_dot_radius", kNodeDotRadius},
          {"destination_radius", kDestinationRadius},
          {"layers", layers},
          {"wording", wording},
          {"legend", legend}};
}

}  // namespace foresight::render
