#include "foresight/render/known_plot.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "foresight/render/color.hpp"
#include "foresight/render/encoding.hpp"
#include "foresight/render/text.hpp"
#include "foresight/runtime/core/artifact.hpp"
#include "foresight/runtime/core/math.hpp"

namespace foresight {

namespace {

using render::hex;
using render::Rgb;
using render::set_color;
using render::set_font;

constexpr double kScale = 120.0;  // px per metre
constexpr double kPad = 14.0;
constexpr double kTitleH = 26.0;
constexpr double kCaptionH = 48.0;

struct Panel {
  double left = 0.0, top = 0.0;
  const OccupancyGrid* map = nullptr;
  double x(double x_m) const { return left + (x_m - map->origin_x_m) * kScale; }
  double y(double y_m) const { return top + (map->origin_y_m + map->height_m() - y_m) * kScale; }
};

void draw_map(cairo_t* cr, const Panel& p, const KnownEpisodePicture& pic) {
  const OccupancyGrid& m = pic.map;
  set_color(cr, hex(0xffffff));
  cairo_rectangle(cr, p.left, p.top, m.width_m() * kScale, m.height_m() * kScale);
  cairo_fill(cr);
  set_color(cr, hex(0x505050));
  for (int y = 0; y < m.height_cells; ++y) {  // runs of non-free cells per row keep the SVG small
    int x = 0;
    while (x < m.width_cells) {
      if (m.is_free(x, y)) {
        ++x;
        continue;
      }
      int end = x;
      while (end < m.width_cells && !m.is_free(end, y)) ++end;
      const double x0 = m.origin_x_m + x * m.resolution_m, y1 = m.origin_y_m + (y + 1) * m.resolution_m;
      cairo_rectangle(cr, p.x(x0), p.y(y1), (end - x) * m.resolution_m * kScale, m.resolution_m * kScale + 0.5);
      x = end;
    }
  }
  cairo_fill(cr);
  set_color(cr, hex(0xb0b0b0));
  cairo_set_line_width(cr, 0.8);
  for (double gx = m.origin_x_m; gx <= m.origin_x_m + m.width_m() + 1e-9; gx += pic.cell_m) {
    cairo_move_to(cr, p.x(gx), p.y(m.origin_y_m));
    cairo_line_to(cr, p.x(gx), p.y(m.origin_y_m + m.height_m()));
  }
  for (double gy = m.origin_y_m; gy <= m.origin_y_m + m.height_m() + 1e-9; gy += pic.cell_m) {
    cairo_move_to(cr, p.x(m.origin_x_m), p.y(gy));
    cairo_line_to(cr, p.x(m.origin_x_m + m.width_m()), p.y(gy));
  }
  cairo_stroke(cr);
  cairo_save(cr);
  cairo_rectangle(cr, p.left, p.top, m.width_m() * kScale, m.height_m() * kScale);
  cairo_clip(cr);
  for (std::size_t i = 0; i < pic.locations.size(); ++i) {
    const Point2 c = pic.locations[i].second;
    const bool dest = static_cast<int>(i) == pic.destination;
    set_color(cr, hex(dest ? 0x2e7d32 : 0x9e9e9e), 0.35);
    cairo_arc(cr, p.x(c.x_m), p.y(c.y_m), 1.2 * kScale * (dest ? 1.0 : 0.0) + 9.0, 0, kTwoPi);
    cairo_fill(cr);
    set_color(cr, hex(dest ? 0x1b5e20 : 0x424242));
    set_font(cr, 12.0, dest);
    cairo_move_to(cr, p.x(c.x_m) + 10.0, p.y(c.y_m) - 10.0);
    cairo_show_text(cr, pic.locations[i].first.c_str());
  }
  cairo_restore(cr);
}

void draw_path(cairo_t* cr, const Panel& p, const std::vector<Point2>& pts, std::size_t last, Rgb colour, double width,
               bool dashed, double dot) {
  if (pts.empty()) return;
  last = std::min(last, pts.size() - 1);
  set_color(cr, colour);
  cairo_set_line_width(cr, width);
  const double dash[] = {6.0, 4.0};
  cairo_set_dash(cr, dash, dashed ? 2 : 0, 0.0);
  cairo_move_to(cr, p.x(pts[0].x_m), p.y(pts[0].y_m));
  for (std::size_t i = 1; i <= last; ++i) cairo_line_to(cr, p.x(pts[i].x_m), p.y(pts[i].y_m));
  cairo_stroke(cr);
  cairo_set_dash(cr, dash, 0, 0.0);
  if (dot <= 0.0) return;
  for (std::size_t i = 0; i <= last; ++i) {
    // Steps spent on the same spot grow the dot: waiting shows as a big disc.
    std::size_t same = 0;
    while (i + same + 1 <= last &&
           std::hypot(pts[i + same + 1].x_m - pts[i].x_m, pts[i + same + 1].y_m - pts[i].y_m) < 1e-9)
      ++same;
    cairo_arc(cr, p.x(pts[i].x_m), p.y(pts[i].y_m), dot + 1.6 * static_cast<double>(same), 0, kTwoPi);
    cairo_fill(cr);
    i += same;
  }
}

void draw_panel(cairo_t* cr, const Panel& p, const KnownEpisodePicture& pic, std::size_t last,
                const std::string& title) {
  set_color(cr, hex(0x202020));
  set_font(cr, 14.0, true);
  cairo_move_to(cr, p.left, p.top - 8.0);
  cairo_show_text(cr, title.c_str());
  draw_map(cr, p, pic);
  draw_path(cr, p, pic.direct, last, hex(0x9e9e9e), 2.0, true, 0.0);
  draw_path(cr, p, pic.person, last, hex(0x1e88e5), 2.0, false, 3.0);
  draw_path(cr, p, pic.robot, last, hex(0xd32f2f), 3.0, false, 4.5);
  // Current positions.
  const Point2 h = pic.person[std::min(last, pic.person.size() - 1)];
  const Point2 r = pic.robot[std::min(last, pic.robot.size() - 1)];
  set_color(cr, hex(0x0d47a1));
  cairo_arc(cr, p.x(h.x_m), p.y(h.y_m), 0.2 * kScale, 0, kTwoPi);
  cairo_stroke(cr);
  set_color(cr, hex(0xb71c1c));
  cairo_arc(cr, p.x(r.x_m), p.y(r.y_m), 0.225 * kScale, 0, kTwoPi);
  cairo_stroke(cr);
}

void draw(cairo_t* cr, const KnownEpisodePicture& pic, double w, double h) {
  set_color(cr, hex(0xffffff));
  cairo_rectangle(cr, 0, 0, w, h);
  cairo_fill(cr);
  const double pw = pic.map.width_m() * kScale;
  Panel a{kPad, kPad + kTitleH, &pic.map};
  Panel b{2.0 * kPad + pw, kPad + kTitleH, &pic.map};
  draw_panel(cr, a, pic, static_cast<std::size_t>(pic.split_step), pic.title_a);
  draw_panel(cr, b, pic, pic.person.size() + pic.robot.size(), pic.title_b);
  set_color(cr, hex(0x404040));
  set_font(cr, 11.0, false);
  const double y0 = kPad + kTitleH + pic.map.height_m() * kScale + 18.0;
  cairo_move_to(cr, kPad, y0);
  cairo_show_text(cr,
                  "blue: person (a dot per step)   red: learned robot (bigger disc = more steps waited there)   "
                  "dashed grey: direct following   green: the person's destination (1.2 m)");
  cairo_move_to(cr, kPad, y0 + 16.0);
  cairo_show_text(cr, pic.caption.c_str());
}

}  // namespace

void render_known_episode(const KnownEpisodePicture& pic, const std::string& path) {
  if (pic.map.cell_count() == 0 || pic.person.empty() || pic.robot.empty()) {
    throw std::invalid_argument("episode picture: empty map or trajectory");
  }
  if (pic.split_step < 0) throw std::invalid_argument("episode picture: negative split step");
  const render::ImageFormat format = render::image_format_for(path);
  const double w = 3.0 * kPad + 2.0 * pic.map.width_m() * kScale;
  const double h = kPad + kTitleH + pic.map.height_m() * kScale + kCaptionH;
  const std::string bytes =
      render::encode_image(static_cast<int>(w), static_cast<int>(h), format, [&](cairo_t* cr) { draw(cr, pic, w, h); });
  write_file_atomically(path, bytes);
}

}  // namespace foresight
