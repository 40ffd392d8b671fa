#pragma once
// The map pictures' colours, in one place so that the layers, the overlays
// and the legend's swatches cannot drift apart.
#include <cstddef>
#include <cstdint>
#include <string>

#include "foresight/render/color.hpp"
#include "foresight/runtime/core/compiled_map.hpp"

namespace foresight::render {

// Grid cells, as grey levels (the grid is painted as an RGB24 image).
constexpr std::uint8_t kFreeGrey = 0xff;
constexpr std::uint8_t kOccupiedGrey = 0x3c;
constexpr std::uint8_t kUnknownGrey = 0xd4;
constexpr Rgb kColorUnknownHatch = hex(0xb4b4b4);
constexpr Rgb kColorOutline = hex(0x1e5bd8);  // free-space boundary

// Edges by passability.
constexpr Rgb kColorRobotEdge = hex(0x7d9a86);         // green-grey
constexpr Rgb kColorHumanOnlyEdge = hex(0xff8c00);     // orange, as in the dissertation's Fig. 13/19
constexpr Rgb kColorImpassableEdge = hex(0xe53935);    // dotted red
constexpr Rgb kColorShapeBlockedEdge = hex(0x6a1b9a);  // violet dashes: too awkward for the footprint's shape

// Nodes by kind.
constexpr Rgb kColorCorridor = hex(0x455a64);
constexpr Rgb kColorJunction = hex(0x8e24aa);
constexpr Rgb kColorRoom = hex(0x00897b);
constexpr Rgb kColorDestination = hex(0xc62828);

// The focus node's view.
constexpr Rgb kColorVisibilityFill = hex(0xffd600);
constexpr Rgb kColorVisibilityLine = hex(0xc9a400);
constexpr Rgb kColorVisibleRing = hex(0xb8860b);  // O_k
constexpr Rgb kColorFov = hex(0x0091ea);          // FOV cone and FOV set (blue: never mixes to orange)
constexpr Rgb kColorFocus = hex(0x000000);

// Text and frames.
constexpr Rgb kColorText = hex(0x202020);
constexpr Rgb kColorIdText = hex(0x505a60);
constexpr Rgb kColorSubtitle = hex(0x01579b);
constexpr Rgb kColorFrame = hex(0x9e9e9e);       // map border, legend box
constexpr Rgb kColorSwatchLine = hex(0x808080);  // swatch outlines
constexpr Rgb kColorLegendFill = hex(0xf7f7f7);
constexpr Rgb kColorWhite = hex(0xffffff);

// Overlays: a search or following moment, a route.
constexpr Rgb kColorRobot = hex(0x0d47a1);   // robot and its FOV
constexpr Rgb kColorPerson = hex(0xd81b60);  // the (hidden) person
constexpr Rgb kColorGoal = hex(0x000000);    // selected search location
constexpr Rgb kColorRoute = hex(0x1565c0);
constexpr Rgb kColorFootprint = hex(0x00838f);  // the body along a route
constexpr Rgb kColorNoValue = hex(0x9e9e9e);
constexpr Rgb kColorValueEdge = hex(0x5d4037);  // outline of a coloured value dot
constexpr Rgb kColorLost = hex(0xb71c1c);       // following: the person lost here
constexpr Rgb kColorSeenAgain = hex(0x2e7d32);  // and seen again here

// A team episode's robots (render --team-episode), one colour each, cycled:
// none of them the belief scale's yellow-red, the person's magenta or the goal's black.
constexpr Rgb kTeamRobotColors[] = {hex(0x1e88e5), hex(0x2e7d32), hex(0x5e35b1),
                                    hex(0x00838f), hex(0x6d4c41), hex(0x37474f)};
constexpr std::size_t kTeamRobotColorCount = sizeof kTeamRobotColors / sizeof kTeamRobotColors[0];

// A follow policy's actions (the viewer's policy view): wait, a 360°
// observation, and the moves to a robot node's neighbours, cycled; none of
// them the person's magenta.
constexpr Rgb kColorWaitAction = hex(0x9e9e9e);
constexpr Rgb kColorObserveAction = hex(0x0091ea);
constexpr Rgb kMoveActionColors[] = {hex(0x43a047), hex(0xf4511e), hex(0x5e35b1), hex(0xfdd835),
                                     hex(0x6d4c41), hex(0x00acc1), hex(0xc0ca33), hex(0x3949ab)};

// Islands (human-graph components other than the largest), one colour each,
// cycled: distinct from the node-kind colours and from each other.
constexpr Rgb kIslandColors[] = {hex(0xd81b60), hex(0x1e88e5), hex(0xfdd835), hex(0x43a047), hex(0xf4511e),
                                 hex(0x5e35b1), hex(0x00acc1), hex(0x6d4c41), hex(0xc0ca33), hex(0x3949ab)};
constexpr std::size_t kIslandColorCount = sizeof kIslandColors / sizeof kIslandColors[0];

Rgb kind_color(NodeKind kind);

// The stops of scale_color(), from 0 to 1 (the viewer page interpolates the same ones).
constexpr Rgb kScaleStops[] = {hex(0xffffcc), hex(0xfed976), hex(0xfd8d3c), hex(0xe31a1c), hex(0x800026)};
constexpr std::size_t kScaleStopCount = sizeof kScaleStops / sizeof kScaleStops[0];

// A value in [0, 1] (clamped; NaN: 0) on the belief overlay's sequential
// scale, light yellow -> orange -> dark red (ColorBrewer YlOrRd-like).
Rgb scale_color(double fraction);

// A search method's colour in the finding charts (find-plot's bars, its
// --compute points): greedy, one-step, limited, full; anything else (pomcp) violet.
Rgb search_method_color(const std::string& method);

}  // namespace foresight::render
