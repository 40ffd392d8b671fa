#include "foresight/render/assist_plot.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>

#include "foresight/render/color.hpp"
#include "foresight/render/encoding.hpp"
#include "foresight/render/text.hpp"
#include "foresight/runtime/core/artifact.hpp"

namespace foresight::render {
namespace {

constexpr double kWidth = 860.0, kHeight = 400.0;
constexpr double kTop = 56.0, kBottom = 56.0, kPanelGap = 70.0, kLeft = 70.0, kRight = 30.0;

Rgb method_color(assist::AssistMethod m) {
  switch (m) {
    case assist::AssistMethod::kHandoff:
      return hex(0x3a9a4a);
    case assist::AssistMethod::kRestart:
      return hex(0x6a8caf);
    case assist::AssistMethod::kRotate:
      return hex(0xe08a2c);
  }
  return hex(0x888888);
}

// One panel of bars: value ± half width per method, y from 0 to the top.
void panel(cairo_t* cr, double x0, double x1, const std::string& title, const std::vector<AssistMethodSummary>& m,
           double (*value)(const AssistMethodSummary&), double (*half)(const AssistMethodSummary&), int decimals) {
  double top = 0.0;
  for (const AssistMethodSummary& s : m) {
    const double v = value(s), h = half(s);
    if (std::isfinite(v)) top = std::max(top, v + (std::isfinite(h) ? h : 0.0));
  }
  top = top > 0.0 ? top * 1.15 : 1.0;
  const double y0 = kHeight - kBottom, y1 = kTop;
  auto y_of = [&](double v) { return y0 - (y0 - y1) * v / top; };
  draw_aligned_text(cr, title, 0.5 * (x0 + x1), kTop - 16.0, 13.0, true, hex(0x222222), 0.5);
  set_color(cr, hex(0x444444));
  cairo_set_line_width(cr, 1.0);
  cairo_move_to(cr, x0, y1);
  cairo_line_to(cr, x0, y0);
  cairo_line_to(cr, x1, y0);
  cairo_stroke(cr);
  for (int t = 0; t <= 4; ++t) {
    const double v = top * t / 4.0;
    cairo_move_to(cr, x0 - 4.0, y_of(v));
    cairo_line_to(cr, x0, y_of(v));
    cairo_stroke(cr);
    draw_aligned_text(cr, fixed(v, 0), x0 - 7.0, y_of(v) + 4.0, 10.0, false, hex(0x444444), 1.0);
  }
  const double slot = (x1 - x0) / static_cast<double>(std::max<std::size_t>(1, m.size()));
  for (std::size_t i = 0; i < m.size(); ++i) {
    const double v = value(m[i]), h = half(m[i]);
    const double cx = x0 + slot * (static_cast<double>(i) + 0.5), bw = slot * 0.5;
    draw_aligned_text(cr, assist::to_string(m[i].method), cx, y0 + 16.0, 11.0, false, hex(0x222222), 0.5);
    if (!std::isfinite(v)) continue;
    set_color(cr, method_color(m[i].method));
    cairo_rectangle(cr, cx - 0.5 * bw, y_of(v), bw, y0 - y_of(v));
    cairo_fill(cr);
    if (std::isfinite(h)) {
      set_color(cr, hex(0x222222));
      cairo_move_to(cr, cx, y_of(v - h));
      cairo_line_to(cr, cx, y_of(v + h));
      cairo_move_to(cr, cx - 6.0, y_of(v + h));
      cairo_line_to(cr, cx + 6.0, y_of(v + h));
      cairo_move_to(cr, cx - 6.0, y_of(std::max(0.0, v - h)));
      cairo_line_to(cr, cx + 6.0, y_of(std::max(0.0, v - h)));
      cairo_stroke(cr);
    }
    draw_aligned_text(cr, fixed(v, decimals), cx, y_of(v) - 6.0 - (std::isfinite(h) ? y_of(v) - y_of(v + h) : 0.0),
                      10.0, false, hex(0x222222), 0.5);
  }
}

}  // namespace

void render_assist_plot(const std::vector<AssistMethodSummary>& methods, const std::string& caption,
                        const std::string& path) {
  const ImageFormat format = image_format_for(path);
  const std::string bytes = encode_image(static_cast<int>(kWidth), static_cast<int>(kHeight), format, [&](cairo_t* cr) {
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    draw_text(cr, caption, 16.0, 22.0, 14.0, true, hex(0x222222));
    const double mid = 0.5 * (kWidth - kLeft - kRight - kPanelGap);
    panel(
        cr, kLeft, kLeft + mid, "re-find time after a loss (s, mean ± 95 %)", methods,
        [](const AssistMethodSummary& s) { return s.refind_s.mean; },
        [](const AssistMethodSummary& s) { return s.refind_s.ci95_half_width; }, 1);
    panel(
        cr, kLeft + mid + kPanelGap, kWidth - kRight, "time with the person in view (%, mean ± 95 %)", methods,
        [](const AssistMethodSummary& s) { return s.with_person_pct.mean; },
        [](const AssistMethodSummary& s) { return s.with_person_pct.ci95_half_width; }, 1);
  });
  write_file_atomically(path, bytes);
}

}  // namespace foresight::render
