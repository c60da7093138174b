#pragma once
// Colours of the lab. The four CCC regions use the Okabe-Ito palette (distinct under the
// common colour-vision deficiencies); every layer takes its colour from here.

#include <cstddef>
#include <string>

namespace vtp {

struct Color {
  double r = 1.0;
  double g = 1.0;
  double b = 1.0;
};

// From 0xRRGGBB.
constexpr Color rgb(unsigned hex) {
  return {((hex >> 16) & 0xFF) / 255.0, ((hex >> 8) & 0xFF) / 255.0, (hex & 0xFF) / 255.0};
}

namespace palette {
inline constexpr Color kRegion[5] = {
    rgb(0xBBBBBB),  // 0: the whole volume (non-overlapping disks use region 1)
    rgb(0x56B4E9),  // 1: sky blue, holds the central axis
    rgb(0xE69F00),  // 2: orange, behind D1
    rgb(0x009E73),  // 3: bluish green, opposite region 1
    rgb(0xCC79A7),  // 4: reddish purple, behind D2
};
inline constexpr Color kBall = rgb(0xD55E00);     // vermillion
inline constexpr Color kParent = rgb(0x9AA3AD);   // grey wireframe
inline constexpr Color kDisk = rgb(0xF2F2F2);     // portal rims
inline constexpr Color kFrustum = rgb(0xA8A8C0);  // shadow: neutral grey-violet
inline constexpr Color kFocus = rgb(0xFFFFFF);
inline constexpr Color kHighlight = rgb(0xF0E442);  // yellow: the current thesis step
inline constexpr Color kPastStep = rgb(0x8A8A6A);   // earlier steps' points, muted
inline constexpr Color kSegment = rgb(0xFFFFFF);    // node-to-node segment
inline constexpr Color kCovered = rgb(0xF0E442);    // covered part of a segment
inline constexpr Color kText = rgb(0xF0F0F0);
inline constexpr Color kHit = rgb(0xFF8C69);
inline constexpr Color kMiss = rgb(0x8FD19E);
inline constexpr Color kMesh = rgb(0x8C9096);      // scene geometry, flat grey
inline constexpr Color kMeshBack = rgb(0x5A5E66);  // its back faces, darker
inline constexpr Color kMeshEdge = rgb(0x33363C);  // its creases and borders
inline constexpr Color kDomain = rgb(0xC8C8C8);    // sampling domain box
inline constexpr Color kPortal = rgb(0x56B4E9);    // portal disks, sky blue
inline constexpr Color kNode = rgb(0xF2F2F2);      // graph nodes
inline constexpr Color kBackgroundTop = rgb(0x2B3038);
inline constexpr Color kBackgroundBottom = rgb(0x14161A);
}  // namespace palette

// "#rrggbb", for Qt rich text.
std::string hexName(const Color& c);

// Sequential colour maps (perceptually uniform, readable under colour-vision
// deficiencies), sampled at t in [0, 1] (clamped) by linear interpolation of their
// published control points.
Color viridis(double t);  // visibility: dark purple (0) to yellow (1)
Color plasma(double t);   // sphere radius: deep blue (small) to yellow (large)

// Colours for connected components by rank (0: the largest): the four largest in four
// Okabe-Ito colours (no yellow, which marks the current step), every smaller one in one
// colour of its own, the legend's "N more components" (cycling had drawn the eighth in the
// largest's sky blue: willowgarage's pockets looked part of the building's component).
inline constexpr std::size_t kNamedComponents = 4;
Color componentColor(std::size_t rank);

}  // namespace vtp
