#include "macromd/render/overlay_drawing.hpp"

#include <cmath>

namespace macromd {
namespace {

void clip_to(cairo_t* cr, const OverlayCanvas& c) {
  cairo_rectangle(cr, c.clip[0], c.clip[1], c.clip[2], c.clip[3]);
  cairo_clip(cr);
}

}  // namespace

void draw_wall_line(cairo_t* cr, const OverlayCanvas& c, double a, double b, double position,
                    WallSide side) {
  const double norm = std::hypot(a, b);
  if (!(norm > 1e-9)) return;  // the wall faces the viewer: no line to draw
  a /= norm;
  b /= norm;
  position /= norm;
  // Two points of the line at the window's edges (along whichever axis it crosses more).
  std::array<double, 2> p0, p1;
  const auto [u0, v0, u1, v1] = c.view;
  if (std::abs(b) >= std::abs(a)) {
    p0 = c.to_pixel(u0, (position - a * u0) / b);
    p1 = c.to_pixel(u1, (position - a * u1) / b);
  } else {
    p0 = c.to_pixel((position - b * v0) / a, v0);
    p1 = c.to_pixel((position - b * v1) / a, v1);
  }
  cairo_save(cr);
  clip_to(cr, c);
  cairo_set_source_rgb(cr, 0.12, 0.12, 0.12);
  cairo_set_line_width(cr, 1.25 * c.line_width);
  cairo_move_to(cr, p0[0], p0[1]);
  cairo_line_to(cr, p1[0], p1[1]);
  cairo_stroke(cr);
  if (side != WallSide::kBoth) {
    // Pixels' y runs down: the normal (a, b) is (a, -b) there. Hatches point away from the
    // material, which lies along +normal for a floor (kLo) and along -normal for a ceiling.
    const double s = side == WallSide::kLo ? -1.0 : 1.0;
    const double nx = s * a, ny = -s * b;
    const double length = std::hypot(p1[0] - p0[0], p1[1] - p0[1]);
    if (length > 0.0) {
      const double tx = (p1[0] - p0[0]) / length, ty = (p1[1] - p0[1]) / length;
      const double spacing = 5.0 * c.line_width, reach = 5.0 * c.line_width;
      cairo_set_line_width(cr, 0.8 * c.line_width);
      for (double t = 0.5 * spacing; t < length; t += spacing) {
        const double x = p0[0] + t * tx, y = p0[1] + t * ty;
        cairo_move_to(cr, x, y);
        cairo_line_to(cr, x + reach * (nx + 0.6 * tx), y + reach * (ny + 0.6 * ty));
      }
      cairo_stroke(cr);
    }
  }
  cairo_restore(cr);
}

void draw_outline(cairo_t* cr, const OverlayCanvas& c, const Outline& outline) {
  if (outline.hull.size() < 2) return;
  cairo_save(cr);
  clip_to(cr, c);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (std::size_t k = 0; k < outline.hull.size(); ++k) {
    const auto p = c.to_pixel(outline.hull[k][0], outline.hull[k][1]);
    if (k == 0)
      cairo_move_to(cr, p[0], p[1]);
    else
      cairo_line_to(cr, p[0], p[1]);
  }
  cairo_close_path(cr);
  if (outline.tool) {
    cairo_set_source_rgba(cr, 0.25, 0.25, 0.25, 0.45);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    cairo_set_line_width(cr, c.line_width);
    cairo_stroke(cr);
  } else {
    cairo_set_source_rgb(cr, 0.0, 0.0, 0.0);
    cairo_set_line_width(cr, 2.0 * c.line_width);
    cairo_stroke_preserve(cr);
    cairo_set_source_rgb(cr, 1.0, 1.0, 1.0);
    cairo_set_line_width(cr, 0.8 * c.line_width);
    cairo_stroke(cr);
  }
  cairo_restore(cr);
}

}  // namespace macromd
