#pragma once
// A robot route over the map (`foresight route -o`, `render --route`): the
// path dashed, and the robot's footprint at poses along it, so a reader can
// see where the body fits and where it turns.
#include <vector>

#include "foresight/render/cairo_fwd.hpp"
#include "foresight/render/geometry.hpp"
#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/core/edge_route.hpp"

namespace foresight::render {

struct RouteOverlay {
  std::vector<Waypoint> waypoints;  // at least 2
  double length_m = 0.0;
};

// The footprint (map.parameters.robot) every ~0.5 m and at both ends, a tick
// from each body's origin along its heading; then the path.
void draw_route(cairo_t* cr, const CompiledMap& map, const RenderGeometry& geo, const RouteOverlay& route);

}  // namespace foresight::render
