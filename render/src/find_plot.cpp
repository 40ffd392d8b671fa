#include "foresight/render/find_plot.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "foresight/render/color.hpp"
#include "foresight/render/geometry.hpp"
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
using render::set_font;
using render::text_width;

constexpr Rgb kText = hex(0x202020);
constexpr Rgb kAxis = hex(0x606060);
constexpr Rgb kGrid = hex(0xe0e0e0);
constexpr Rgb kBaseline = hex(0xc62828);
constexpr Rgb kWhite = hex(0xffffff);

constexpr double kMargin = 16.0;
constexpr double kBarW = 34.0;
constexpr double kBarGap = 6.0;
constexpr double kGroupGap = 34.0;
constexpr double kPlotH = 300.0;
constexpr double kAxisW = 58.0;
constexpr double kPanelGap = 36.0;
constexpr double kMinPanelW = 300.0;

struct PanelLayout {
  double x = 0.0;       // left of the panel (axis labels start here)
  double plot_x = 0.0;  // left of the plot area
  double plot_w = 0.0;
  double y_max_pct = 0.0;
  double tick_pct = 20.0;
};

void validate(const std::vector<FindPlotPanel>& panels) {
  if (panels.empty()) throw std::invalid_argument("find plot: no panels");
  for (const FindPlotPanel& p : panels) {
    if (p.groups.empty()) throw std::invalid_argument("find plot: panel '" + p.title + "' has no environments");
    for (const FindPlotGroup& g : p.groups) {
      if (g.bars.empty()) throw std::invalid_argument("find plot: environment '" + g.environment + "' has no bars");
      for (const FindPlotBar& b : g.bars) {
        if (!std::isfinite(b.percent)) {
          throw std::invalid_argument("find plot: " + g.environment + "/" + b.method + " has no finite value");
        }
      }
    }
  }
}

double group_width(const FindPlotGroup& g) {
  return static_cast<double>(g.bars.size()) * kBarW + static_cast<double>(g.bars.size() - 1) * kBarGap;
}

double plot_width(const FindPlotPanel& p) {
  double w = kGroupGap;
  for (const FindPlotGroup& g : p.groups) w += group_width(g) + kGroupGap;
  return std::max(w, kMinPanelW);
}

double top_of(const FindPlotBar& b) {
  const double ci = std::isfinite(b.ci95_percent) && b.ci95_percent > 0.0 ? b.ci95_percent : 0.0;
  return b.percent + ci;
}

PanelLayout panel_layout(const FindPlotPanel& p, double x) {
  PanelLayout L;
  L.x = x;
  L.plot_x = x + kAxisW;
  L.plot_w = plot_width(p);
  double top = 100.0;
  for (const FindPlotGroup& g : p.groups) {
    for (const FindPlotBar& b : g.bars) top = std::max(top, top_of(b));
  }
  L.tick_pct = top <= 150.0 ? 20.0 : top <= 300.0 ? 50.0 : 100.0;
  // Room above the tallest whisker for its value label.
  L.y_max_pct = std::ceil((top * 1.08 + 1e-9) / L.tick_pct) * L.tick_pct;
  return L;
}

struct ChartLayout {
  double width = 0.0, height = 0.0;
  double legend_y = 0.0;
  double plot_top = 0.0;
  std::vector<PanelLayout> panels;
  std::vector<std::string> legend_methods;
};

ChartLayout chart_layout(const std::vector<FindPlotPanel>& panels) {
  ChartLayout C;
  double x = kMargin;
  for (const FindPlotPanel& p : panels) {
    C.panels.push_back(panel_layout(p, x));
    x += kAxisW + C.panels.back().plot_w + kPanelGap;
    for (const FindPlotGroup& g : p.groups) {
      for (const FindPlotBar& b : g.bars) {
        if (std::find(C.legend_methods.begin(), C.legend_methods.end(), b.method) == C.legend_methods.end()) {
          C.legend_methods.push_back(b.method);
        }
      }
    }
  }
  C.width = std::ceil(x - kPanelGap + kMargin);
  C.legend_y = kMargin;
  C.plot_top = C.legend_y + 24.0 + 34.0;  // legend row, then the panel titles
  C.height = std::ceil(C.plot_top + kPlotH + 50.0 + 22.0 + kMargin);
  return C;
}

