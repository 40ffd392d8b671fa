#include "foresight/runtime/core/observation.hpp"

#include <cmath>
#include <cstdio>

#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/core/session_error.hpp"

namespace foresight {
namespace {

// A value as the message shows it: enough digits to tell 4.5 from 4.499999.
std::string shown(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", v);
  return buffer;
}

std::string shown(Point2 p) { return "(" + shown(p.x_m) + ", " + shown(p.y_m) + ")"; }

}  // namespace

void check_observation(const Observation& o, const CompiledMap& map, const std::string& session,
                       std::optional<double> previous_elapsed_s) {
  const auto fail = [&](const std::string& field, const std::string& problem) {
    throw SessionError(session, "observation." + field, problem);
  };
  const auto finite = [&](const char* field, double v) {
    if (!std::isfinite(v)) fail(field, shown(v) + " is not finite");
  };
  finite("pose.x_m", o.pose.x_m);
  finite("pose.y_m", o.pose.y_m);
  finite("pose.heading_rad", o.pose.heading_rad);
  finite("elapsed_s", o.elapsed_s);
  if (o.elapsed_s < 0.0) fail("elapsed_s", shown(o.elapsed_s) + " is negative");
  if (previous_elapsed_s && o.elapsed_s < *previous_elapsed_s - 1e-9) {
    fail("elapsed_s", shown(o.elapsed_s) + " is before the previous observation's " + shown(*previous_elapsed_s) +
                          " (time ran backwards)");
  }
  if (o.person) {
    finite("person.x_m", o.person->x_m);
    finite("person.y_m", o.person->y_m);
    const OccupancyGrid& g = map.grid;
    const CellCoord cell = g.cell_of(*o.person);
    if (!g.in_bounds(cell.x, cell.y)) {
      const std::string extent =
          g.rotated() ? shown(g.width_m()) + " x " + shown(g.height_m()) + " m from (" + shown(g.origin_x_m) + ", " +
                            shown(g.origin_y_m) + "), turned by " + shown(g.origin_yaw_rad) + " rad"
                      : "x " + shown(g.origin_x_m) + " to " + shown(g.origin_x_m + g.width_m()) + ", y " +
                            shown(g.origin_y_m) + " to " + shown(g.origin_y_m + g.height_m()) + " m";
      fail("person", shown(*o.person) + " is outside the map (" + extent + ")");
    }
  }
  if (o.observed_nodes) {
    const std::size_t n = map.node_count();
    for (std::size_t i = 0; i < o.observed_nodes->size(); ++i) {
      const NodeId k = (*o.observed_nodes)[i];
      if (!k.valid() || k.index() >= n) {
        fail("observed_nodes[" + std::to_string(i) + "]",
             "node " + std::to_string(k.value) + " is not on the map (" + std::to_string(n) + " nodes)");
      }
    }
  }
}

}  // namespace foresight
