#include "foresight/render/layer_style.hpp"

#include "foresight/render/graph_facts.hpp"
#include "foresight/render/palette.hpp"

namespace foresight::render {

const char* to_string(MapLayer layer) {
  switch (layer) {
    case MapLayer::kGrid:
      return "grid";
    case MapLayer::kVisibility:
      return "visibility";
    case MapLayer::kOutline:
      return "outline";
    case MapLayer::kEdges:
      return "edges";
    case MapLayer::kRoute:
      return "route";
    case MapLayer::kValues:
      return "values";
    case MapLayer::kNodes:
      return "nodes";
    case MapLayer::kLabels:
      return "labels";
  }
  return "?";
}

const char* to_string(EdgeClass c) {
  switch (c) {
    case EdgeClass::kImpassable:
      return "impassable";
    case EdgeClass::kRobot:
      return "robot";
    case EdgeClass::kHumanOnly:
      return "human_only";
    case EdgeClass::kShapeBlocked:
      return "shape_blocked";
  }
  return "?";
}

EdgeClass edge_class(const CompiledMap& map, std::size_t edge) {
  const GraphEdge& e = map.edges[edge];
  if (shape_blocked(map, edge)) return EdgeClass::kShapeBlocked;
  if (e.robot_passable) return EdgeClass::kRobot;
  return e.human_passable ? EdgeClass::kHumanOnly : EdgeClass::kImpassable;
}

EdgeStyle edge_style(EdgeClass c) {
  EdgeStyle s;
  switch (c) {
    case EdgeClass::kImpassable:
      s.color = kColorImpassableEdge;
      s.width = 2.4;
      s.dotted = true;
      s.gap = 4.0;
      s.fades = true;
      break;
    case EdgeClass::kRobot:
      s.color = kColorRobotEdge;
      s.width = 2.0;
      s.fades = true;
      break;
    case EdgeClass::kHumanOnly:
      s.color = kColorHumanOnlyEdge;
      s.width = 3.2;
      break;
    case EdgeClass::kShapeBlocked:
      s.color = kColorShapeBlockedEdge;
      s.width = 3.2;
      s.dash = 6.0;
      s.gap = 3.0;
      break;
  }
  return s;
}

}  // namespace foresight::render
