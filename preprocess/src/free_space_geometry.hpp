#pragma once
// Free space as polygons (boundary rings) and its medial axis. Private to
// preprocess; CGAL types never leave the two *_cgal.cpp files.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "foresight/preprocess/free_components.hpp"
#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/core/occupancy_grid.hpp"

namespace foresight::detail {

using Ring = std::vector<Point2>;  // closed (last != first); free space on the left

struct FreeSpaceGeometry {
  std::vector<Ring> rings;  // outer boundaries counter-clockwise, holes clockwise
  std::size_t traced_vertex_count = 0;
  std::size_t simplified_vertex_count = 0;
};

struct SkeletonSegment {
  Point2 a, b;
};

// Traces the pixel boundaries of the kept free components (no CGAL), with
// collinear vertices merged. Pinch points (free cells touching only at a
// corner) are split, matching 4-connectivity.
std::vector<Ring> trace_free_space_rings(const OccupancyGrid& grid, const FreeComponents& components);

// Simplifies all rings together with CGAL Polyline_simplification_2 on a
// constrained triangulation, so rings never come to cross each other.
FreeSpaceGeometry simplify_free_space(std::vector<Ring> traced, double tolerance_m);

// Medial axis of the free space from CGAL's segment Delaunay graph: the
// Voronoi edges of the boundary segments that run inside kept free cells,
// without the branches that run into the boundary (edges between a segment
// and its own endpoint, or between two segments meeting at a corner).
// Parabolic arcs come back as short straight pieces.
std::vector<SkeletonSegment> medial_axis(const FreeSpaceGeometry& geometry, const OccupancyGrid& grid,
                                         const FreeComponents& components);

struct NodeVisibility {
  std::vector<Point2> polygon;        // empty when the point is not inside a free face
  std::vector<std::int32_t> visible;  // indices of query points inside the polygon within range
  // The query points within range (this one included; a hair more, never
  // less), ascending, from a k-d tree: the candidates for `visible`, and for
  // grid rays where `polygon` is empty.
  std::vector<std::int32_t> in_range;
};

// Visibility of each query point with CGAL's Triangular_expansion_visibility_2
// on the arrangement of the rings (EPECK): its polygon and which other query
// points lie inside it (CGAL::bounded_side_2; the boundary counts as inside)
// no farther than `range_m`.
//
// `interior` (optional, one flag per query point): 1 where the caller knows
// the point lies inside free space, farther from every ring than the
// simplification moved it; point location (which walks the face's boundary,
// one ring of thousands of edges on a building floor) is skipped there.
// Elsewhere the arrangement decides, and a point outside every free face
// gets no polygon.
std::vector<NodeVisibility> compute_visibility(const FreeSpaceGeometry& geometry,
                                               const std::vector<Point2>& query_points, double range_m,
                                               const std::vector<char>* interior = nullptr);

}  // namespace foresight::detail
