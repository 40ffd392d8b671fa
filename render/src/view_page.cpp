#include "foresight/render/view_page.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string_view>
#include <utility>
#include <vector>

#include "foresight/render/graph_facts.hpp"
#include "foresight/render/layer_style.hpp"
#include "foresight/render/markup.hpp"
#include "foresight/render/packed_arrays.hpp"
#include "foresight/runtime/core/edge_path.hpp"
#include "view_style.hpp"
#include "web_assets.hpp"

namespace foresight::render {
namespace {

using json = nlohmann::ordered_json;

constexpr int kPageFormatVersion = 1;

// Node ids of lists (visibility, FOV sets, moves) in 2 bytes when every id fits.
struct IdLists {
  std::vector<std::uint32_t> offsets{0};
  std::vector<std::uint32_t> ids;
};

json pack_ids(const IdLists& lists, std::size_t node_count) {
  json j = {{"offsets", pack_u32(lists.offsets)}};
  if (node_count <= 0xffff) {
    j["width"] = 2;
    j["ids"] = pack_u16(std::vector<std::uint16_t>(lists.ids.begin(), lists.ids.end()));
  } else {
    j["width"] = 4;
    j["ids"] = pack_u32(lists.ids);
  }
  return j;
}

template <class Lists>
json id_lists_json(const Lists& lists, std::size_t node_count) {
  IdLists packed;
  for (const auto& list : lists) {
    for (const NodeId id : list) packed.ids.push_back(static_cast<std::uint32_t>(id.value));
    packed.offsets.push_back(static_cast<std::uint32_t>(packed.ids.size()));
  }
  return pack_ids(packed, node_count);
}

json rings_json(const std::vector<std::vector<Point2>>& rings) {
  std::vector<std::uint32_t> offsets{0};
  std::vector<float> xy;
  for (const std::vector<Point2>& ring : rings) {
    for (const Point2& p : ring) {
      xy.push_back(static_cast<float>(p.x_m));
      xy.push_back(static_cast<float>(p.y_m));
    }
    offsets.push_back(static_cast<std::uint32_t>(xy.size() / 2));
  }
  return {{"offsets", pack_u32(offsets)}, {"xy", pack_f32(xy)}};
}

// Polygons in 16-bit steps of `quantum` metres from the grid's origin: the
// visibility polygons are the largest part of a big map's page, and a
// millimetre-scale step is far below a pixel at any zoom the page allows.
json quantized_rings_json(const std::vector<std::vector<Point2>>& rings, const OccupancyGrid& grid) {
  const double extent = std::max({grid.width_m(), grid.height_m(), 1e-3});
  double lo_x = grid.origin_x_m, lo_y = grid.origin_y_m;
  for (const std::vector<Point2>& ring : rings) {
    for (const Point2& p : ring) {
      lo_x = std::min(lo_x, p.x_m);
      lo_y = std::min(lo_y, p.y_m);
    }
  }
  double span = extent + std::max(grid.origin_x_m - lo_x, grid.origin_y_m - lo_y);
  for (const std::vector<Point2>& ring : rings) {
    for (const Point2& p : ring) span = std::max({span, p.x_m - lo_x, p.y_m - lo_y});
  }
  const double quantum = std::max(span / 65535.0, 1e-6);
  std::vector<std::uint32_t> offsets{0};
  std::vector<std::uint16_t> xy;
  const auto q = [&](double v, double lo) {
    return static_cast<std::uint16_t>(std::clamp(std::lround((v - lo) / quantum), 0L, 65535L));
  };
  for (const std::vector<Point2>& ring : rings) {
    for (const Point2& p : ring) {
      xy.push_back(q(p.x_m, lo_x));
      xy.push_back(q(p.y_m, lo_y));
    }
    offsets.push_back(static_cast<std::uint32_t>(xy.size() / 2));
  }
  return {{"offsets", pack_u32(offsets)},
          {"origin_x_m", lo_x},
          {"origin_y_m", lo_y},
          {"quantum_m", quantum},
          {"xy_u16", pack_u16(xy)}};
}

json map_json(const CompiledMap& map, const std::string& name) {
  const OccupancyGrid& g = map.grid;
  const GridRuns runs = grid_runs(g);
  json j = {{"name", name},
            {"resolution_m", g.resolution_m},
            {"origin_x_m", g.origin_x_m},
            {"origin_y_m", g.origin_y_m},
            {"width_cells", g.width_cells},
            {"height_cells", g.height_cells},
            {"grid", {{"values", pack_u8(runs.values)}, {"lengths", pack_u16(runs.lengths)}}},
            {"outline", rings_json(map.free_space_rings)},
            {"robot",
             {{"fov_deg", map.parameters.robot.fov_deg},
              {"range_m", map.parameters.robot.range_m},
              {"radius_m", map.parameters.robot.radius_m}}}};
  // nav2's origin yaw: the page turns the grid image about the origin corner
  // (everything else is in world coordinates already). Absent for yaw 0.
  if (g.rotated()) j["origin_yaw_rad"] = g.origin_yaw_rad;
  return j;
}

json nodes_json(const CompiledMap& map) {
  std::vector<float> xy;
  std::vector<std::uint8_t> kind;
  json names = json::array();
  for (std::size_t i = 0; i < map.nodes.size(); ++i) {
    const GraphNode& n = map.nodes[i];
    xy.push_back(static_cast<float>(n.position.x_m));
    xy.push_back(static_cast<float>(n.position.y_m));
    kind.push_back(static_cast<std::uint8_t>(n.kind));
    if (n.kind == NodeKind::kDestination || !n.name.empty())
      names.push_back({{"node", i}, {"name", n.name.empty() ? std::string("destination") : n.name}});
  }
  json j = {{"count", map.nodes.size()}, {"xy", pack_f32(xy)}, {"kind", pack_u8(kind)}, {"names", names}};
  const NodeComponents components = human_components(map);
  if (components.count > 1) {
    std::vector<std::uint32_t> rank(components.rank.begin(), components.rank.end());
    j["island_rank"] = pack_u32(rank);
  }
  return j;
}

json edges_json(const CompiledMap& map) {
  std::vector<std::uint32_t> u, v, path_offsets{0};
  std::vector<std::uint8_t> cls;
  std::vector<double> length;
  std::vector<float> xy;
  for (std::size_t i = 0; i < map.edges.size(); ++i) {
    const GraphEdge& e = map.edges[i];
    u.push_back(static_cast<std::uint32_t>(e.u.value));
    v.push_back(static_cast<std::uint32_t>(e.v.value));
    cls.push_back(static_cast<std::uint8_t>(edge_class(map, i)));
    length.push_back(e.length_m);
    for (const Point2& p : edge_polyline(map, EdgeId(static_cast<std::int32_t>(i)), e.u)) {
      xy.push_back(static_cast<float>(p.x_m));
      xy.push_back(static_cast<float>(p.y_m));
    }
    path_offsets.push_back(static_cast<std::uint32_t>(xy.size() / 2));
  }
  std::vector<std::uint8_t> robot;
  for (const GraphEdge& e : map.edges) robot.push_back(e.robot_passable ? 1 : 0);
  return {{"count", map.edges.size()},
          {"u", pack_u32(u)},
          {"v", pack_u32(v)},
          {"class", pack_u8(cls)},
          {"robot_passable", pack_u8(robot)},
          {"length_m", pack_f64(length)},
          {"path_offsets", pack_u32(path_offsets)},
          {"path_xy", pack_f32(xy)}};
}

json episode_json(const ViewEpisode& e, std::size_t node_count) {
  static const char* const kModes[] = {"searching", "following", "refinding"};
  static const char* const kActions[] = {"move", "observe", "wait"};
  const auto code = [](const std::string& s, const char* const* names, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i)
      if (s == names[i]) return static_cast<std::uint8_t>(i);
    return static_cast<std::uint8_t>(255);
  };
  std::vector<float> t, robot, person;
  std::vector<std::uint8_t> flags, mode, action;
  std::vector<std::int32_t> robot_node, goal, belief;
  for (const ViewStep& s : e.steps) {
    t.push_back(static_cast<float>(s.time_s));
    robot.push_back(static_cast<float>(s.robot.x_m));
    robot.push_back(static_cast<float>(s.robot.y_m));
    robot.push_back(static_cast<float>(s.robot.heading_rad));
    person.push_back(static_cast<float>(s.person.x_m));
    person.push_back(static_cast<float>(s.person.y_m));
    flags.push_back(static_cast<std::uint8_t>((s.person_visible ? 1 : 0) | (s.rotating ? 2 : 0)));
    mode.push_back(code(s.mode, kModes, 3));
    action.push_back(code(s.action, kActions, 3));
    robot_node.push_back(s.robot_node.value);
    goal.push_back(s.goal.value);
    belief.push_back(s.belief);
  }
  std::vector<std::int32_t> belief_steps;
  std::vector<float> weights;
  weights.reserve(e.beliefs.size() * node_count);
  for (const ViewBelief& b : e.beliefs) {
    belief_steps.push_back(static_cast<std::int32_t>(b.step));
    weights.insert(weights.end(), b.node_weight.begin(), b.node_weight.end());
  }
  std::vector<float> particles;
  for (const Point2& p : e.particles) {
    particles.push_back(static_cast<float>(p.x_m));
    particles.push_back(static_cast<float>(p.y_m));
  }
  json events = json::array();
  for (const ViewEvent& ev : e.events) {
    events.push_back({{"step", ev.step},
                      {"kind", to_string(ev.kind)},
                      {"x", ev.at.x_m},
                      {"y", ev.at.y_m},
                      {"label", ev.label},
                      {"target", ev.target.value}});
  }
  return {{"kind", to_string(e.kind)},
          {"title", e.title},
          {"belief_label", e.belief_label},
          {"goal_label", e.goal_label},
          {"start", e.start},
          {"count", e.steps.size()},
          {"modes", kModes},
          {"actions", kActions},
          {"t", pack_f32(t)},
          {"robot", pack_f32(robot)},
          {"person", pack_f32(person)},
          {"flags", pack_u8(flags)},
          {"mode", pack_u8(mode)},
          {"action", pack_u8(action)},
          {"robot_node", pack_i32(robot_node)},
          {"goal", pack_i32(goal)},
          {"belief", pack_i32(belief)},
          {"beliefs", {{"count", e.beliefs.size()}, {"steps", pack_i32(belief_steps)}, {"weights", pack_f32(weights)}}},
          {"particles", {{"step", e.particles_step}, {"xy", pack_f32(particles)}}},
          {"events", events}};
}

json policy_json(const ViewPolicy& p, std::size_t node_count) {
  if (p.moves.size() != node_count)
    throw std::invalid_argument("policy: " + std::to_string(p.moves.size()) + " move lists for a map of " +
                                std::to_string(node_count) + " nodes");
  json tables = json::array();
  for (const ViewPolicyTable& t : p.tables) {
    if (t.learned.size() != node_count * node_count || t.rule.size() != node_count * node_count)
      throw std::invalid_argument("policy: table '" + t.start + "' does not have N * N states");
    tables.push_back({{"start", t.start}, {"learned", pack_u8(t.learned)}, {"rule", pack_u8(t.rule)}});
  }
  return {{"name", p.name}, {"variant", p.variant}, {"moves", id_lists_json(p.moves, node_count)}, {"tables", tables}};
}

// JSON inside <script>: '<' only occurs inside strings, where \u003c reads the same.
std::string script_safe(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    if (c == '<') {
      out += "\\u003c";
    } else {
      out += c;
    }
  }
  return out;
}

