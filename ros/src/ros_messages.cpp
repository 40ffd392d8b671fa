#include "ros_messages.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace foresight::ros_node {

namespace {

std_msgs::ColorRGBA rgba(float r, float g, float b, float a = 1.0F) {
  std_msgs::ColorRGBA c;
  c.r = r;
  c.g = g;
  c.b = b;
  c.a = a;
  return c;
}

geometry_msgs::Point point(Point2 p, double z_m = 0.0) {
  geometry_msgs::Point q;
  q.x = p.x_m;
  q.y = p.y_m;
  q.z = z_m;
  return q;
}

visualization_msgs::Marker marker(const std_msgs::Header& header, const std::string& ns, int type, double scale_m) {
  visualization_msgs::Marker m;
  m.header = header;
  m.ns = ns;
  m.id = 0;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.scale.x = m.scale.y = m.scale.z = scale_m;
  m.color = rgba(1.0F, 1.0F, 1.0F);
  return m;
}

// Blue (unlikely) through green to red (the most likely node).
std_msgs::ColorRGBA heat(double share) {
  const auto s = static_cast<float>(std::clamp(share, 0.0, 1.0));
  return s < 0.5F ? rgba(0.0F, 2.0F * s, 1.0F - 2.0F * s, 0.9F) : rgba(2.0F * s - 1.0F, 2.0F - 2.0F * s, 0.0F, 0.9F);
}

void drop_if_empty(visualization_msgs::Marker& m) {
  if (m.points.empty()) m.action = visualization_msgs::Marker::DELETE;
}

}  // namespace

geometry_msgs::Quaternion yaw_to_quaternion(double yaw_rad) {
  geometry_msgs::Quaternion q;
  q.z = std::sin(yaw_rad / 2.0);
  q.w = std::cos(yaw_rad / 2.0);
  return q;
}

double quaternion_to_yaw(double x, double y, double z, double w) {
  return std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
}

geometry_msgs::PoseStamped to_pose_msg(const RobotPose& pose, const std_msgs::Header& header) {
  geometry_msgs::PoseStamped msg;
  msg.header = header;
  msg.pose.position = point(pose.position());
  msg.pose.orientation = yaw_to_quaternion(pose.heading_rad);
  return msg;
}

nav_msgs::Path to_path_msg(const std::vector<Point2>& path, double heading_rad, const std_msgs::Header& header) {
  nav_msgs::Path msg;
  msg.header = header;
  msg.poses.reserve(path.size());
  double heading = heading_rad;
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (i + 1 < path.size()) {
      heading = std::atan2(path[i + 1].y_m - path[i].y_m, path[i + 1].x_m - path[i].x_m);
    }
    msg.poses.push_back(to_pose_msg({path[i].x_m, path[i].y_m, heading}, header));
  }
  return msg;
}

nav_msgs::OccupancyGrid to_grid_msg(const OccupancyGrid& grid, const std_msgs::Header& header) {
  nav_msgs::OccupancyGrid msg;
  msg.header = header;
  msg.info.map_load_time = header.stamp;
  msg.info.resolution = static_cast<float>(grid.resolution_m);
  msg.info.width = static_cast<std::uint32_t>(grid.width_cells);
  msg.info.height = static_cast<std::uint32_t>(grid.height_cells);
  msg.info.origin.position.x = grid.origin_x_m;
  msg.info.origin.position.y = grid.origin_y_m;
  msg.info.origin.orientation.w = 1.0;
  msg.data.resize(grid.cells.size());
  for (std::size_t i = 0; i < grid.cells.size(); ++i) {
    const CellState c = grid.cells[i];
    msg.data[i] = c == CellState::kFree ? 0 : c == CellState::kOccupied ? 100 : -1;
  }
  return msg;
}

visualization_msgs::MarkerArray graph_markers(const CompiledMap& map, const std_msgs::Header& header) {
  using visualization_msgs::Marker;
  Marker robot_edges = marker(header, "graph_robot_edges", Marker::LINE_LIST, 0.05);
  robot_edges.color = rgba(0.2F, 0.7F, 0.2F, 0.8F);
  Marker human_edges = marker(header, "graph_human_edges", Marker::LINE_LIST, 0.05);
  human_edges.color = rgba(1.0F, 0.55F, 0.0F, 0.8F);
  for (const GraphEdge& e : map.edges) {
    Marker& m = e.robot_passable ? robot_edges : human_edges;
    std::vector<Point2> line = e.path;
    if (line.size() < 2) line = {map.nodes[e.u.index()].position, map.nodes[e.v.index()].position};
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
      m.points.push_back(point(line[i]));
      m.points.push_back(point(line[i + 1]));
    }
  }
  Marker nodes = marker(header, "graph_nodes", Marker::SPHERE_LIST, 0.2);
  nodes.color = rgba(0.5F, 0.5F, 0.5F, 0.9F);
  for (const GraphNode& n : map.nodes) nodes.points.push_back(point(n.position));
  visualization_msgs::MarkerArray out;
  for (Marker* m : {&robot_edges, &human_edges, &nodes}) {
    drop_if_empty(*m);
    out.markers.push_back(*m);
  }
  int id = 0;
  for (const Destination& d : map.destinations) {
    Marker name = marker(header, "graph_destinations", Marker::TEXT_VIEW_FACING, 0.5);
    name.id = id++;
    name.text = d.name;
    name.pose.position = point(map.nodes[d.node.index()].position, 0.5);
    out.markers.push_back(name);
  }
  return out;
}

visualization_msgs::MarkerArray belief_markers(const CompiledMap& map, const robot::BeliefSnapshot& belief,
                                               const Decision& decision, const std_msgs::Header& header) {
  using visualization_msgs::Marker;
  Marker nodes = marker(header, "belief_nodes", Marker::SPHERE_LIST, 0.45);
  const auto& p = belief.node_probability;
  const double top = p.empty() ? 0.0 : *std::max_element(p.begin(), p.end());
  for (std::size_t i = 0; i < p.size() && i < map.node_count(); ++i) {
    nodes.points.push_back(point(map.nodes[i].position, 0.1));
    nodes.colors.push_back(heat(top > 0.0 ? p[i] / top : 0.0));
  }
  Marker particles = marker(header, "belief_particles", Marker::POINTS, 0.08);
  particles.color = rgba(0.9F, 0.1F, 0.9F, 0.8F);
  for (Point2 q : belief.particles) particles.points.push_back(point(q, 0.1));
  Marker target = marker(header, "belief_target", Marker::SPHERE_LIST, 0.6);
  target.color = rgba(0.1F, 0.4F, 1.0F, 0.6F);
  if (decision.target_node.valid()) target.points.push_back(point(decision.target_position, 0.3));
  Marker person = marker(header, "belief_person", Marker::SPHERE_LIST, 0.5);
  person.color = rgba(1.0F, 0.0F, 0.0F, 0.9F);
  if (decision.person_position) person.points.push_back(point(*decision.person_position, 0.9));
  visualization_msgs::MarkerArray out;
  for (Marker* m : {&nodes, &particles, &target, &person}) {
    drop_if_empty(*m);
    out.markers.push_back(*m);
  }
  return out;
}

}  // namespace foresight::ros_node
