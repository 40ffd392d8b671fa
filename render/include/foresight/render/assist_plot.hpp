#pragma once
// `assist-bench --plot`: per method, the mean re-find time (with its 95 %
// interval) and the share of time with the person in view, as bars side by
// side. PNG or SVG by the extension.
#include <string>
#include <vector>

#include "foresight/planning/evaluation/assist_benchmark.hpp"

namespace foresight::render {

void render_assist_plot(const std::vector<AssistMethodSummary>& methods, const std::string& caption,
                        const std::string& path);

}  // namespace foresight::render