void draw_panel(cairo_t* cr, const FindPlotPanel& p, const PanelLayout& L, double top) {
  const double bottom = top + kPlotH;
  auto y_of = [&](double pct) { return bottom - pct / L.y_max_pct * kPlotH; };
  // Title above the plot.
  draw_aligned_text(cr, p.title, L.plot_x + L.plot_w / 2.0, top - 12.0, 14.0, true, kText, 0.5);
  // Grid lines and tick labels.
  for (double t = 0.0; t <= L.y_max_pct + 1e-9; t += L.tick_pct) {
    const double y = std::round(y_of(t)) + 0.5;
    cairo_move_to(cr, L.plot_x, y);
    cairo_line_to(cr, L.plot_x + L.plot_w, y);
    set_color(cr, kGrid);
    cairo_set_line_width(cr, 1.0);
    cairo_stroke(cr);
    draw_aligned_text(cr, fixed(t, 0) + " %", L.plot_x - 6.0, y + 4.0, 11.0, false, kAxis, 1.0);
  }
  // Axis label, rotated.
  cairo_save(cr);
  cairo_move_to(cr, L.x + 12.0, top + kPlotH / 2.0);
  cairo_rotate(cr, -kPi / 2.0);
  const std::string ylabel = "search time, " + p.baseline + " = 100 %";
  set_font(cr, 11.0, false);
  cairo_rel_move_to(cr, -text_width(cr, ylabel, 11.0, false) / 2.0, 0.0);
  set_color(cr, kAxis);
  cairo_show_text(cr, ylabel.c_str());
  cairo_new_path(cr);
  cairo_restore(cr);

  double gx = L.plot_x + kGroupGap;
  // Centre the groups when the panel is wider than they need.
  double used = kGroupGap;
  for (const FindPlotGroup& g : p.groups) used += group_width(g) + kGroupGap;
  gx += (L.plot_w - used) / 2.0;
  for (const FindPlotGroup& g : p.groups) {
    double bx = gx;
    for (const FindPlotBar& b : g.bars) {
      const double y = y_of(std::max(0.0, b.percent));
      cairo_rectangle(cr, bx, y, kBarW, bottom - y);
      set_color(cr, render::search_method_color(b.method), b.method == p.baseline ? 0.55 : 1.0);
      cairo_fill(cr);
      const bool whisker = std::isfinite(b.ci95_percent) && b.ci95_percent > 0.0;
      double label_y = y;
      if (whisker) {
        const double cx = bx + kBarW / 2.0;
        const double lo = y_of(std::max(0.0, b.percent - b.ci95_percent));
        const double hi = y_of(b.percent + b.ci95_percent);
        cairo_move_to(cr, cx, lo);
        cairo_line_to(cr, cx, hi);
        cairo_move_to(cr, cx - 6.0, lo);
        cairo_line_to(cr, cx + 6.0, lo);
        cairo_move_to(cr, cx - 6.0, hi);
        cairo_line_to(cr, cx + 6.0, hi);
        set_color(cr, kText);
        cairo_set_line_width(cr, 1.3);
        cairo_stroke(cr);
        label_y = hi;
      }
      draw_aligned_text(cr, fixed(b.percent, 1), bx + kBarW / 2.0, label_y - (whisker ? 7.0 : 4.0), 10.0, false, kText,
                        0.5);
      bx += kBarW + kBarGap;
    }
    draw_aligned_text(cr, g.environment, gx + group_width(g) / 2.0, bottom + 18.0, 12.0, true, kText, 0.5);
    gx += group_width(g) + kGroupGap;
  }
  // The baseline's 100 % line, dashed, over the bars.
  const double dash[] = {6.0, 4.0};
  cairo_set_dash(cr, dash, 2, 0.0);
  cairo_move_to(cr, L.plot_x, std::round(y_of(100.0)) + 0.5);
  cairo_line_to(cr, L.plot_x + L.plot_w, std::round(y_of(100.0)) + 0.5);
  set_color(cr, kBaseline, 0.9);
  cairo_set_line_width(cr, 1.4);
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0.0);
  // Axes.
  cairo_move_to(cr, L.plot_x + 0.5, top);
  cairo_line_to(cr, L.plot_x + 0.5, bottom + 0.5);
  cairo_line_to(cr, L.plot_x + L.plot_w, bottom + 0.5);
  set_color(cr, kAxis);
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
}

void draw_chart(cairo_t* cr, const std::vector<FindPlotPanel>& panels, const std::string& caption,
                const ChartLayout& C) {
  set_color(cr, kWhite);
  cairo_paint(cr);
  // Legend: one swatch per method.
  double x = kMargin;
  for (const std::string& m : C.legend_methods) {
    cairo_rectangle(cr, x, C.legend_y + 2.0, 22.0, 13.0);
    set_color(cr, render::search_method_color(m));
    cairo_fill(cr);
    draw_aligned_text(cr, m, x + 28.0, C.legend_y + 13.0, 13.0, false, kText);
    x += 28.0 + text_width(cr, m, 13.0, false) + 20.0;
  }
  // A whisker glyph: vertical line with caps.
  cairo_move_to(cr, x + 11.0, C.legend_y + 1.0);
  cairo_line_to(cr, x + 11.0, C.legend_y + 16.0);
  cairo_move_to(cr, x + 6.0, C.legend_y + 1.0);
  cairo_line_to(cr, x + 16.0, C.legend_y + 1.0);
  cairo_move_to(cr, x + 6.0, C.legend_y + 16.0);
  cairo_line_to(cr, x + 16.0, C.legend_y + 16.0);
  set_color(cr, kText);
  cairo_set_line_width(cr, 1.3);
  cairo_stroke(cr);
  draw_aligned_text(cr, "95 % CI (paired)", x + 28.0, C.legend_y + 13.0, 13.0, false, kText);
  for (std::size_t i = 0; i < panels.size(); ++i) draw_panel(cr, panels[i], C.panels[i], C.plot_top);
  if (!caption.empty()) {
    double size = 11.0;
    const double room = C.width - 2.0 * kMargin;
    const double w = text_width(cr, caption, size, false);
    if (w > room) size = std::max(7.0, size * room / w);
    draw_aligned_text(cr, caption, kMargin, C.height - kMargin, size, false, kAxis);
  }
}

}  // namespace

std::string render_find_plot_bytes(const std::vector<FindPlotPanel>& panels, const std::string& caption,
                                   ImageFormat format) {
  validate(panels);
  const ChartLayout C = chart_layout(panels);
  return render::encode_image(static_cast<int>(C.width), static_cast<int>(C.height), format,
                              [&](cairo_t* cr) { draw_chart(cr, panels, caption, C); });
}

void render_find_plot(const std::vector<FindPlotPanel>& panels, const std::string& caption, const std::string& path) {
  const ImageFormat format = image_format_for(path);
  write_file_atomically(path, render_find_plot_bytes(panels, caption, format));
}

}  // namespace foresight
