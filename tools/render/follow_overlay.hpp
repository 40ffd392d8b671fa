#pragma once
// What a following episode adds to the belief overlay (`render
// --follow-episode`, Fig. 12/17): the person's walk, where they were lost
// (last seen) and where they were seen again.
#include <vector>

#include "foresight/runtime/core/point2.hpp"
#include "render/cairo_fwd.hpp"
#include "render/geometry.hpp"

namespace foresight::render {

struct FollowTrail {
  std::vector<Point2> person_path;    // the person's walk; empty: not drawn
  std::vector<Point2> lost_at;        // where the person was last seen before a loss (a cross)
  std::vector<Point2> seen_again_at;  // where they were detected again after it (a ring)
};

// The walk as a line, under the plan's route and the node values.
void draw_person_path(cairo_t* cr, const RenderGeometry& geo, const FollowTrail& trail);

// The loss and re-detection markers, over the node values.
void draw_trail_events(cairo_t* cr, const RenderGeometry& geo, const FollowTrail& trail);

}  // namespace foresight::render
