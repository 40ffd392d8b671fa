// CGAL translation unit 2 of 2: visibility polygons with
// Triangular_expansion_visibility_2 on an exact-constructions arrangement
// (EPICK throws Bad_object_cast on rotated scenes; see BUILD-NOTES.md).
#include <CGAL/Arr_landmarks_point_location.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Fuzzy_sphere.h>
#include <CGAL/Kd_tree.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/Search_traits_2.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/Triangular_expansion_visibility_2.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <boost/tuple/tuple.hpp>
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

// The query points in a k-d tree (CGAL Spatial_searching), each with its index.
using IndexedPoint = boost::tuple<Epick::Point_2, std::int32_t>;
using SearchTraits = CGAL::Search_traits_adapter<IndexedPoint, CGAL::Nth_of_tuple_property_map<0, IndexedPoint>,
                                                 CGAL::Search_traits_2<Epick>>;
using PointTree = CGAL::Kd_tree<SearchTraits>;
using RangeQuery = CGAL::Fuzzy_sphere<SearchTraits>;

// For every query point, the indices of the points within range_m (itself
// included), ascending: a ball query in the tree, enlarged by 1e-9 relative,
// so it is a superset of each caller's exact test (which it still applies).
std::vector<std::vector<std::int32_t>> points_in_range(const std::vector<Point2>& points, double range_m) {
  std::vector<IndexedPoint> indexed;
  indexed.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    indexed.emplace_back(Epick::Point_2(points[i].x_m, points[i].y_m), static_cast<std::int32_t>(i));
  }
  std::vector<std::vector<std::int32_t>> out(points.size());
  if (points.empty()) return out;
  PointTree tree(indexed.begin(), indexed.end());
  tree.build();
  const double search_m = range_m * (1.0 + 1e-9) + 1e-9;
  std::vector<IndexedPoint> found;
  for (std::size_t q = 0; q < points.size(); ++q) {
    found.clear();
    tree.search(std::back_inserter(found), RangeQuery(indexed[q], search_m, 0.0));
    for (const IndexedPoint& f : found) out[q].push_back(boost::get<1>(f));
    if (std::find(out[q].begin(), out[q].end(), static_cast<std::int32_t>(q)) == out[q].end()) {
      out[q].push_back(static_cast<std::int32_t>(q));
    }
    std::sort(out[q].begin(), out[q].end());
  }
  return out;
}

}  // namespace

std::vector<NodeVisibility> compute_visibility(const FreeSpaceGeometry& geometry,
                                               const std::vector<Point2>& query_points, double range_m,
                                               const std::vector<char>* interior) {
  std::vector<NodeVisibility> out(query_points.size());
  std::vector<std::vector<std::int32_t>> in_range = points_in_range(query_points, range_m);
  for (std::size_t q = 0; q < query_points.size(); ++q) out[q].in_range = std::move(in_range[q]);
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
    return free_on_left.count(
               {CGAL::to_double(s.x()), CGAL::to_double(s.y()), CGAL::to_double(t.x()), CGAL::to_double(t.y())}) > 0;
  };

  // Triangular expansion works in its own triangulation and uses the face
  // only to assert it is bounded: any free face serves for interior points.
  Arrangement::Face_const_handle some_free_face;
  bool have_free_face = false;
  for (auto f = arr.faces_begin(); f != arr.faces_end() && !have_free_face; ++f) {
    if (is_free_face(f)) {
      some_free_face = f;
      have_free_face = true;
    }
  }
  for (std::size_t q = 0; q < query_points.size(); ++q) {
    const K::Point_2 p(query_points[q].x_m, query_points[q].y_m);
    Arrangement::Face_const_handle face;
    if (have_free_face && interior != nullptr && q < interior->size() && (*interior)[q]) {
      face = some_free_face;
    } else {
      const auto located = locator.locate(p);
      const auto* found = boost::get<Arrangement::Face_const_handle>(&located);
      if (found == nullptr || !is_free_face(*found)) continue;  // on a boundary or inside an obstacle
      face = *found;
    }
    Arrangement region;
    const auto fh = visibility.compute_visibility(p, face, region);
    auto c = fh->outer_ccb();
    const auto first = c;
    std::vector<Epick::Point_2> polygon;
    do {
      const auto& v = c->source()->point();
      out[q].polygon.push_back({CGAL::to_double(v.x()), CGAL::to_double(v.y())});
      polygon.emplace_back(out[q].polygon.back().x_m, out[q].polygon.back().y_m);
    } while (++c != first);
    const Point2& from = query_points[q];
    for (const std::int32_t j : out[q].in_range) {
      const Point2& to = query_points[static_cast<std::size_t>(j)];
      const double dx = to.x_m - from.x_m, dy = to.y_m - from.y_m;
      if (static_cast<std::size_t>(j) != q && dx * dx + dy * dy > range_m * range_m) continue;
      const auto side = CGAL::bounded_side_2(polygon.begin(), polygon.end(), Epick::Point_2(to.x_m, to.y_m), Epick());
      if (static_cast<std::size_t>(j) == q || side != CGAL::ON_UNBOUNDED_SIDE) out[q].visible.push_back(j);
    }
  }
  return out;
}

}  // namespace foresight::detail
