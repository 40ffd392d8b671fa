// CGAL translation unit 1 of 2: boundary simplification and medial axis.
// Kept apart from visibility_cgal.cpp because each CGAL TU costs ~20 s and
// ~1.5 GB to compile.
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_plus_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyline_simplification_2/simplify.h>
#include <CGAL/Segment_Delaunay_graph_2.h>
#include <CGAL/Segment_Delaunay_graph_filtered_traits_2.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <string_view>
#include <tuple>

#include "free_space_geometry.hpp"

namespace foresight::detail {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
namespace PS = CGAL::Polyline_simplification_2;
using Vb = PS::Vertex_base_2<K>;
using Fb = CGAL::Constrained_triangulation_face_base_2<K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;
using Ct = CGAL::Constrained_triangulation_plus_2<Cdt>;

using SdgTraits = CGAL::Segment_Delaunay_graph_filtered_traits_without_intersections_2<K>;
using Sdg = CGAL::Segment_Delaunay_graph_2<SdgTraits>;

// CGAL's squared-distance cost plus a tie-breaker that depends only on the
// vertex position. Pixel staircases give thousands of exactly equal costs,
// and the simplifier's queue would otherwise resolve those ties by memory
// address, so two compiles of one map in one process could differ. The
// perturbation (1e-9 of the threshold at most) never reorders unequal costs.
class DeterministicSquaredDistanceCost {
 public:
  explicit DeterministicSquaredDistanceCost(double threshold) : scale_(1e-9 * threshold) {}

  boost::optional<double> operator()(const Ct& ct, Ct::Vertices_in_constraint_iterator vertex) const {
    const boost::optional<double> cost = PS::Squared_distance_cost()(ct, vertex);
    if (!cost) return cost;
    const auto& p = (*vertex)->point();
    const double xy[2] = {p.x(), p.y()};
    std::uint64_t h = 0xcbf29ce484222325ULL;  // FNV-1a over the coordinates' bits
    for (unsigned char byte : std::string_view(reinterpret_cast<const char*>(xy), sizeof xy)) {
      h = (h ^ byte) * 0x100000001b3ULL;
    }
    return *cost + scale_ * static_cast<double>(h >> 11) / 9007199254740992.0;
  }

 private:
  double scale_;
};

double signed_area(const Ring& ring) {
  double a = 0.0;
  for (std::size_t i = 0, n = ring.size(); i < n; ++i) {
    const Point2& p = ring[i];
    const Point2& q = ring[(i + 1) % n];
    a += p.x_m * q.y_m - q.x_m * p.y_m;
  }
  return 0.5 * a;
}

}  // namespace

FreeSpaceGeometry simplify_free_space(std::vector<Ring> traced, double tolerance_m) {
  FreeSpaceGeometry out;
  for (const auto& r : traced) out.traced_vertex_count += r.size();
  if (tolerance_m <= 0.0) {
    out.rings = std::move(traced);
    out.simplified_vertex_count = out.traced_vertex_count;
    return out;
  }
  Ct ct;
  std::vector<std::pair<Ct::Constraint_id, bool>> ids;  // constraint, was counter-clockwise
  for (const auto& ring : traced) {
    std::vector<K::Point_2> pts;
    pts.reserve(ring.size());
    for (const auto& p : ring) pts.emplace_back(p.x_m, p.y_m);
    ids.emplace_back(ct.insert_constraint(pts.begin(), pts.end(), /*close=*/true), signed_area(ring) > 0);
  }
  const double threshold = tolerance_m * tolerance_m;
  PS::simplify(ct, DeterministicSquaredDistanceCost(threshold), PS::Stop_above_cost_threshold(threshold));
  for (const auto& [cid, ccw] : ids) {
    Ring ring;
    for (auto v = ct.vertices_in_constraint_begin(cid); v != ct.vertices_in_constraint_end(cid); ++v) {
      ring.push_back({(*v)->point().x(), (*v)->point().y()});
    }
    if (ring.size() > 1 && ring.front().x_m == ring.back().x_m && ring.front().y_m == ring.back().y_m) {
      ring.pop_back();
    }
    if (ring.size() < 3) continue;
    // Keep the traced orientation (free space on the left).
    if ((signed_area(ring) > 0) != ccw) std::reverse(ring.begin(), ring.end());
    out.simplified_vertex_count += ring.size();
    out.rings.push_back(std::move(ring));
  }
  return out;
}

