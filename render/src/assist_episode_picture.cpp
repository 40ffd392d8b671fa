#include "foresight/render/assist_episode_picture.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "foresight/render/color.hpp"
#include "foresight/render/text.hpp"
#include "foresight/runtime/core/artifact.hpp"

namespace foresight::render {
namespace {

constexpr double kStripHeightPx = 150.0;
constexpr double kMarginPx = 16.0;
constexpr double kWindowS = 60.0;  // the walk and the path drawn: this long around the hand-off

Rgb mode_color(SessionMode m) {
  switch (m) {
    case SessionMode::kSearching:
      return hex(0x6a8caf);
    case SessionMode::kFollowing:
      return hex(0x3a9a4a);
    case SessionMode::kRefinding:
      return hex(0xe08a2c);
  }
  return hex(0x888888);
}

void draw_strip(cairo_t* cr, const AssistEpisode& e, const assist::AssistSnapshot& shown, double width_px) {
  const double x0 = kMarginPx + 70.0, x1 = width_px - kMarginPx;
  const double span_s = std::max(e.duration_s, e.step_s);
  auto x_of = [&](double t) { return x0 + (x1 - x0) * std::clamp(t / span_s, 0.0, 1.0); };
  draw_text(cr,
            e.environment + ": " + e.method + ", run " + std::to_string(e.run) + ", " + fixed(e.duration_s / 60.0, 1) +
                " simulated minutes",
            kMarginPx, 24.0, 16.0, true, hex(0x222222));
  // Rows: mode, person in view, person at a destination.
  const double mode_y = 36.0, seen_y = 70.0, wait_y = 88.0, row_h = 12.0;
  draw_text(cr, "mode", kMarginPx, mode_y + 18.0, 11.0, false, hex(0x444444));
  draw_text(cr, "in view", kMarginPx, seen_y + 10.0, 11.0, false, hex(0x444444));
  draw_text(cr, "at a dest.", kMarginPx, wait_y + 10.0, 11.0, false, hex(0x444444));
  for (std::size_t i = 0; i < e.steps.size(); ++i) {
    const assist::AssistStepRecord& s = e.steps[i];
    const double t1 = i + 1 < e.steps.size() ? e.steps[i + 1].time_s : s.time_s + e.step_s;
    const double a = x_of(s.time_s), b = std::max(x_of(t1), a + 0.5);
    set_color(cr, mode_color(s.mode));
    cairo_rectangle(cr, a, mode_y, b - a, 28.0);
    cairo_fill(cr);
    if (s.person_visible) {
      set_color(cr, hex(0x222222));
      cairo_rectangle(cr, a, seen_y, b - a, row_h);
      cairo_fill(cr);
    }
    if (s.person_waiting) {
      set_color(cr, hex(0xb05fb0));
      cairo_rectangle(cr, a, wait_y, b - a, row_h);
      cairo_fill(cr);
    }
  }
  // The hand-off shown below.
  set_color(cr, hex(0xd62728));
  cairo_set_line_width(cr, 2.0);
  cairo_move_to(cr, x_of(shown.time_s), mode_y - 4.0);
  cairo_line_to(cr, x_of(shown.time_s), wait_y + row_h + 4.0);
  cairo_stroke(cr);
  // Time axis, minutes.
  const double axis_y = wait_y + row_h + 8.0;
  set_color(cr, hex(0x444444));
  cairo_set_line_width(cr, 1.0);
  cairo_move_to(cr, x0, axis_y);
  cairo_line_to(cr, x1, axis_y);
  cairo_stroke(cr);
  const double minutes = span_s / 60.0;
  const double tick_min = minutes > 30.0 ? 5.0 : (minutes > 8.0 ? 2.0 : 1.0);
  for (double m = 0.0; m <= minutes + 1e-9; m += tick_min) {
    const double x = x_of(m * 60.0);
    cairo_move_to(cr, x, axis_y);
    cairo_line_to(cr, x, axis_y + 4.0);
    cairo_stroke(cr);
    draw_aligned_text(cr, fixed(m, 0) + " min", x, axis_y + 15.0, 10.0, false, hex(0x444444), 0.5);
  }
  // Legend.
  double lx = x0;
  const double ly = axis_y + 32.0;
  const std::pair<Rgb, std::string> items[] = {
      {mode_color(SessionMode::kSearching), "searching"},
      {mode_color(SessionMode::kFollowing), "following"},
      {mode_color(SessionMode::kRefinding), "re-finding"},
      {hex(0x222222), "person in view"},
      {hex(0xb05fb0), "person at a destination"},
      {hex(0xd62728), "hand-off drawn below (t = " + fixed(shown.time_s, 0) + " s, to " + to_string(shown.to) + ")"}};
  for (const auto& [color, text] : items) {
    set_color(cr, color);
    cairo_rectangle(cr, lx, ly - 9.0, 12.0, 10.0);
    cairo_fill(cr);
    draw_text(cr, text, lx + 16.0, ly, 11.0, false, hex(0x333333));
    lx += 16.0 + text_width(cr, text, 11.0, false) + 18.0;
  }
}

}  // namespace

void render_assist_episode(const CompiledMap& map, const AssistEpisode& e, int snapshot, RenderOptions options,
                           const std::string& path) {
  const ImageFormat format = image_format_for(path);
  if (e.snapshots.empty())
    throw std::invalid_argument("the episode has no hand-off to draw (the person was never found)");
  std::size_t pick = 0;
  if (snapshot < 0) {
    for (std::size_t i = e.snapshots.size(); i-- > 0;)
      if (e.snapshots[i].to == SessionMode::kRefinding) pick = i;
  } else {
    if (static_cast<std::size_t>(snapshot) >= e.snapshots.size())
      throw std::invalid_argument("--handoff " + std::to_string(snapshot) + " out of range (the episode has " +
                                  std::to_string(e.snapshots.size()) + " hand-offs)");
    pick = static_cast<std::size_t>(snapshot);
  }
  const assist::AssistSnapshot& shown = e.snapshots[pick];
  BeliefOverlay o;
  o.node_values = shown.node_weight;
  o.value_label = shown.to == SessionMode::kFollowing ? "share of particles (filter from the search belief)"
                                                      : "search belief handed over (particles and fine filter)";
  o.robot = shown.robot.position();
  o.robot_heading_rad = shown.robot.heading_rad;
  o.person = shown.person;
  o.route_label = "robot's path";
  for (const assist::AssistStepRecord& s : e.steps) {
    if (std::abs(s.time_s - shown.time_s) > kWindowS) continue;
    o.trail.person_path.push_back(s.person);
    const NodeId k = map.node_at(s.robot.x_m, s.robot.y_m);
    if (k.valid() && (o.route.empty() || o.route.back() != k)) o.route.push_back(k);
  }
  if (o.route.size() < 2) o.route.clear();
  o.subtitle = "hand-off at " + fixed(shown.time_s, 0) + " s to " + to_string(shown.to) + "; walk and path ±" +
               fixed(kWindowS, 0) + " s";
  options.belief = o;
  const PngPicture picture(render_map_bytes(map, options, ImageFormat::kPng));
  const int w = picture.width();
  const int h = picture.height();
  const int total_h = h + static_cast<int>(kStripHeightPx);
  const std::string bytes = encode_image(w, total_h, format, [&](cairo_t* cr) {
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    draw_strip(cr, e, shown, w);
    picture.paint(cr, 0.0, kStripHeightPx);
  });
  write_file_atomically(path, bytes);
}

}  // namespace foresight::render