// The template with each marker replaced, in the order they appear (so no
// inserted text is searched for the next marker).
std::string fill_template(std::string_view page, const std::vector<std::pair<std::string_view, std::string>>& fills) {
  std::string out;
  std::size_t from = 0;
  for (const auto& [marker, value] : fills) {
    const std::size_t at = page.find(marker, from);
    if (at == std::string_view::npos) throw std::logic_error("render/web/viewer.html lacks " + std::string(marker));
    out.append(page.substr(from, at - from));
    out += value;
    from = at + marker.size();
  }
  out.append(page.substr(from));
  return out;
}

std::string asset(const char* name) {
  const std::string_view bytes = web_asset(name);
  if (bytes.empty()) throw std::logic_error(std::string("render/web/") + name + " was not inlined");
  // Inlined into <script> and <style> elements, which end at the first "</".
  if (std::string(name) != "viewer.html" && bytes.find("</") != std::string_view::npos)
    throw std::logic_error(std::string("render/web/") + name + " contains \"</\"");
  return std::string(bytes);
}

}  // namespace

std::string view_page_html(const CompiledMap& map, const ViewPageOptions& options) {
  const std::size_t n = map.node_count();
  if (options.episode) check_view_episode(*options.episode, n);
  json data = {{"format", "foresight-view"}, {"version", kPageFormatVersion}};
  data["map"] = map_json(map, options.map_name);
  data["nodes"] = nodes_json(map);
  data["edges"] = edges_json(map);
  data["visibility"] = id_lists_json(map.visible_nodes, n);
  data["fov"] = id_lists_json(map.fov_nodes, n);
  data["polygons"] = quantized_rings_json(map.visibility_polygons, map.grid);
  data["style"] = view_style_json(map);
  data["episode"] = options.episode ? episode_json(*options.episode, n) : json(nullptr);
  data["policy"] = options.policy ? policy_json(*options.policy, n) : json(nullptr);

  return fill_template(asset("viewer.html"),
                       {{"@FORESIGHT_TITLE@", xml_escape(options.map_name + " \u00b7 foresight view")},
                        {"@FORESIGHT_STYLE@", asset("viewer.css")},
                        {"@FORESIGHT_DATA@", script_safe(data.dump())},
                        {"@FORESIGHT_SCRIPT@", asset("viewer.js")}});
}

}  // namespace foresight::render