std::vector<SkeletonSegment> medial_axis(const FreeSpaceGeometry& geometry, const OccupancyGrid& grid,
                                         const FreeComponents& components) {
  std::vector<K::Point_2> points;
  std::vector<std::pair<std::size_t, std::size_t>> segments;
  std::map<std::pair<double, double>, std::size_t> point_index;  // rings may share pinch corners
  auto index_of = [&](const Point2& p) {
    auto [it, inserted] = point_index.try_emplace({p.x_m, p.y_m}, points.size());
    if (inserted) points.emplace_back(p.x_m, p.y_m);
    return it->second;
  };
  for (const auto& ring : geometry.rings) {
    for (std::size_t i = 0, n = ring.size(); i < n; ++i) {
      const std::size_t a = index_of(ring[i]), b = index_of(ring[(i + 1) % n]);
      if (a != b) segments.emplace_back(a, b);
    }
  }
  Sdg sdg;
  sdg.insert_segments(points, segments.begin(), segments.end());

  auto inside = [&](const K::Point_2& p) {
    const int x = grid.world_to_cell_x(p.x()), y = grid.world_to_cell_y(p.y());
    return grid.in_bounds(x, y) && components.kept(grid.index(x, y));
  };
  auto same_point = [](const K::Point_2& a, const K::Point_2& b) { return a == b; };
  // True when the Voronoi edge between sites s and t runs into the boundary.
  auto touches_boundary = [&](const Sdg::Site_2& s, const Sdg::Site_2& t) {
    if (s.is_point() && t.is_point()) return false;
    if (s.is_segment() && t.is_segment()) {
      const auto a = s.segment(), b = t.segment();
      return same_point(a.source(), b.source()) || same_point(a.source(), b.target()) ||
             same_point(a.target(), b.source()) || same_point(a.target(), b.target());
    }
    const auto& pt = s.is_point() ? s : t;
    const auto& seg = s.is_point() ? t : s;
    const auto sg = seg.segment();
    return same_point(pt.point(), sg.source()) || same_point(pt.point(), sg.target());
  };

  std::vector<SkeletonSegment> out;
  const double step = grid.resolution_m;
  auto emit = [&](const K::Point_2& a, const K::Point_2& b) {
    const K::Point_2 mid((a.x() + b.x()) / 2, (a.y() + b.y()) / 2);
    if (inside(a) && inside(b) && inside(mid)) out.push_back({{a.x(), a.y()}, {b.x(), b.y()}});
  };
  for (auto e = sdg.finite_edges_begin(); e != sdg.finite_edges_end(); ++e) {
    const auto f = e->first;
    const int i = e->second;
    const auto v1 = f->vertex(sdg.cw(i)), v2 = f->vertex(sdg.ccw(i));
    if (sdg.is_infinite(v1) || sdg.is_infinite(v2)) continue;
    if (touches_boundary(v1->site(), v2->site())) continue;
    if (sdg.is_infinite(f) || sdg.is_infinite(f->neighbor(i))) continue;  // unbounded: outside the map
    // The Voronoi edge runs between the Voronoi vertices of its two faces.
    const K::Point_2 a = sdg.primal(f), b = sdg.primal(f->neighbor(i));
    const CGAL::Object o = sdg.primal(*e);
    CGAL::Parabola_segment_2<SdgTraits> ps;
    if (!CGAL::assign(ps, o)) {
      emit(a, b);
      continue;
    }
    // Parabolic arc (a reflex corner against a wall): points equidistant from
    // the focus and the directrix, sampled about once per cell along the arc.
    const K::Point_2 focus = ps.center();
    const K::Line_2 directrix = ps.line();
    const K::Point_2 qa = directrix.projection(a), qb = directrix.projection(b);
    const double fd = std::sqrt(CGAL::to_double(CGAL::squared_distance(focus, directrix)));
    const K::Vector_2 normal = (focus - directrix.projection(focus)) / (fd > 0 ? fd : 1.0);
    const double chord = std::sqrt(CGAL::to_double(CGAL::squared_distance(a, b)));
    const int pieces = std::clamp(static_cast<int>(std::ceil(chord / step)), 1, 1000);
    K::Point_2 previous = a;
    for (int k = 1; k <= pieces; ++k) {
      K::Point_2 next = b;
      if (k < pieces && fd > 0) {
        const double t = static_cast<double>(k) / pieces;
        const K::Point_2 q = qa + t * (qb - qa);
        const double h = CGAL::to_double(CGAL::squared_distance(q, focus)) / (2.0 * fd);
        next = q + h * normal;
      }
      emit(previous, next);
      previous = next;
    }
  }
  // The Voronoi edges come out in the triangulation's storage order; snap to
  // a 1 nm grid and sort, so the graph built from them never depends on it.
  auto snap = [](double v) { return std::round(v * 1e9) / 1e9; };
  auto key = [](const SkeletonSegment& s) { return std::make_tuple(s.a.x_m, s.a.y_m, s.b.x_m, s.b.y_m); };
  for (auto& seg : out) {
    seg.a = {snap(seg.a.x_m), snap(seg.a.y_m)};
    seg.b = {snap(seg.b.x_m), snap(seg.b.y_m)};
    if (std::make_pair(seg.b.x_m, seg.b.y_m) < std::make_pair(seg.a.x_m, seg.a.y_m)) std::swap(seg.a, seg.b);
  }
  std::sort(out.begin(), out.end(), [&](const auto& l, const auto& r) { return key(l) < key(r); });
  out.erase(std::unique(out.begin(), out.end(), [&](const auto& l, const auto& r) { return key(l) == key(r); }),
            out.end());
  return out;
}

}  // namespace foresight::detail
