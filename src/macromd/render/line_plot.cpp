#include "macromd/render/line_plot.hpp"

#include <cairo.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "macromd/core/error.hpp"
#include "macromd/io/atomic_file.hpp"
#include "macromd/render/colormap.hpp"
#include "macromd/render/text_style.hpp"

namespace macromd {
namespace {

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  [[nodiscard]] bool empty() const { return !(hi >= lo); }
};

// About five round tick values covering [lo, hi] (1, 2 or 5 times a power of ten apart).
[[nodiscard]] std::vector<double> ticks(double lo, double hi) {
  const double span = hi - lo;
  const double raw = span / 5.0;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  double step = p;
  for (const double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw) {
      step = m * p;
      break;
    }
  std::vector<double> out;
  for (double t = std::ceil(lo / step) * step; t <= hi + 1e-9 * span; t += step)
    out.push_back(std::abs(t) < 1e-12 * span ? 0.0 : t);
  return out;
}

void text_at(cairo_t* cr, const std::string& s, double x, double y, double align_x,
             double align_y) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_move_to(cr, x - align_x * e.width - e.x_bearing, y - align_y * e.height - e.y_bearing);
  cairo_show_text(cr, s.c_str());
}

}  // namespace

std::string render_line_plot(const LinePlot& plot) {
  // Data ranges; y in log10 on a log axis.
  const bool log_y =
      plot.log_y && std::all_of(plot.series.begin(), plot.series.end(), [](const PlotSeries& s) {
        return std::all_of(s.y.begin(), s.y.end(),
                           [](double y) { return !std::isfinite(y) || y >= 0.0; });
      });
  const auto ty = [log_y](double y) { return log_y ? std::log10(y) : y; };
  Range xr, yr;
  for (const PlotSeries& s : plot.series)
    for (std::size_t k = 0; k < std::min(s.x.size(), s.y.size()); ++k)
      if (std::isfinite(s.x[k]) && std::isfinite(s.y[k]) && (!log_y || s.y[k] > 0.0)) {
        xr.add(s.x[k]);
        yr.add(ty(s.y[k]));
      }
  if (xr.empty()) xr = {0.0, 1.0};
  if (yr.empty()) yr = {0.0, 1.0};
  for (Range* r : {&xr, &yr}) {
    if (r->hi - r->lo < 1e-12 * std::max(1.0, std::abs(r->hi))) {
      r->lo -= 0.5 * std::max(1.0, std::abs(r->lo));
      r->hi += 0.5 * std::max(1.0, std::abs(r->hi));
    }
    const double pad = 0.05 * (r->hi - r->lo);
    r->lo -= pad;
    r->hi += pad;
  }

  const std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, plot.width, plot.height),
      cairo_surface_destroy);
  const std::unique_ptr<cairo_t, decltype(&cairo_destroy)> context(cairo_create(surface.get()),
                                                                   cairo_destroy);
  cairo_t* cr = context.get();
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  set_text_style(cr);

  const double left = 90, right = 200, top = 50, bottom = 70;
  const double pw = plot.width - left - right, ph = plot.height - top - bottom;
  const auto px = [&](double x) { return left + (x - xr.lo) / (xr.hi - xr.lo) * pw; };
  const auto py = [&](double y) { return top + ph - (y - yr.lo) / (yr.hi - yr.lo) * ph; };

  // Frame, ticks, grid.
  cairo_set_line_width(cr, 1.0);
  cairo_set_font_size(cr, 13);
  for (const double t : ticks(xr.lo, xr.hi)) {
    cairo_set_source_rgb(cr, 0.9, 0.9, 0.9);
    cairo_move_to(cr, px(t), top);
    cairo_line_to(cr, px(t), top + ph);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    text_at(cr, fmt::format("{:.4g}", t), px(t), top + ph + 8, 0.5, 0.0);
  }
  for (const double t : ticks(yr.lo, yr.hi)) {
    cairo_set_source_rgb(cr, 0.9, 0.9, 0.9);
    cairo_move_to(cr, left, py(t));
    cairo_line_to(cr, left + pw, py(t));
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    text_at(cr, log_y ? fmt::format("{:.3g}", std::pow(10.0, t)) : fmt::format("{:.4g}", t),
            left - 8, py(t), 1.0, 0.5);
  }
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  cairo_rectangle(cr, left, top, pw, ph);
  cairo_stroke(cr);

  // Labels and title.
  cairo_set_font_size(cr, 15);
  text_at(cr, plot.x_label, left + 0.5 * pw, plot.height - 22, 0.5, 0.5);
  cairo_save(cr);
  cairo_translate(cr, 22, top + 0.5 * ph);
  cairo_rotate(cr, -M_PI / 2);
  text_at(cr, plot.y_label + (log_y ? " (log scale)" : ""), 0, 0, 0.5, 0.5);
  cairo_restore(cr);
  cairo_set_font_size(cr, 17);
  text_at(cr, plot.title, left + 0.5 * pw, 25, 0.5, 0.5);

  // Series and legend.
  cairo_set_font_size(cr, 13);
  for (std::size_t s = 0; s < plot.series.size(); ++s) {
    const PlotSeries& series = plot.series[s];
    const Rgb c = categorical_color(static_cast<int>(s));
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
    cairo_set_line_width(cr, 2.0);
    bool pen = false;
    for (std::size_t k = 0; k < std::min(series.x.size(), series.y.size()); ++k) {
      if (!std::isfinite(series.x[k]) || !std::isfinite(series.y[k]) ||
          (log_y && !(series.y[k] > 0))) {
        pen = false;
        continue;
      }
      const double x = px(series.x[k]), y = py(ty(series.y[k]));
      pen ? cairo_line_to(cr, x, y) : cairo_move_to(cr, x, y);
      pen = true;
    }
    cairo_stroke(cr);
    for (std::size_t k = 0; k < std::min(series.x.size(), series.y.size()); ++k)
      if (std::isfinite(series.x[k]) && std::isfinite(series.y[k]) && (!log_y || series.y[k] > 0)) {
        cairo_arc(cr, px(series.x[k]), py(ty(series.y[k])), 3.5, 0, 2 * M_PI);
        cairo_fill(cr);
      }
    const double ly = top + 10 + 20.0 * static_cast<double>(s);
    cairo_move_to(cr, left + pw + 15, ly);
    cairo_line_to(cr, left + pw + 40, ly);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    text_at(cr, series.name, left + pw + 48, ly, 0.0, 0.5);
  }

  cairo_surface_flush(surface.get());
  std::string out;
  const auto append = [](void* closure, const unsigned char* data, unsigned int length) {
    static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
    return CAIRO_STATUS_SUCCESS;
  };
  const cairo_status_t status = cairo_surface_write_to_png_stream(surface.get(), append, &out);
  if (status != CAIRO_STATUS_SUCCESS)
    throw RunError(fmt::format("cannot encode PNG: {}", cairo_status_to_string(status)));
  return out;
}

void write_line_plot(const LinePlot& plot, const std::string& path) {
  write_file_atomically(path, render_line_plot(plot));
}

}  // namespace macromd
