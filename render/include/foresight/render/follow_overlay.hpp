#pragma once
// What a following episode adds to the belief overlay (`render
// --follow-episode`, Fig. 12/17): the person's walk, where they were lost
// (last seen) and where they were seen again.
#include <cstddef>
#include <vector>

#include "foresight/render/cairo_fwd.hpp"
#include "foresight/render/geometry.hpp"
#include "foresight/runtime/core/point2.hpp"

namespace foresight::render {

struct FollowTrail {
  std::vector<Point2> person_path;    // the person's walk; empty: not drawn
  std::vector<Point2> lost_at;        // where the person was last seen before a loss (a cross)
  std::vector<Point2> seen_again_at;  // where they were detected again after it (a ring)
};

// Where the person went out of view and came back into it, along a walk:
// `person[i]` and `visible[i]` per step. A loss is marked where they were
// last seen; a detection after a loss where they were seen again.
struct SightChange {
  std::size_t step = 0;  // the first step out of view, or the step seen again
  bool lost = false;     // true: a loss; false: seen again (or `first`)
  bool first = false;    // the first detection of the walk (not "seen again")
  Point2 at;
};
std::vector<SightChange> sight_changes(const std::vector<Point2>& person, const std::vector<bool>& visible);

// The trail of a walk: the whole walk, its losses and its reacquisitions (sight_changes()).
FollowTrail follow_trail(const std::vector<Point2>& person, const std::vector<bool>& visible);

// The walk as a line, under the plan's route and the node values.
void draw_person_path(cairo_t* cr, const RenderGeometry& geo, const FollowTrail& trail);

// The loss and re-detection markers, over the node values.
void draw_trail_events(cairo_t* cr, const RenderGeometry& geo, const FollowTrail& trail);

}  // namespace foresight::render
