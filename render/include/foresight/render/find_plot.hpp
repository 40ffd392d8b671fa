#pragma once
// Bar charts of relative search times (dissertation Fig. 21 and 22) with
// Cairo: one panel per baseline (e.g. "vs greedy = 100 %", "vs one-step =
// 100 %"), in each panel one group of bars per environment, one bar per
// method with its 95 % CI whisker, the 100 % line dashed. PNG or SVG by the
// file extension (render/encoding.hpp).
#include <string>
#include <vector>

#include "foresight/render/encoding.hpp"

namespace foresight {

using render::image_format_for;  // find-bench checks --plot with it
using render::ImageFormat;

struct FindPlotBar {
  std::string method;         // "greedy", "one-step", "limited", "full" (colour by name) or any label
  double percent = 0.0;       // mean search time relative to the panel's baseline
  double ci95_percent = 0.0;  // half width of the whisker; NaN or <= 0: none
};

struct FindPlotGroup {
  std::string environment;
  std::vector<FindPlotBar> bars;
};

struct FindPlotPanel {
  std::string title;     // e.g. "relative to greedy (Fig. 21)"
  std::string baseline;  // method at 100 %
  std::vector<FindPlotGroup> groups;
};

// Encoded picture. Throws std::invalid_argument for no panels, a panel
// without groups or bars, or a non-finite bar value.
std::string render_find_plot_bytes(const std::vector<FindPlotPanel>& panels, const std::string& caption,
                                   ImageFormat format);

// Renders and writes `path` atomically; format from the extension.
void render_find_plot(const std::vector<FindPlotPanel>& panels, const std::string& caption, const std::string& path);

}  // namespace foresight
