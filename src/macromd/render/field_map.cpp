#include "macromd/render/field_map.hpp"

#include <cairo.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>

#include "macromd/core/error.hpp"
#include "macromd/io/atomic_file.hpp"
#include "macromd/render/colormap.hpp"
#include "macromd/render/overlay_drawing.hpp"
#include "macromd/render/text_style.hpp"

namespace macromd {
namespace {

constexpr Rgb kNoValue{0.85, 0.85, 0.85};
constexpr const char* kAxes[] = {"x", "y", "z"};

const std::vector<double>* column(const FieldWindow& w, const std::string& name) {
  const FieldColumn* c = w.table.find(name);
  return c ? &c->values : nullptr;
}

void set(cairo_t* cr, const Rgb& c) { cairo_set_source_rgb(cr, c.r, c.g, c.b); }

// Text with its left end at x - align * width, moved left if it would leave the picture.
void text_at(cairo_t* cr, const std::string& s, double x, double y, double size, double align) {
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  const double right = cairo_image_surface_get_width(cairo_get_target(cr)) - 2.0;
  cairo_move_to(cr, std::max(2.0, std::min(x - align * e.x_advance, right - e.x_advance)), y);
  cairo_show_text(cr, s.c_str());
}

// Text from x, at `size` or smaller so that it is at most `room` pixels wide.
void fitted_text_at(cairo_t* cr, const std::string& s, double x, double y, double size,
                    double room) {
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  const double fitted = e.x_advance > room ? size * room / e.x_advance : size;
  text_at(cr, s, x, y, fitted, 0.0);
}

}  // namespace

std::string field_units(const std::string& field, int dimension) {
  const std::string per = dimension == 2 ? "sigma^2" : "sigma^3";
  if (field == "number_density") return "1 / " + per;
  if (field == "mass_density") return "m / " + per;
  if (field.rfind("fraction.", 0) == 0 || field == "samples") return "1";
  if (field.rfind("velocity_", 0) == 0 || field == "speed") return "sigma / tau";
  if (field == "temperature") return "epsilon / k_B";
  if (field.rfind("pressure", 0) == 0 || field == "pe_density") return "epsilon / " + per;
  return "";
}

FieldPlane field_plane(const FieldWindow& w, const std::string& field,
                       const FieldMapSettings& settings) {
  const FieldGrid& g = w.grid;
  FieldPlane p;
  std::int64_t slice = 0;
  int normal = 2;
  if (g.dimension == 3) {
    normal = settings.slice_axis;
    const double at = settings.slice_position.value_or(0.5 * (g.lo[normal] + g.hi[normal]));
    slice = g.index(normal, at);
  }
  int k = 0;
  for (int a = 0; a < 3; ++a)
    if (a != normal && k < 2) p.axes[k++] = a;
  p.width = static_cast<int>(g.cells[p.axes[0]]);
  p.height = static_cast<int>(g.cells[p.axes[1]]);
  for (int a = 0; a < 2; ++a) {
    p.lo[a] = g.lo[p.axes[a]];
    p.hi[a] = g.hi[p.axes[a]];
  }
  for (const WallMark& wall : w.overlays.walls)
    for (int a = 0; a < 2; ++a)
      if (wall.axis == p.axes[a]) p.overlays.walls.push_back({a, wall.position, wall.side});
  if (g.dimension == 2) p.overlays.outlines = w.overlays.outlines;
  const std::string names[3] = {"velocity_x", "velocity_y", "velocity_z"};
  const std::vector<double>* vel[3] = {column(w, names[0]), column(w, names[1]),
                                       g.dimension == 3 ? column(w, names[2]) : nullptr};
  const std::vector<double>* values = field == "speed" ? nullptr : column(w, field);
  const bool has_velocity = vel[p.axes[0]] && vel[p.axes[1]];
  const auto n = static_cast<std::size_t>(p.width) * static_cast<std::size_t>(p.height);
  p.value.resize(n);
  if (has_velocity) {
    p.u.resize(n);
    p.v.resize(n);
  }
  for (int row = 0; row < p.height; ++row)
    for (int col = 0; col < p.width; ++col) {
      std::int64_t index[3] = {0, 0, 0};
      index[p.axes[0]] = col;
      index[p.axes[1]] = row;
      index[normal] = slice;
      const std::size_t b = g.flat(index[0], index[1], index[2]);
      const std::size_t at = static_cast<std::size_t>(row) * p.width + col;
      if (field == "speed") {
        double s2 = 0.0;
        for (int a = 0; a < g.dimension; ++a) s2 += std::pow((*vel[a])[b], 2);
        p.value[at] = std::sqrt(s2);
      } else {
        p.value[at] = (*values)[b];
      }
      if (has_velocity) {
        p.u[at] = (*vel[p.axes[0]])[b];
        p.v[at] = (*vel[p.axes[1]])[b];
      }
    }
  return p;
}

std::string render_field_map(const FieldPlane& p, const std::string& title,
                             const std::string& label, const FieldMapSettings& settings,
                             bool arrows) {
  const int width = settings.size[0], height = settings.size[1];
  const Colormap map = *Colormap::named(settings.colormap);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const double x : p.value)
    if (std::isfinite(x)) {
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
  const bool any = lo <= hi;
  if (any && map.diverging()) {
    hi = std::max(std::abs(lo), std::abs(hi));
    lo = -hi;
  }
  if (any && hi == lo) {  // a uniform field: centre it in the bar
    lo -= 0.5;
    hi += 0.5;
  }
  if (settings.range) {
    lo = (*settings.range)[0];
    hi = (*settings.range)[1];
  }

  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height), &cairo_surface_destroy);
  std::unique_ptr<cairo_t, decltype(&cairo_destroy)> context(cairo_create(surface.get()),
                                                             &cairo_destroy);
  cairo_t* cr = context.get();
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  set_text_style(cr);

  // Layout: title on top, the map keeping the box's aspect ratio, the colour bar on the right.
  const double font = std::clamp(std::round(std::min(width, height) / 40.0), 9.0, 28.0);
  const double margin = std::round(0.8 * font);
  const double top = margin + 1.6 * font;
  const double bar_panel = 7.5 * font;
  const double avail_w = width - 2 * margin - bar_panel, avail_h = height - top - margin - font;
  const double span_x = p.hi[0] - p.lo[0], span_y = p.hi[1] - p.lo[1];
  const double scale = std::max(1e-9, std::min(avail_w / span_x, avail_h / span_y));
  const double map_w = span_x * scale, map_h = span_y * scale;
  const double x0 = margin, y0 = top + 0.5 * (avail_h - map_h);
  const double cw = map_w / p.width, ch = map_h / p.height;

  for (int row = 0; row < p.height; ++row)
    for (int col = 0; col < p.width; ++col) {
      const double x = p.value[static_cast<std::size_t>(row) * p.width + col];
      set(cr, std::isfinite(x) ? map(std::clamp((x - lo) / (hi - lo), 0.0, 1.0)) : kNoValue);
      // Row 0 is the lower face: drawn at the bottom. Slight overlap hides seams.
      cairo_rectangle(cr, x0 + col * cw, y0 + map_h - (row + 1) * ch, cw + 0.5, ch + 0.5);
      cairo_fill(cr);
    }
  if (!p.overlays.empty()) {
    OverlayCanvas canvas;
    canvas.to_pixel = [&](double u, double v) {
      return std::array<double, 2>{x0 + (u - p.lo[0]) * scale, y0 + map_h - (v - p.lo[1]) * scale};
    };
    canvas.view = {p.lo[0], p.lo[1], p.hi[0], p.hi[1]};
    canvas.clip = {x0, y0, map_w, map_h};
    canvas.line_width = std::max(1.5, font / 8.0);
    for (const WallMark& wall : p.overlays.walls)
      draw_wall_line(cr, canvas, wall.axis == 0 ? 1.0 : 0.0, wall.axis == 1 ? 1.0 : 0.0,
                     wall.position, wall.side);
    for (const Outline& outline : p.overlays.outlines) draw_outline(cr, canvas, outline);
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, x0, y0, map_w, map_h);
  cairo_stroke(cr);

  if (arrows && !p.u.empty()) {
    const int stride = std::max(1, static_cast<int>(std::ceil(12.0 / std::min(cw, ch))));
    double longest = 0.0;
    for (std::size_t i = 0; i < p.u.size(); ++i)
      if (std::isfinite(p.u[i]) && std::isfinite(p.v[i]))
        longest = std::max(longest, std::hypot(p.u[i], p.v[i]));
    const double reach = stride * std::min(cw, ch) * 0.9;
    if (longest > 0.0) {
      cairo_set_line_width(cr, std::max(1.0, font / 10.0));
      for (int row = stride / 2; row < p.height; row += stride)
        for (int col = stride / 2; col < p.width; col += stride) {
          const std::size_t i = static_cast<std::size_t>(row) * p.width + col;
          if (!std::isfinite(p.u[i]) || !std::isfinite(p.v[i])) continue;
          const double dx = p.u[i] / longest * reach, dy = -p.v[i] / longest * reach;
          const double cx = x0 + (col + 0.5) * cw, cy = y0 + map_h - (row + 0.5) * ch;
          const double len = std::hypot(dx, dy);
          if (len < 1.0) continue;
          cairo_move_to(cr, cx, cy);
          cairo_line_to(cr, cx + dx, cy + dy);
          const double head = std::min(0.35 * len, 0.5 * font), ux = dx / len, uy = dy / len;
          cairo_move_to(cr, cx + dx, cy + dy);
          cairo_line_to(cr, cx + dx - head * (ux - 0.5 * uy), cy + dy - head * (uy + 0.5 * ux));
          cairo_move_to(cr, cx + dx, cy + dy);
          cairo_line_to(cr, cx + dx - head * (ux + 0.5 * uy), cy + dy - head * (uy - 0.5 * ux));
          cairo_stroke(cr);
        }
    }
  }

  // Colour bar: the map from lo (bottom) to hi (top), ticks at both ends and the middle.
  const double bx = width - bar_panel + margin, by = top, bw = 1.2 * font;
  const double bh = std::max(4.0 * font, std::min(map_h, avail_h) - 2.0 * font);
  for (int k = 0; k < static_cast<int>(bh); ++k) {
    set(cr, any ? map(1.0 - (k + 0.5) / bh) : kNoValue);
    cairo_rectangle(cr, bx, by + k, bw, 1.0);
    cairo_fill(cr);
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_rectangle(cr, bx, by, bw, bh);
  cairo_stroke(cr);
  if (any) {
    for (int k = 0; k < 3; ++k) {
      const double value = hi - k * 0.5 * (hi - lo);
      text_at(cr, fmt::format("{:.4g}", value), bx + bw + 0.4 * font,
              by + k * 0.5 * bh + 0.35 * font, font, 0.0);
    }
  } else {
    text_at(cr, "no valid cells", bx + bw + 0.4 * font, by + 0.5 * bh, font, 0.0);
  }
  // The label under the bar, the name and its units on separate lines, each shrunk to the bar
  // panel's width so that it neither leaves the picture nor runs over the map.
  const std::size_t units_at = label.find(" (");
  const std::string name = label.substr(0, units_at);
  const std::string units = units_at == std::string::npos ? "" : label.substr(units_at + 1);
  fitted_text_at(cr, name, bx, by + bh + 1.4 * font, 0.9 * font, width - bx - 2.0);
  if (!units.empty())
    fitted_text_at(cr, units, bx, by + bh + 2.5 * font, 0.9 * font, width - bx - 2.0);
  text_at(cr, title, margin, margin + font, font, 0.0);
  text_at(cr, fmt::format("{} (sigma)", kAxes[p.axes[0]]), x0 + 0.5 * map_w,
          std::min(static_cast<double>(height) - 0.3 * font, y0 + map_h + 1.2 * font), 0.8 * font,
          0.5);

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

FieldMaps::FieldMaps(std::string dir, FieldMapSettings settings, std::string scenario_name)
    : dir_(std::move(dir)),
      settings_(std::move(settings)),
      scenario_name_(std::move(scenario_name)) {}

void FieldMaps::write(const FieldWindow& w) {
  if (!made_) {
    std::error_code error;
    std::filesystem::create_directories(dir_, error);
    if (error) throw RunError(fmt::format("cannot create {}: {}", dir_, error.message()));
    made_ = true;
  }
  for (const std::string& field : settings_.images) {
    const FieldPlane plane = field_plane(w, field, settings_);
    std::string title =
        fmt::format("{}: {}, step {}, t = {:.4g}", scenario_name_, field, w.step, w.time);
    if (w.grid.dimension == 3) {
      const int normal = settings_.slice_axis;
      const double at =
          settings_.slice_position.value_or(0.5 * (w.grid.lo[normal] + w.grid.hi[normal]));
      title += fmt::format(", slice {} = {:.4g}", kAxes[normal], at);
    }
    const std::string units = field_units(field, w.grid.dimension);
    const std::string label = units.empty() ? field : fmt::format("{} ({})", field, units);
    const std::string png = render_field_map(plane, title, label, settings_, settings_.arrows);
    write_file_atomically(
        (std::filesystem::path(dir_) / fmt::format("{}_{:09d}.png", field, w.step)).string(), png);
  }
}

}  // namespace macromd
