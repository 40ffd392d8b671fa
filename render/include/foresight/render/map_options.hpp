#pragma once
// What a map picture shows: the scale, the labels, the title and at most one
// of the overlays (a focus node or a belief overlay; a route with either).
#include <optional>
#include <string>

#include "foresight/render/belief_overlay.hpp"
#include "foresight/render/route_overlay.hpp"
#include "foresight/runtime/core/ids.hpp"

namespace foresight::render {

struct RenderOptions {
  double scale_px_per_m = 0.0;          // 0: automatic (longer side ~1600 px, at least 4 px per cell)
  NodeId focus;                         // invalid: no focus node
  bool labels = true;                   // node ids and destination names
  std::string title;                    // first words of the title line, e.g. the map's file name
  std::optional<BeliefOverlay> belief;  // not together with `focus`
  std::optional<RouteOverlay> route;    // footprint from map.parameters.robot
};

}  // namespace foresight::render
