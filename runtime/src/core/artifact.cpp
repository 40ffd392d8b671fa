#include "foresight/runtime/core/artifact.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <unistd.h>

#include "core/binary_container.hpp"
#include "core/byte_stream.hpp"
#include "foresight/runtime/core/map_validation.hpp"
#include "foresight/runtime/core/resource_limits.hpp"

namespace foresight {
namespace {

using detail::ByteReader;
using detail::ByteWriter;
using detail::MalformedPayload;

using detail::section_tag;

const detail::ContainerKind kArtifactKind = {
    {'F', 'S', 'I', 'G', 'H', 'T', 'M', 'P'},
    kArtifactFormatVersion,
    kOldestReadableArtifactVersion,
    "not a foresight compiled map (bad magic); run `foresight compile` to make one",
    "format version ",
    "; recompile the map with `foresight compile`"};

void put_id_lists(ByteWriter& w, const std::vector<std::vector<NodeId>>& lists) {
  w.put<std::uint64_t>(lists.size());
  for (const auto& list : lists) {
    w.put<std::uint32_t>(static_cast<std::uint32_t>(list.size()));
    for (NodeId id : list) w.put<std::int32_t>(id.value);
  }
}

std::vector<std::vector<NodeId>> get_id_lists(ByteReader& r, std::size_t node_count) {
  std::vector<std::vector<NodeId>> lists(r.get_count(4));
  for (auto& list : lists) {
    list.resize(r.get_count32(4));  // checked before allocating: a node id is 4 bytes
    for (auto& id : list) {
      id = NodeId(r.get<std::int32_t>());
      if (id.value < 0 || id.index() >= node_count) throw MalformedPayload("node id out of range");
    }
  }
  return lists;
}

void put_rings(ByteWriter& w, const std::vector<std::vector<Point2>>& rings) {
  w.put<std::uint64_t>(rings.size());
  for (const auto& ring : rings) {
    w.put<std::uint32_t>(static_cast<std::uint32_t>(ring.size()));
    for (const auto& p : ring) {
      w.put<double>(p.x_m);
      w.put<double>(p.y_m);
    }
  }
}

std::vector<std::vector<Point2>> get_rings(ByteReader& r) {
  std::vector<std::vector<Point2>> rings(r.get_count(4));
  for (auto& ring : rings) {
    ring.resize(r.get_count32(16));  // a point is 16 bytes
    for (auto& p : ring) {
      p.x_m = r.get<double>();
      p.y_m = r.get<double>();
    }
  }
  return rings;
}

void put_parameters(ByteWriter& w, const AgentParameters& p) {
  w.put<double>(p.robot.radius_m);
  w.put<double>(p.robot.speed_mps);
  w.put<double>(p.robot.fov_deg);
  w.put<double>(p.robot.range_m);
  w.put<double>(p.robot.rotate_s);
  w.put<std::uint32_t>(static_cast<std::uint32_t>(p.robot.footprint.size()));
  for (const auto& pt : p.robot.footprint) {
    w.put<double>(pt.size() > 0 ? pt[0] : 0.0);
    w.put<double>(pt.size() > 1 ? pt[1] : 0.0);
  }
  w.put<double>(p.robot.footprint_inflation_m);
  w.put<double>(p.human.radius_m);
  w.put<double>(p.human.speed_min_mps);
  w.put<double>(p.human.speed_max_mps);
  w.put<double>(p.human.wait_min_s);
  w.put<double>(p.human.wait_max_s);
  w.put<std::int32_t>(p.human.visits);
  w.put<double>(p.sensor.false_negative_near);
  w.put<double>(p.sensor.false_negative_far);
  w.put<std::int32_t>(p.dynamic_obstacles.count_min);
  w.put<std::int32_t>(p.dynamic_obstacles.count_max);
  w.put<double>(p.dynamic_obstacles.speed_min_mps);
  w.put<double>(p.dynamic_obstacles.speed_max_mps);
  w.put<double>(p.dynamic_obstacles.radius_m);
  w.put<double>(p.graph.node_spacing_m);
  w.put<double>(p.graph.min_component_area_m2);
  w.put<double>(p.graph.simplify_tolerance_cells);
  w.put<double>(p.cleanup.speck_area_m2);
  w.put<double>(p.cleanup.min_region_area_m2);
  w.put<double>(p.cleanup.unknown_speck_area_m2);
  w.put<std::uint8_t>(p.cleanup.unknown_is_free ? 1 : 0);
}

AgentParameters get_parameters(ByteReader& r) {
  AgentParameters p;
  p.robot.radius_m = r.get<double>();
  p.robot.speed_mps = r.get<double>();
  p.robot.fov_deg = r.get<double>();
  p.robot.range_m = r.get<double>();
  p.robot.rotate_s = r.get<double>();
  p.robot.footprint.resize(r.get_count32(16));
  for (auto& pt : p.robot.footprint) {
    const double x = r.get<double>();
    const double y = r.get<double>();
    pt = {x, y};
  }
  p.robot.footprint_inflation_m = r.get<double>();
  p.human.radius_m = r.get<double>();
  p.human.speed_min_mps = r.get<double>();
  p.human.speed_max_mps = r.get<double>();
  p.human.wait_min_s = r.get<double>();
  p.human.wait_max_s = r.get<double>();
  p.human.visits = r.get<std::int32_t>();
  p.sensor.false_negative_near = r.get<double>();
  p.sensor.false_negative_far = r.get<double>();
  p.dynamic_obstacles.count_min = r.get<std::int32_t>();
  p.dynamic_obstacles.count_max = r.get<std::int32_t>();
  p.dynamic_obstacles.speed_min_mps = r.get<double>();
  p.dynamic_obstacles.speed_max_mps = r.get<double>();
  p.dynamic_obstacles.radius_m = r.get<double>();
  p.graph.node_spacing_m = r.get<double>();
  p.graph.min_component_area_m2 = r.get<double>();
  p.graph.simplify_tolerance_cells = r.get<double>();
  p.cleanup.speck_area_m2 = r.get<double>();
  p.cleanup.min_region_area_m2 = r.get<double>();
  p.cleanup.unknown_speck_area_m2 = r.get<double>();
  const auto unknown = r.get<std::uint8_t>();
  if (unknown > 1) throw MalformedPayload("bad cleanup flag");
  p.cleanup.unknown_is_free = unknown == 1;
  return p;
}

std::map<std::uint32_t, std::string> encode_sections(const CompiledMap& m) {
  std::map<std::uint32_t, std::string> sections;
  auto section = [&](const char(&name)[5], auto&& fill) {
    ByteWriter w;
    fill(w);
    sections[section_tag(name)] = std::move(w.bytes());
  };
  section("MANI", [&](ByteWriter& w) {
    w.put<std::uint64_t>(m.source_hash);
    w.put<std::uint64_t>(m.manifest.size());
    for (const auto& [k, v] : m.manifest) {
      w.put_string(k);
      w.put_string(v);
    }
  });
  section("PARM", [&](ByteWriter& w) { put_parameters(w, m.parameters); });
  section("GRID", [&](ByteWriter& w) {
    w.put<std::int32_t>(m.grid.width_cells);
    w.put<std::int32_t>(m.grid.height_cells);
    w.put<double>(m.grid.resolution_m);
    w.put<double>(m.grid.origin_x_m);
    w.put<double>(m.grid.origin_y_m);
    w.put<double>(m.grid.origin_yaw_rad);
    std::vector<std::uint8_t> cells(m.grid.cells.size());
    for (std::size_t i = 0; i < cells.size(); ++i) cells[i] = static_cast<std::uint8_t>(m.grid.cells[i]);
    w.put_runs(cells);
  });
  section("NODE", [&](ByteWriter& w) {
    w.put<std::uint64_t>(m.nodes.size());
    for (const auto& n : m.nodes) {
      w.put<double>(n.position.x_m);
      w.put<double>(n.position.y_m);
      w.put<std::uint8_t>(static_cast<std::uint8_t>(n.kind));
      w.put<double>(n.clearance_m);
      w.put_string(n.name);
    }
  });
  section("EDGE", [&](ByteWriter& w) {
    w.put<std::uint64_t>(m.edges.size());
    for (const auto& e : m.edges) {
      w.put<std::int32_t>(e.u.value);
      w.put<std::int32_t>(e.v.value);
      w.put<double>(e.length_m);
      w.put<double>(e.clearance_m);
      w.put<std::uint8_t>(static_cast<std::uint8_t>((e.robot_passable ? 1 : 0) | (e.human_passable ? 2 : 0)));
    }
  });
  section("EPTH", [&](ByteWriter& w) {
    std::vector<std::vector<Point2>> paths;
    paths.reserve(m.edges.size());
    for (const auto& e : m.edges) paths.push_back(e.path);
    put_rings(w, paths);
  });
  section("ROUT", [&](ByteWriter& w) {
    w.put<std::uint64_t>(m.edge_routes.size());
    for (const auto& route : m.edge_routes) {
      w.put<std::uint8_t>(route.footprint_blocked ? 1 : 0);
      w.put<double>(route.length_m);
      w.put<std::uint64_t>(route.waypoints.size());
      for (const auto& p : route.waypoints) {
        w.put<double>(p.x_m);
        w.put<double>(p.y_m);
        w.put<double>(p.yaw_rad);
      }
    }
  });
  section("DEST", [&](ByteWriter& w) {
    w.put<std::uint64_t>(m.destinations.size());
    for (const auto& d : m.destinations) {
      w.put_string(d.name);
      w.put<std::int32_t>(d.node.value);
    }
  });
  section("C2ND", [&](ByteWriter& w) {
    if (!m.cell_to_node.empty() || m.cell_to_node_runs.empty()) {
      w.put_runs(m.cell_to_node);
      return;
    }
    // A loaded map's runs, in put_runs' layout (they are its runs: maximal, in cell order).
    const CellNodeRuns& runs = m.cell_to_node_runs;
    w.put<std::uint64_t>(runs.size());
    w.put<std::uint64_t>(runs.run_count());
    for (std::size_t r = 0; r < runs.run_count(); ++r) {
      w.put<std::int32_t>(runs.value(r));
      w.put<std::uint32_t>(static_cast<std::uint32_t>(runs.length(r)));
    }
  });
  section("COMP", [&](ByteWriter& w) {
    w.put<std::int32_t>(m.component_count);
    w.put_array(m.node_component);
  });
  section("VISN", [&](ByteWriter& w) { put_id_lists(w, m.visible_nodes); });
  section("VPOL", [&](ByteWriter& w) { put_rings(w, m.visibility_polygons); });
  section("FOVN", [&](ByteWriter& w) { put_id_lists(w, m.fov_nodes); });
  section("RDST", [&](ByteWriter& w) { w.put_array(m.robot_distance_m); });
  section("HDST", [&](ByteWriter& w) { w.put_array(m.human_distance_m); });
  section("RING", [&](ByteWriter& w) { put_rings(w, m.free_space_rings); });
  section("PMOD", [&](ByteWriter& w) {
    const auto& pm = m.person;
    w.put<std::uint64_t>(pm.transition.size());
    for (const auto& row : pm.transition) {
      for (double p : row) w.put<double>(p);
    }
    w.put<std::uint64_t>(pm.paths.size());
    for (const auto& path : pm.paths) {
      w.put<std::int32_t>(path.from);
      w.put<std::int32_t>(path.to);
      w.put<double>(path.weight);
      put_rings(w, {path.points});
      put_id_lists(w, {path.nodes});
    }
  });
  return sections;
}

void check(bool ok, const char* what) {
  if (!ok) throw MalformedPayload(what);
}

// `version`: the file's, from kOldestReadableArtifactVersion on; the one
// place where an older payload is upgraded.
CompiledMap decode_sections(const std::map<std::uint32_t, detail::SectionView>& sections, std::uint32_t version) {
  auto reader = [&](const char(&name)[5]) {
    auto it = sections.find(section_tag(name));
    if (it == sections.end()) throw MalformedPayload(std::string("missing section ") + name);
    return ByteReader(it->second.first, it->second.second);
  };
  CompiledMap m;
  {
    auto r = reader("MANI");
    m.source_hash = r.get<std::uint64_t>();
    m.manifest.resize(r.get_count(8));
    for (auto& [k, v] : m.manifest) {
      k = r.get_string();
      v = r.get_string();
    }
  }
  {
    auto r = reader("PARM");
    m.parameters = get_parameters(r);
  }
  {
    auto r = reader("GRID");
    m.grid.width_cells = r.get<std::int32_t>();
    m.grid.height_cells = r.get<std::int32_t>();
    m.grid.resolution_m = r.get<double>();
    m.grid.origin_x_m = r.get<double>();
    m.grid.origin_y_m = r.get<double>();
    // Version 4 had no yaw: its grids are axis-aligned.
    m.grid.origin_yaw_rad = version >= 5 ? r.get<double>() : 0.0;
    check(std::isfinite(m.grid.origin_yaw_rad), "bad grid yaw");
    check(m.grid.width_cells >= 0 && m.grid.height_cells >= 0 && m.grid.resolution_m > 0, "bad grid header");
    const auto cell_count = static_cast<std::int64_t>(m.grid.width_cells) * m.grid.height_cells;
    check(cell_count <= ResourceLimits{}.max_grid_cells, "grid larger than the cell limit");
    m.grid.cells.reserve(static_cast<std::size_t>(cell_count));
    r.get_runs<std::uint8_t>(static_cast<std::size_t>(cell_count), [&](std::uint8_t state, std::uint32_t length) {
      check(state <= 2, "bad cell state");
      m.grid.cells.insert(m.grid.cells.end(), length, static_cast<CellState>(state));
    });
  }
  {
    auto r = reader("NODE");
    m.nodes.resize(r.get_count(29));
    for (auto& n : m.nodes) {
      n.position.x_m = r.get<double>();
      n.position.y_m = r.get<double>();
      const auto kind = r.get<std::uint8_t>();
      check(kind <= 3, "bad node kind");
      n.kind = static_cast<NodeKind>(kind);
      n.clearance_m = r.get<double>();
      n.name = r.get_string();
    }
  }
  const std::size_t n_nodes = m.nodes.size();
  auto valid_node = [&](std::int32_t id) { return id >= 0 && static_cast<std::size_t>(id) < n_nodes; };
  {
    auto r = reader("EDGE");
    m.edges.resize(r.get_count(25));
    for (auto& e : m.edges) {
      e.u = NodeId(r.get<std::int32_t>());
      e.v = NodeId(r.get<std::int32_t>());
      check(valid_node(e.u.value) && valid_node(e.v.value), "edge node out of range");
      e.length_m = r.get<double>();
      e.clearance_m = r.get<double>();
      const auto flags = r.get<std::uint8_t>();
      e.robot_passable = flags & 1;
      e.human_passable = flags & 2;
    }
  }
  {
    auto r = reader("EPTH");
    auto paths = get_rings(r);
    check(paths.size() == m.edges.size(), "edge path count mismatch");
    for (std::size_t i = 0; i < paths.size(); ++i) {
      GraphEdge& e = m.edges[i];
      e.path = std::move(paths[i]);
    }
  }
  {
    auto r = reader("ROUT");
    m.edge_routes.resize(r.get_count(17));
    check(m.edge_routes.empty() || m.edge_routes.size() == m.edges.size(), "edge route count mismatch");
    for (std::size_t i = 0; i < m.edge_routes.size(); ++i) {
      EdgeRoute& route = m.edge_routes[i];
      const auto flags = r.get<std::uint8_t>();
      check(flags <= 1, "bad edge route flags");
      route.footprint_blocked = flags & 1;
      route.length_m = r.get<double>();
      route.waypoints.resize(r.get_count(24));
      for (auto& p : route.waypoints) {
        p.x_m = r.get<double>();
        p.y_m = r.get<double>();
        p.yaw_rad = r.get<double>();
      }
    }
  }
  {
    auto r = reader("DEST");
    m.destinations.resize(r.get_count(8));
    for (auto& d : m.destinations) {
      d.name = r.get_string();
      d.node = NodeId(r.get<std::int32_t>());
    }
  }
  {
    auto r = reader("C2ND");
    r.get_runs<std::int32_t>(m.grid.cells.size(), [&](std::int32_t node, std::uint32_t length) {
      m.cell_to_node_runs.append_run(node, length);
    });
  }
  {
    auto r = reader("COMP");
    m.component_count = r.get<std::int32_t>();
    m.node_component = r.get_array<std::int32_t>();
    check(m.node_component.size() == n_nodes, "component table size mismatch");
  }
  {
    auto r = reader("VISN");
    m.visible_nodes = get_id_lists(r, n_nodes);
    check(m.visible_nodes.size() == n_nodes, "visibility table size mismatch");
  }
  {
    auto r = reader("VPOL");
    m.visibility_polygons = get_rings(r);
    check(m.visibility_polygons.size() == n_nodes, "visibility polygon count mismatch");
  }
  {
    auto r = reader("FOVN");
    m.fov_nodes = get_id_lists(r, n_nodes);
    check(m.fov_nodes.size() == 2 * m.edges.size(), "FOV table size mismatch");
  }
  {
    auto r = reader("RDST");
    m.robot_distance_m = r.get_array<float>();
    auto h = reader("HDST");
    m.human_distance_m = h.get_array<float>();
    // Both tables, or neither (then rows are computed on demand: distance_rows.hpp).
    const bool dense = m.robot_distance_m.size() == n_nodes * n_nodes && m.human_distance_m.size() == n_nodes * n_nodes;
    check(dense || (m.robot_distance_m.empty() && m.human_distance_m.empty()), "distance table size mismatch");
  }
  {
    auto r = reader("RING");
    m.free_space_rings = get_rings(r);
  }
  {
    auto r = reader("PMOD");
    const std::size_t d = r.get_count(8);
    check(d == m.destinations.size() || d == 0, "transition matrix size mismatch");
    m.person.transition.assign(d, std::vector<double>(d));
    for (auto& row : m.person.transition) {
      for (double& p : row) p = r.get<double>();
    }
    m.person.paths.resize(r.get_count(16));
    for (auto& path : m.person.paths) {
      path.from = r.get<std::int32_t>();
      path.to = r.get<std::int32_t>();
      path.weight = r.get<double>();
      auto points = get_rings(r);
      auto nodes = get_id_lists(r, n_nodes);
      check(points.size() == 1 && nodes.size() == 1, "malformed path");
      path.points = std::move(points[0]);
      path.nodes = std::move(nodes[0]);
    }
    m.person.human = m.parameters.human;
  }
  m.rebuild_adjacency();
  return m;
}

}  // namespace

void write_file_atomically(const std::string& path, const std::string& bytes) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const fs::path temp = dir / ("." + target.filename().string() + ".tmp." + std::to_string(::getpid()));
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) throw ArtifactError(ArtifactErrorCode::kCannotWrite, path + ": cannot create file in " + dir.string());
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.flush();
    if (!out) {
      out.close();
      std::error_code ec;
      fs::remove(temp, ec);
      throw ArtifactError(ArtifactErrorCode::kCannotWrite, path + ": write failed (disk full?)");
    }
  }
  std::error_code ec;
  fs::rename(temp, target, ec);
  if (ec) {
    fs::remove(temp, ec);
    throw ArtifactError(ArtifactErrorCode::kCannotWrite, path + ": cannot rename temporary file: " + ec.message());
  }
}

