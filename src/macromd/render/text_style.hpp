#pragma once
// The one text style of every picture (frames, field maps, plots): sans-serif, with unhinted
// outlines and metrics. Every renderer sets all of it explicitly on its context, so that a
// glyph never depends on the machine's font settings, nor on what the process drew before:
// cairo caches fonts per option set, and a renderer left with the defaults drew its text
// differently after another had drawn (a resumed run, which draws in another order, then
// wrote other bytes).
#include <cairo.h>

namespace macromd {

inline void set_text_style(cairo_t* cr) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_font_options_t* options = cairo_font_options_create();
  cairo_font_options_set_hint_style(options, CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_hint_metrics(options, CAIRO_HINT_METRICS_OFF);
  cairo_set_font_options(cr, options);
  cairo_font_options_destroy(options);
}

}  // namespace macromd
