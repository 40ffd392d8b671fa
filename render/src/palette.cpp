#include "foresight/render/palette.hpp"

#include <algorithm>
#include <cmath>

namespace foresight::render {

Rgb kind_color(NodeKind kind) {
  switch (kind) {
    case NodeKind::kCorridor:
      return kColorCorridor;
    case NodeKind::kJunction:
      return kColorJunction;
    case NodeKind::kRoom:
      return kColorRoom;
    case NodeKind::kDestination:
      return kColorDestination;
  }
  return kColorCorridor;
}

Rgb scale_color(double fraction) {
  const double f = std::isfinite(fraction) ? std::clamp(fraction, 0.0, 1.0) : 0.0;
  const double pos = f * 4.0;
  const int i = std::min(3, static_cast<int>(pos));
  const double t = pos - i;
  const Rgb a = kScaleStops[i], b = kScaleStops[i + 1];
  return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t};
}

Rgb search_method_color(const std::string& method) {
  if (method == "greedy") return hex(0x9e9e9e);
  if (method == "one-step") return hex(0x1e88e5);
  if (method == "limited") return hex(0xfb8c00);
  if (method == "full") return hex(0x2e7d32);
  return hex(0x7e57c2);
}

}  // namespace foresight::render
