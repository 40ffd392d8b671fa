// CGAL translation unit 2 of 2: visibility polygons with
// Triangular_expansion_visibility_2 on an exact-constructions arrangement
// (EPICK throws Bad_object_cast on rotated scenes; see BUILD-NOTES.md).
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arr_landmarks_point_location.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/Triangular_expansion_visibility_2.h>

#include <set>
#include <tuple>

#include "free_space_geometry.hpp"

namespace foresight::detail {
namespace {

using K = CGAL::Exact_predicates_exact_constructions_kernel;
using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;  // for point-in-polygon on the copied polygon
using Traits = CGAL::Arr_segment_traits_2<K>;
using Arrangement = CGAL::Arrangement_2<Traits>;
using Visibility = CGAL::Triangular_expansion_visibility_2<Arrangement, CGAL::Tag_true>;
// Landmarks rather than the trapezoidal map: deterministic, and CGAL 5.5's
// Trapezoidal_decomposition_2 reads an uninitialised bool that UBSan reports.
using PointLocation = CGAL::Arr_landmarks_point_location<Arrangement>;
using DirectedSegment = std::tuple<double, double, double, double>;

}  // namespace

std::vector<NodeVisibility> compute_visibility(const FreeSpaceGeometry& geometry,
                                               const std::vector<Point2>& query_points, double range_m) {
  std::vector<NodeVisibility> out(query_points.size());
  std::vector<Traits::Segment_2> segments;
  std::set<DirectedSegment> free_on_left;  // ring segments, directed with free space on the left
  for (const auto& ring : geometry.rings) {
    for (std::size_t i = 0, n = ring.size(); i < n; ++i) {
      const Point2& a = ring[i];
      const Point2& b = ring[(i + 1) % n];
      if (a.x_m == b.x_m && a.y_m == b.y_m) continue;
      segments.emplace_back(K::Point_2(a.x_m, a.y_m), K::Point_2(b.x_m, b.y_m));
      free_on_left.insert({a.x_m, a.y_m, b.x_m, b.y_m});
    }
  }
  if (segments.empty()) return out;
  Arrangement arr;
  CGAL::insert_non_intersecting_curves(arr, segments.begin(), segments.end());
  PointLocation locator(arr);
  Visibility visibility(arr);  // builds its triangulation once for all queries

  // A bounded face is free space if its outer boundary runs along ring
  // segments in their own direction (faces lie left of their outer CCB).
  auto is_free_face = [&](Arrangement::Face_const_handle f) {
    if (f->is_unbounded() || !f->has_outer_ccb()) return false;
    const auto h = f->outer_ccb();
    const auto& s = h->source()->point();
    const auto& t = h->target()->point();
    return free_on_left.count({CGAL::to_double(s.x()), CGAL::to_double(s.y()), CGAL::to_double(t.x()),
                               CGAL::to_double(t.y())}) > 0;
  };

  for (std::size_t q = 0; q < query_points.size(); ++q) {
    const K::Point_2 p(query_points[q].x_m, query_points[q].y_m);
    const auto located = locator.locate(p);
    const auto* face = boost::get<Arrangement::Face_const_handle>(&located);
    if (face == nullptr || !is_free_face(*face)) continue;  // on a boundary or inside an obstacle
    Arrangement region;
    const auto fh = visibility.compute_visibility(p, *face, region);
    auto c = fh->outer_ccb();
    const auto first = c;
    std::vector<Epick::Point_2> polygon;
    do {
      const auto& v = c->source()->point();
      out[q].polygon.push_back({CGAL::to_double(v.x()), CGAL::to_double(v.y())});
      polygon.emplace_back(out[q].polygon.back().x_m, out[q].polygon.back().y_m);
    } while (++c != first);
    const Point2& from = query_points[q];
    for (std::size_t j = 0; j < query_points.size(); ++j) {
      const Point2& to = query_points[j];
      const double dx = to.x_m - from.x_m, dy = to.y_m - from.y_m;
      if (j != q && dx * dx + dy * dy > range_m * range_m) continue;
      const auto side = CGAL::bounded_side_2(polygon.begin(), polygon.end(), Epick::Point_2(to.x_m, to.y_m), Epick());
      if (j == q || side != CGAL::ON_UNBOUNDED_SIDE) out[q].visible.push_back(static_cast<std::int32_t>(j));
    }
  }
  return out;
}

}  // namespace foresight::detail
