#pragma once
// Builds the person model (dissertation 6.2) from the scenario's destinations,
// transitions and typical paths, on a compiled map's graph.
//
// * Transitions: the given probabilities; a destination row with none given is
//   uniform over the other destinations. Rows must sum to 1.
// * Given paths (metric polylines) are mapped onto the graph: sampled every
//   quarter cell, each sample's node taken from the cell -> node table, gaps
//   between non-adjacent nodes spliced with the shortest human path.
// * Pairs with a transition probability > 0 and no given path get generated
//   paths: the shortest human path plus up to `max_detours` via-node detours
//   (rules in PathGenerationOptions).
//
// Paths use human-passable edges only: a human-only passage (too narrow for
// the robot) is part of the person's paths. The robot's own routes come from
// the robot distance table, which is separate.
//
// Destination names do not appear here: destinations are indices into
// CompiledMap::destinations, so this library does not depend on the scenario
// loader (preprocess/).
#include <cstdint>
#include <vector>

#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/core/person_model.hpp"

namespace foresight {

struct TransitionInput {
  std::int32_t from = -1;  // index into CompiledMap::destinations
  std::int32_t to = -1;
  double probability = 0.0;
};

struct PathInput {
  std::int32_t from = -1;  // index into CompiledMap::destinations
  std::int32_t to = -1;
  double weight = 1.0;         // > 0
  std::vector<Point2> points;  // metric polyline, at least 2 points
};

struct PersonModelInput {
  std::vector<TransitionInput> transitions;  // at most one per (from, to)
  std::vector<PathInput> paths;
  HumanParameters human;
};

// How paths are generated for destination pairs without a given path.
//
// Candidates: for every node v other than the two destination nodes,
// shortest(from -> v) + shortest(v -> to) over human-passable edges. A
// candidate is kept when it is
//   * no longer than `max_detour_ratio` x the shortest path (metres),
//   * simple (no node twice), and
//   * different enough from the shortest path and from every detour already
//     kept: their overlap is at most `max_shared_fraction`.
// Overlap of two paths A and B: only interior nodes count (the two end nodes
// are always shared). A node of A is shared with B when it lies on B's
// interior or is joined to a node of B's interior by a human-passable edge,
// so that a route one lane over in the same room (a neighbouring node of the
// room's node mesh) counts as the same route; a parallel corridor behind a
// wall does not, as no edge crosses the wall. overlap(A, B) = max(shared
// fraction of A's interior, shared fraction of B's interior); 0 if either
// interior is empty.
// Candidates are tried shortest first (ties: lexicographically smaller node
// sequence), so the detours kept are the shortest substantially different
// ones. No randomness; shortest-path ties are broken by the smaller node id.
struct PathGenerationOptions {
  int max_detours = 2;               // detours per (from, to) pair, >= 0
  double max_detour_ratio = 1.6;     // >= 1
  double max_shared_fraction = 0.6;  // in [0, 1]
  double shortest_weight = 1.0;      // weight of the generated shortest path, > 0
  // Weight of each detour; lower than the shortest path's, so that the person
  // takes the shortest path half of the time with two detours (1 : 0.5 : 0.5).
  double detour_weight = 0.5;  // > 0
};

// The person model: transition D x D, given paths mapped onto the graph (in
// input order), then generated paths by (from, to); `human` copied. With one
// destination its row is all zero (the person stays); with none the model is
// empty.
// Generated paths' `points` are the positions of their nodes; a given path's
// `points` are the polyline, extended by the positions of the nodes spliced
// in before its first or after its last point so that it starts and ends at
// the destination nodes.
// Throws std::invalid_argument (message names the path index or the
// destinations) on a malformed input: an index out of range, a negative
// probability, a self-transition, a row not summing to 1 within 1e-6, a path
// that leaves free space or cannot be joined on human-passable edges, a pair
// with probability > 0 whose destinations are not connected for the person,
// or invalid options.
PersonModel build_person_model(const CompiledMap& map, const PersonModelInput& input,
                               const PathGenerationOptions& options = {});

}  // namespace foresight
