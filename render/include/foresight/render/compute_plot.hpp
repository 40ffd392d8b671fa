#pragma once
// `find-plot --compute`: search quality against compute. One panel per
// environment; x = mean wall time per decision (log scale), y = mean search
// time. POMCP's budgets are joined into a curve (labelled by simulations per
// decision); the other methods are single points. PNG or SVG by the extension.
#include <string>
#include <vector>

namespace foresight {

struct ComputePoint {
  std::string method;         // "pomcp", "full", ...
  long long simulations = 0;  // pomcp: its budget; 0 for the others
  double decision_us = 0.0;   // > 0
  double search_s = 0.0;
};

struct ComputePanel {
  std::string environment;
  std::vector<ComputePoint> points;
};

// Throws std::invalid_argument for no panels, an empty panel or a point with a
// non-positive decision time or a non-finite value.
void render_compute_plot(const std::vector<ComputePanel>& panels, const std::string& caption, const std::string& path);

}  // namespace foresight
