#pragma once
// The JSON form of a route (`foresight route --json`), read back by
// `foresight render --route FILE.json`.
#include <nlohmann/json.hpp>
#include <string>

#include "foresight/planning/routes/route_query.hpp"
#include "foresight/render/map_render.hpp"

namespace foresight::cli {

// {"waypoints": [[x, y, yaw], ...], "length_m": L, ...} (docs/routes.md).
nlohmann::ordered_json route_json(const CompiledMap& map, const RouteQuery& query, const RouteQueryResult& result);

// Reads the waypoints and length of a route JSON file; throws InputError
// naming the file and the field.
RouteOverlay read_route_json(const std::string& path);

}  // namespace foresight::cli