void save_artifact(const CompiledMap& map, const std::string& path) {
  if (!detail::host_is_little_endian()) {
    throw ArtifactError(ArtifactErrorCode::kCannotWrite, "big-endian hosts are not supported");
  }
  write_file_atomically(path, detail::wrap_container(kArtifactKind, detail::join_sections(encode_sections(map))));
}

std::uint32_t artifact_checksum(const CompiledMap& map) {
  return detail::container_checksum(detail::wrap_container(kArtifactKind, detail::join_sections(encode_sections(map))));
}

CompiledMap load_artifact(const std::string& path, const ResourceLimits& limits) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ArtifactError(ArtifactErrorCode::kCannotOpen, path + ": cannot open compiled map");
  std::error_code size_error;
  const auto size = std::filesystem::file_size(path, size_error);
  const std::int64_t limit = limits.max_artifact_bytes;
  if (!size_error && size > static_cast<std::uintmax_t>(limit)) {
    throw ArtifactError(ArtifactErrorCode::kTooLarge, path + ": " + std::to_string(size >> 20) +
                                                          " MiB, more than the limit of " +
                                                          std::to_string(limit >> 20) + " MiB for a compiled map");
  }
  std::string file;
  if (!size_error) {  // one read of the known size (a character iterator costs more than the decoding)
    file.resize(static_cast<std::size_t>(size));
    in.read(file.data(), static_cast<std::streamsize>(size));
    file.resize(static_cast<std::size_t>(in.gcount()));
  } else {
    file.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const detail::OpenedContainer c = detail::open_container(kArtifactKind, file, path);
  switch (c.status) {
    case detail::ContainerStatus::kOk:
      break;
    case detail::ContainerStatus::kBadMagic:
      throw ArtifactError(ArtifactErrorCode::kNotAnArtifact, c.message);
    case detail::ContainerStatus::kWrongVersion:
      throw ArtifactError(ArtifactErrorCode::kWrongVersion, c.message);
    case detail::ContainerStatus::kTruncated:
      throw ArtifactError(ArtifactErrorCode::kTruncated, c.message);
    case detail::ContainerStatus::kChecksumMismatch:
      throw ArtifactError(ArtifactErrorCode::kChecksumMismatch, c.message);
  }
  try {
    const auto sections = detail::split_sections(c.payload, c.payload_size);
    // The memory budget, before the per-cell tables are decoded: the grid's
    // header says how many cells they hold.
    const auto grid = sections.find(section_tag("GRID"));
    if (grid != sections.end()) {
      ByteReader r(grid->second.first, grid->second.second);
      const auto w = static_cast<std::int64_t>(r.get<std::int32_t>());
      const auto h = static_cast<std::int64_t>(r.get<std::int32_t>());
      // A header beyond the cell limit is refused when the grid is decoded; here it counts as no cells
      // (5 * w * h of two int32 overflows: found by fuzzing).
      const bool plausible = w >= 0 && h >= 0 && w * h <= limits.max_grid_cells;
      const std::int64_t need =
          load_memory_estimate_bytes(static_cast<std::int64_t>(file.size()), plausible ? w * h : 0);
      if (need > limits.max_load_memory_bytes) {
        throw ArtifactError(ArtifactErrorCode::kTooLarge, path + ": loading needs about " + std::to_string(need >> 20) +
                                                              " MiB (" + std::to_string(w) + " x " + std::to_string(h) +
                                                              " cells), more than the memory budget of " +
                                                              std::to_string(limits.max_load_memory_bytes >> 20) +
                                                              " MiB");
      }
    }
    CompiledMap map = decode_sections(sections, c.version);
    map.format_version = c.version;
    validate(map);  // the same rules as for a map built by hand
    return map;
  } catch (const MalformedPayload& e) {
    throw ArtifactError(ArtifactErrorCode::kMalformed, path + ": malformed payload: " + e.what());
  } catch (const MapInvariantError& e) {
    throw ArtifactError(ArtifactErrorCode::kMalformed, path + ": malformed payload: " + e.rule());
  }
}

}  // namespace foresight
