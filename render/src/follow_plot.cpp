#include "foresight/render/follow_plot.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "foresight/render/color.hpp"
#include "foresight/render/text.hpp"
#include "foresight/runtime/core/artifact.hpp"

namespace foresight {
namespace {

constexpr double kWidth = 900.0, kHeight = 420.0;
constexpr double kLeft = 80.0, kRight = 150.0, kTop = 40.0, kBottom = 60.0;

using render::Rgb;
using render::set_font;
using render::text_width;

// One colour per Q-table (cycled).
constexpr Rgb kPalette[] = {{0.12, 0.47, 0.71}, {0.89, 0.47, 0.09}, {0.17, 0.63, 0.17}, {0.84, 0.15, 0.16},
                            {0.58, 0.40, 0.74}, {0.55, 0.34, 0.29}, {0.89, 0.47, 0.76}, {0.5, 0.5, 0.5}};

std::vector<double> moving_average(const std::vector<double>& v, std::size_t window) {
  std::vector<double> out(v.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    sum += v[i];
    if (i >= window) sum -= v[i - window];
    out[i] = sum / static_cast<double>(std::min(i + 1, window));
  }
  return out;
}

// Tick labels: whole numbers.
std::string label(double v) { return render::fixed(v, 0); }

void draw(cairo_t* cr, const std::vector<LearningCurve>& curves, const std::string& caption) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  std::size_t episodes = 0;
  double lo = 0.0, hi = 0.0;
  bool first = true;
  for (const LearningCurve& c : curves) {
    episodes = std::max(episodes, c.returns.size());
    for (double r : c.returns) {
      if (!std::isfinite(r)) continue;
      lo = first ? r : std::min(lo, r);
      hi = first ? r : std::max(hi, r);
      first = false;
    }
  }
  if (hi <= lo) hi = lo + 1.0;
  const double pw = kWidth - kLeft - kRight, ph = kHeight - kTop - kBottom;
  auto x_px = [&](double k) { return kLeft + pw * k / static_cast<double>(std::max<std::size_t>(1, episodes - 1)); };
  auto y_px = [&](double r) { return kTop + ph * (hi - r) / (hi - lo); };
  // Axes and ticks.
  cairo_set_source_rgb(cr, 0.38, 0.38, 0.38);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, kLeft, kTop, pw, ph);
  cairo_stroke(cr);
  set_font(cr, 12.0, false);
  for (int i = 0; i <= 4; ++i) {
    const double r = lo + (hi - lo) * i / 4.0;
    cairo_move_to(cr, kLeft - 6.0 - text_width(cr, label(r), 12.0, false), y_px(r) + 4.0);
    cairo_show_text(cr, label(r).c_str());
    const double k = static_cast<double>(episodes - 1) * i / 4.0;
    cairo_move_to(cr, x_px(k) - text_width(cr, label(k + 1), 12.0, false) / 2.0, kTop + ph + 16.0);
    cairo_show_text(cr, label(k + 1).c_str());
  }
  cairo_move_to(cr, kLeft + pw / 2.0 - 30.0, kTop + ph + 34.0);
  cairo_show_text(cr, "episode");
  cairo_save(cr);
  cairo_move_to(cr, 18.0, kTop + ph / 2.0 + 45.0);
  cairo_rotate(cr, -1.5707963267948966);
  cairo_show_text(cr, "return (sum of rewards)");
  cairo_restore(cr);
  const std::size_t window = std::max<std::size_t>(20, episodes / 100);
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const Rgb c = kPalette[i % (sizeof kPalette / sizeof kPalette[0])];
    const std::vector<double>& v = curves[i].returns;
    cairo_set_source_rgba(cr, c.r, c.g, c.b, 0.15);
    cairo_set_line_width(cr, 0.6);
    for (std::size_t k = 0; k < v.size(); ++k)
      (k == 0 ? cairo_move_to : cairo_line_to)(cr, x_px(static_cast<double>(k)), y_px(v[k]));
    cairo_stroke(cr);
    const std::vector<double> m = moving_average(v, window);
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
    cairo_set_line_width(cr, 2.0);
    for (std::size_t k = 0; k < m.size(); ++k)
      (k == 0 ? cairo_move_to : cairo_line_to)(cr, x_px(static_cast<double>(k)), y_px(m[k]));
    cairo_stroke(cr);
    const double ly = kTop + 18.0 + 20.0 * static_cast<double>(i);
    cairo_rectangle(cr, kLeft + pw + 14.0, ly - 9.0, 18.0, 4.0);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0.13, 0.13, 0.13);
    set_font(cr, 13.0, false);
    cairo_move_to(cr, kLeft + pw + 38.0, ly - 2.0);
    cairo_show_text(cr, curves[i].name.c_str());
  }
  cairo_set_source_rgb(cr, 0.13, 0.13, 0.13);
  set_font(cr, 14.0, true);
  cairo_move_to(cr, kLeft, 24.0);
  const std::string title =
      "SARSA(\u03bb) learning curves (moving average over " + std::to_string(window) + " episodes)";
  cairo_show_text(cr, title.c_str());
  if (!caption.empty()) {
    set_font(cr, 11.0, false);
    cairo_set_source_rgb(cr, 0.38, 0.38, 0.38);
    cairo_move_to(cr, kLeft, kHeight - 10.0);
    cairo_show_text(cr, caption.c_str());
  }
}

}  // namespace

std::string render_learning_curves_bytes(const std::vector<LearningCurve>& curves, const std::string& caption,
                                         render::ImageFormat format) {
  if (curves.empty()) throw std::invalid_argument("learning curves: none");
  for (const LearningCurve& c : curves)
    if (c.returns.empty()) throw std::invalid_argument("learning curves: '" + c.name + "' has no episodes");
  return render::encode_image(static_cast<int>(kWidth), static_cast<int>(kHeight), format,
                              [&](cairo_t* cr) { draw(cr, curves, caption); });
}

void render_learning_curves(const std::vector<LearningCurve>& curves, const std::string& caption,
                            const std::string& path) {
  write_file_atomically(path, render_learning_curves_bytes(curves, caption, render::image_format_for(path)));
}

}  // namespace foresight
