#pragma once
// Learning curves of follow-train --plot: the return of every episode (light)
// and its moving average over 1 % of the episodes (at least 20), one colour
// per Q-table. PNG or SVG by the extension.
#include <string>
#include <vector>

#include "foresight/render/encoding.hpp"

namespace foresight {

struct LearningCurve {
  std::string name;             // the start destination
  std::vector<double> returns;  // one per episode
};

// Throws std::invalid_argument for no curves or an empty one.
std::string render_learning_curves_bytes(const std::vector<LearningCurve>& curves, const std::string& caption,
                                         render::ImageFormat format);
void render_learning_curves(const std::vector<LearningCurve>& curves, const std::string& caption,
                            const std::string& path);

}  // namespace foresight
