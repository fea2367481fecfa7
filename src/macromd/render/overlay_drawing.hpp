#pragma once
// Draws what observe/overlays.hpp collects over a picture with cairo: analytic walls as dark
// lines across the picture, hatched on the side away from the material (as walls are drawn in
// engineering drawings; no hatch for a wall that acts on both sides), tools as dark outlines
// over a translucent grey, other outlined bodies as a white line on a black one, which shows
// on every colour map. Shared by the frame renderer and the field maps.
#include <cairo.h>

#include <array>
#include <functional>

#include "macromd/observe/overlays.hpp"

namespace macromd {

// A picture's geometry: image-plane coordinates (u right, v up) to pixels, the window of the
// image plane shown [u_lo, v_lo, u_hi, v_hi], and the pixel rectangle drawing is clipped to.
struct OverlayCanvas {
  std::function<std::array<double, 2>(double u, double v)> to_pixel;
  std::array<double, 4> view{};
  std::array<double, 4> clip{};  // x, y, width, height in pixels
  double line_width = 2.0;       // pixels
};

// A wall whose normal has image-plane components (a, b) (u and v) and sits at
// a u + b v = position: drawn as a line when (a, b) is not zero; `side` as in WallSide.
void draw_wall_line(cairo_t* cr, const OverlayCanvas& canvas, double a, double b, double position,
                    WallSide side);

// A closed polygon in image-plane coordinates.
void draw_outline(cairo_t* cr, const OverlayCanvas& canvas, const Outline& outline);

}  // namespace macromd
