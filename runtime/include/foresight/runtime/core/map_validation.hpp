#pragma once
// The consistency rules of a compiled map, in one place (docs/design.md,
// "Contracts"): table sizes match the graph, every id is in range, edges and
// their paths agree, the person model fits the map. load_artifact() runs them
// on every file it reads and CompiledMap::from_parts() on every map built by
// hand, so the HMM, the particle filter and the selectors can rely on them.
#include <stdexcept>
#include <string>

#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/core/person_model.hpp"

namespace foresight {

// An invariant of the compiled map is broken; the message names the rule.
// An invalid_argument, so callers that handed the map in see a usage error.
class MapInvariantError : public std::invalid_argument {
 public:
  explicit MapInvariantError(const std::string& rule) : std::invalid_argument("compiled map: " + rule), rule_(rule) {}
  const std::string& rule() const { return rule_; }  // without the "compiled map: " prefix

 private:
  std::string rule_;
};

// Throws MapInvariantError. Optional parts may be empty (hand-built maps):
// the grid with its cell -> node table, components, visibility polygons, FOV
// sets, edge routes, edge paths, distance tables, the person model. Present
// parts must match the graph.
void validate(const CompiledMap& map);

// The person model against the map's graph and destinations: D x D finite
// non-negative transitions; typical paths between existing destinations, with
// finite non-negative weights, starting and ending at their destinations'
// nodes, consecutive distinct nodes joined by a human-passable edge. Throws
// MapInvariantError. (A model other than map.person, e.g. a uniform-transition
// baseline, is checked by the same rules.)
void validate_person_model(const CompiledMap& map, const PersonModel& person);

}  // namespace foresight
