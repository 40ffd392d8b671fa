#include "foresight/render/compute_plot.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "foresight/render/color.hpp"
#include "foresight/render/encoding.hpp"
#include "foresight/render/palette.hpp"
#include "foresight/render/text.hpp"
#include "foresight/runtime/core/artifact.hpp"
#include "foresight/runtime/core/math.hpp"

namespace foresight {
namespace {

using render::draw_aligned_text;
using render::fixed;
using render::hex;
using render::Rgb;
using render::set_color;

constexpr double kMargin = 16.0;
constexpr double kPanelW = 330.0;
constexpr double kPlotH = 260.0;
constexpr double kAxisW = 56.0;
constexpr double kGap = 30.0;
constexpr Rgb kText = hex(0x202020);
constexpr Rgb kAxis = hex(0x606060);
constexpr Rgb kGrid = hex(0xe0e0e0);

std::string time_label(double us) {
  if (us >= 1e6) return fixed(us / 1e6, 0) + " s";
  if (us >= 1e3) return fixed(us / 1e3, 0) + " ms";
  return fixed(us, 0) + " µs";
}

void draw_panel(cairo_t* cr, const ComputePanel& p, double x0, double top, double lo_dec, double hi_dec, double y_max) {
  const double px = x0 + kAxisW, bottom = top + kPlotH;
  auto x_of = [&](double us) { return px + (std::log10(us) - lo_dec) / (hi_dec - lo_dec) * kPanelW; };
  auto y_of = [&](double s) { return bottom - s / y_max * kPlotH; };
  draw_aligned_text(cr, p.environment, px + kPanelW / 2.0, top - 10.0, 14.0, true, kText, 0.5);
  cairo_set_line_width(cr, 1.0);
  for (double d = lo_dec; d <= hi_dec + 1e-9; d += 1.0) {
    const double x = std::round(x_of(std::pow(10.0, d))) + 0.5;
    set_color(cr, kGrid);
    cairo_move_to(cr, x, top);
    cairo_line_to(cr, x, bottom);
    cairo_stroke(cr);
    draw_aligned_text(cr, time_label(std::pow(10.0, d)), x, bottom + 15.0, 10.0, false, kAxis, 0.5);
  }
  const double tick = y_max <= 60.0 ? 10.0 : y_max <= 150.0 ? 20.0 : 50.0;
  for (double t = 0.0; t <= y_max + 1e-9; t += tick) {
    const double y = std::round(y_of(t)) + 0.5;
    set_color(cr, kGrid);
    cairo_move_to(cr, px, y);
    cairo_line_to(cr, px + kPanelW, y);
    cairo_stroke(cr);
    draw_aligned_text(cr, fixed(t, 0) + " s", px - 6.0, y + 4.0, 10.0, false, kAxis, 1.0);
  }
  set_color(cr, kAxis);
  cairo_move_to(cr, px + 0.5, top);
  cairo_line_to(cr, px + 0.5, bottom + 0.5);
  cairo_line_to(cr, px + kPanelW, bottom + 0.5);
  cairo_stroke(cr);
  draw_aligned_text(cr, "wall time per decision (log)", px + kPanelW / 2.0, bottom + 32.0, 11.0, false, kAxis, 0.5);
  // POMCP's curve, by budget.
  std::vector<ComputePoint> curve;
  for (const ComputePoint& q : p.points) {
    if (q.simulations > 0) curve.push_back(q);
  }
  std::sort(curve.begin(), curve.end(),
            [](const ComputePoint& a, const ComputePoint& b) { return a.simulations < b.simulations; });
  if (curve.size() >= 2) {
    set_color(cr, render::search_method_color("pomcp"), 0.8);
    cairo_set_line_width(cr, 2.0);
    cairo_move_to(cr, x_of(curve.front().decision_us), y_of(curve.front().search_s));
    for (const ComputePoint& q : curve) cairo_line_to(cr, x_of(q.decision_us), y_of(q.search_s));
    cairo_stroke(cr);
  }
  for (const ComputePoint& q : p.points) {
    const double x = x_of(q.decision_us), y = y_of(q.search_s);
    set_color(cr, render::search_method_color(q.method));
    cairo_arc(cr, x, y, q.simulations > 0 ? 4.5 : 6.0, 0.0, 2.0 * kPi);
    cairo_fill(cr);
    const std::string label = q.simulations > 0 ? fixed(static_cast<double>(q.simulations), 0) : q.method;
    draw_aligned_text(cr, label, x + 8.0, y - 6.0, 10.0, q.simulations == 0, kText, 0.0);
  }
}

}  // namespace

void render_compute_plot(const std::vector<ComputePanel>& panels, const std::string& caption, const std::string& path) {
  const render::ImageFormat format = render::image_format_for(path);
  if (panels.empty()) throw std::invalid_argument("compute plot: no environments");
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0, y_max = 0.0;
  for (const ComputePanel& p : panels) {
    if (p.points.empty())
      throw std::invalid_argument("compute plot: environment '" + p.environment + "' has no points");
    for (const ComputePoint& q : p.points) {
      if (!(q.decision_us > 0.0) || !std::isfinite(q.decision_us) || !std::isfinite(q.search_s)) {
        throw std::invalid_argument("compute plot: " + p.environment + "/" + q.method + " has no decision time");
      }
      lo = std::min(lo, q.decision_us);
      hi = std::max(hi, q.decision_us);
      y_max = std::max(y_max, q.search_s);
    }
  }
  const double lo_dec = std::floor(std::log10(lo)), hi_dec = std::max(lo_dec + 1.0, std::ceil(std::log10(hi)));
  y_max = std::ceil(y_max * 1.1 / 10.0) * 10.0;
  const double width = kMargin * 2.0 + static_cast<double>(panels.size()) * (kAxisW + kPanelW) +
                       static_cast<double>(panels.size() - 1) * kGap;
  const double top = kMargin + 30.0;
  const double height = top + kPlotH + 50.0 + 24.0 + kMargin;
  const std::string bytes = render::encode_image(
      static_cast<int>(std::ceil(width)), static_cast<int>(std::ceil(height)), format, [&](cairo_t* cr) {
        set_color(cr, hex(0xffffff));
        cairo_paint(cr);
        double x = kMargin;
        for (const ComputePanel& p : panels) {
          draw_panel(cr, p, x, top, lo_dec, hi_dec, y_max);
          x += kAxisW + kPanelW + kGap;
        }
        draw_aligned_text(cr, caption, kMargin, height - kMargin, 11.0, false, kAxis, 0.0);
      });
  write_file_atomically(path, bytes);
}

}  // namespace foresight
