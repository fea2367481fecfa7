#pragma once
// What pictures draw over the particles or the cells (render/frame_renderer, render/field_map):
// the analytic walls where they stand, and outlines of bodies (the tools, which a field map
// would otherwise show only as empty cells, and the bodies an output names, e.g. the object in
// the paper's Fig. 7). Plain values in box coordinates, so that a picture needs no System.
//
// An outline is the convex hull of a body's particle centres in the x-y plane (2D runs only: a
// 3D body has no one outline in a slice), counter-clockwise; a body whose particles cross a
// periodic face is drawn as its wrapped hull, which then spans the box.
#include <array>
#include <string>
#include <vector>

#include "macromd/core/system.hpp"
#include "macromd/core/wall.hpp"

namespace macromd {

struct WallMark {
  int axis = 0;
  double position = 0.0;
  WallSide side = WallSide::kBoth;  // which side holds the material (kLo: coordinates above)
};

struct Outline {
  std::string name;  // the body's group
  bool tool = false;
  std::vector<std::array<double, 2>> hull;
};

struct Overlays {
  std::vector<WallMark> walls;
  std::vector<Outline> outlines;
  [[nodiscard]] bool empty() const { return walls.empty() && outlines.empty(); }
};

// The convex hull of `points` (Andrew's monotone chain), counter-clockwise, without repeats.
[[nodiscard]] std::vector<std::array<double, 2>> convex_hull(
    std::vector<std::array<double, 2>> points);

// Every wall of the system; in 2D, the outline of every kinematic group (tools) and of each
// group named in `bodies` (names without a group are skipped: the caller checked them).
template <int D>
[[nodiscard]] Overlays collect_overlays(const System<D>& system,
                                        const std::vector<std::string>& bodies);

}  // namespace macromd
