#include "macromd/render/frame_renderer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <numbers>
#include <stdexcept>

#include "macromd/core/error.hpp"
#include "macromd/io/atomic_file.hpp"
#include "macromd/render/overlay_drawing.hpp"
#include "macromd/render/text_style.hpp"

namespace macromd {
namespace {

using Vec3 = std::array<double, 3>;

double dot3(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

std::optional<Vec3> normalized(const Vec3& a) {
  const double length = std::sqrt(dot3(a, a));
  if (!(length > 0.0) || !std::isfinite(length)) return std::nullopt;
  return Vec3{a[0] / length, a[1] / length, a[2] / length};
}

// ---- Pixels -------------------------------------------------------------------------------

struct Canvas {
  std::uint32_t* data = nullptr;
  std::ptrdiff_t stride = 0;           // pixels per row
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // drawing is clipped to [x0, x1) x [y0, y1)
};

// dst + (src - dst) a / 256 per channel, a in [0, 256]; red and blue share one multiply.
inline std::uint32_t mix(std::uint32_t dst, std::uint32_t src, std::uint32_t a) {
  const std::uint32_t na = 256 - a;
  const std::uint32_t rb = (((src & 0xff00ffu) * a + (dst & 0xff00ffu) * na) >> 8) & 0xff00ffu;
  const std::uint32_t g = (((src & 0x00ff00u) * a + (dst & 0x00ff00u) * na) >> 8) & 0x00ff00u;
  return 0xff000000u | rb | g;
}

inline std::uint32_t scaled(std::uint32_t color, double s) {
  return mix(0xff000000u, color, static_cast<std::uint32_t>(std::clamp(s, 0.0, 1.0) * 256.0));
}

// floor(v) clamped to [lo, hi] before the conversion, which would overflow for a huge disc.
inline int clamped_floor(double v, int lo, int hi) {
  return static_cast<int>(
      std::clamp(std::floor(v), static_cast<double>(lo), static_cast<double>(hi)));
}

// What a disc looks like inside: flat, with a rim (fixed groups), or shaded as a sphere (3D).
struct Paint {
  std::uint32_t color = 0;
  std::uint32_t rim_color = 0;
  double rim_width = 0.0;  // pixels; 0: no rim
  bool sphere = false;
};

// Light from the upper left and towards the viewer (pixel y runs down), unit length.
constexpr Vec3 kLight = {-0.4, -0.4, 0.824621125};
constexpr double kAmbient = 0.35;  // brightness of a sphere's unlit side

inline std::uint32_t paint_at(const Paint& p, double dx, double dy, double r, double d2) {
  if (p.rim_width > 0.0 && d2 > (r - p.rim_width) * (r - p.rim_width)) return p.rim_color;
  if (!p.sphere) return p.color;
  // Lambert shading of the visible hemisphere: n = (dx, dy, sqrt(r^2 - dx^2 - dy^2)) / r.
  const double nx = dx / r, ny = dy / r, nz2 = 1.0 - nx * nx - ny * ny;
  const double nz = nz2 > 0.0 ? std::sqrt(nz2) : 0.0;
  const double lambert = std::max(0.0, nx * kLight[0] + ny * kLight[1] + nz * kLight[2]);
  return scaled(p.color, kAmbient + (1.0 - kAmbient) * lambert);
}

// How a layer of coverage a (0 ... 256) in colour `color` joins a pixel.
//
// Over: painter's order, the new layer on top (2D, where discs hardly overlap).
struct Over {
  static bool hidden(std::uint32_t*, int, int) { return false; }
  static void add(std::uint32_t* row, int x, int, std::uint32_t color, std::uint32_t a) {
    row[x] = a >= 256 ? color : mix(row[x], color, a);
  }
};

// Under: front-to-back, the new layer beneath what is there (3D, nearest particle first).
// With A the coverage a pixel has so far, the layer adds color e / 256, e = a (256 - A) / 256,
// to the pixel (which starts black) and e to A; finish() puts the white background under what
// is left. Equivalent to painting far to near, but a pixel already covered (A = 256) is skipped
// before any shading, so a dense 3D body costs about one shaded layer, not its full depth.
// Sum e <= 256, so no channel can overflow into its neighbour.
struct Under {
  std::uint16_t* cover;  // A per pixel of the clip rectangle
  std::ptrdiff_t stride;
  int x0, y0;
  std::uint16_t& at(int x, int y) const { return cover[(y - y0) * stride + (x - x0)]; }
  bool hidden(std::uint32_t*, int x, int y) const { return at(x, y) >= 256; }
  void add(std::uint32_t* row, int x, int y, std::uint32_t color, std::uint32_t a) const {
    std::uint16_t& covered = at(x, y);
    const std::uint32_t e = (a * (256u - covered)) >> 8;
    row[x] +=
        (((color & 0xff00ffu) * e >> 8) & 0xff00ffu) + (((color & 0x00ff00u) * e >> 8) & 0x00ff00u);
    covered = static_cast<std::uint16_t>(covered + e);
  }
  void finish(const Canvas& c) const {
    for (int y = c.y0; y < c.y1; ++y) {
      std::uint32_t* row = c.data + y * c.stride;
      for (int x = c.x0; x < c.x1; ++x) {
        std::uint16_t& covered = at(x, y);
        const std::uint32_t white = (255u * (256u - covered)) >> 8;
        row[x] = 0xff000000u | (row[x] + white * 0x010101u);
        covered = 0;
      }
    }
  }
};

// An antialiased disc. The coverage of a pixel is taken as clamp(r + 1/2 - d, 0, 1), d the
// distance from the pixel's centre to the disc's centre: exact for an edge that crosses the
// pixel straight, and within a few per cent for discs of a pixel or more.
template <bool kFlat, typename Blend>
void fill_disc(const Blend& blend, const Canvas& c, double cx, double cy, double r,
               const Paint& paint) {
  const double outer = r + 0.5, outer2 = outer * outer;
  const double inner = r - 0.5, inner2 = inner > 0.0 ? inner * inner : -1.0;
  const int ya = clamped_floor(cy - outer, c.y0, c.y1);
  const int yb = clamped_floor(cy + outer + 1.0, c.y0, c.y1);
  const int xa = clamped_floor(cx - outer, c.x0, c.x1);
  const int xb = clamped_floor(cx + outer + 1.0, c.x0, c.x1);
  for (int y = ya; y < yb; ++y) {
    const double dy = y + 0.5 - cy;
    std::uint32_t* row = c.data + y * c.stride;
    for (int x = xa; x < xb; ++x) {
      if (blend.hidden(row, x, y)) continue;
      const double dx = x + 0.5 - cx;
      const double d2 = dx * dx + dy * dy;
      if (d2 >= outer2) continue;
      const std::uint32_t color = kFlat ? paint.color : paint_at(paint, dx, dy, r, d2);
      const auto a =
          d2 <= inner2 ? 256u : static_cast<std::uint32_t>((outer - std::sqrt(d2)) * 256.0);
      blend.add(row, x, y, color, a);
    }
  }
}

// A square of side 2 half centred on (cx, cy), with each pixel's exact coverage (box filter):
// how a disc smaller than a pixel is drawn, a square of the disc's area.
template <typename Blend>
void fill_square(const Blend& blend, const Canvas& c, double cx, double cy, double half,
                 std::uint32_t color) {
  const double left = cx - half, right = cx + half, top = cy - half, bottom = cy + half;
  const int xa = clamped_floor(left, c.x0, c.x1), xb = clamped_floor(right + 1.0, c.x0, c.x1);
  const int ya = clamped_floor(top, c.y0, c.y1), yb = clamped_floor(bottom + 1.0, c.y0, c.y1);
  for (int y = ya; y < yb; ++y) {
    const double oy = std::min(bottom, y + 1.0) - std::max(top, static_cast<double>(y));
    if (oy <= 0.0) continue;
    std::uint32_t* row = c.data + y * c.stride;
    for (int x = xa; x < xb; ++x) {
      if (blend.hidden(row, x, y)) continue;
      const double ox = std::min(right, x + 1.0) - std::max(left, static_cast<double>(x));
      if (ox <= 0.0) continue;
      const auto a = static_cast<std::uint32_t>(ox * oy * 256.0 + 0.5);
      if (a > 0) blend.add(row, x, y, color, std::min<std::uint32_t>(a, 256));
    }
  }
}

// Bits of a float that sort as the float does (negative values flipped whole, positive ones
// above them).
inline std::uint32_t sortable_bits(float f) {
  std::uint32_t b;
  std::memcpy(&b, &f, sizeof b);
  return (b & 0x80000000u) ? ~b : (b | 0x80000000u);
}

void fill_rect(const Canvas& c, int x, int y, int w, int h, std::uint32_t color) {
  for (int j = std::max(y, 0); j < std::min(y + h, c.y1); ++j)
    for (int i = std::max(x, 0); i < std::min(x + w, c.x1); ++i) c.data[j * c.stride + i] = color;
}

// ---- Text ---------------------------------------------------------------------------------

// Width budget of `text` at `font` pixels: 0.64 em per character, a little more than the
// average advance of common sans-serif fonts, so that the layout does not depend on which font
// is installed. UTF-8 continuation bytes do not count.
double estimated_width(std::string_view text, double font) {
  std::size_t characters = 0;
  for (const char c : text)
    if ((static_cast<unsigned char>(c) & 0xc0) != 0x80) ++characters;
  return 0.64 * font * static_cast<double>(characters);
}

enum class Align { kLeft, kCenter, kRight };

// Draws the text inside its box: vertically centred on the box, shrunk when the font draws it
// wider than the box.
void draw_text(cairo_t* cr, const TextBox& t, double font, Align align) {
  cairo_set_font_size(cr, font);
  cairo_text_extents_t e;
  cairo_text_extents(cr, t.text.c_str(), &e);
  double size = font;
  if (e.x_advance > t.box.width && e.x_advance > 0.0) {
    size = font * t.box.width / e.x_advance;
    cairo_set_font_size(cr, size);
    cairo_text_extents(cr, t.text.c_str(), &e);
  }
  double x = t.box.x;
  if (align == Align::kCenter) x += 0.5 * (t.box.width - e.x_advance);
  if (align == Align::kRight) x += t.box.width - e.x_advance;
  // Capitals are ~0.7 em tall: a baseline 0.35 em below the middle centres them.
  cairo_move_to(cr, x, t.box.y + 0.5 * t.box.height + 0.35 * size);
  cairo_show_text(cr, t.text.c_str());
}

std::string format_value(double v) {
  if (v == 0.0) return "0";  // not "-0"
  return fmt::format("{:.3g}", v);
}

// The largest 1, 2 or 5 x 10^k not above `limit`.
double nice_length(double limit) {
  const double p = std::pow(10.0, std::floor(std::log10(limit)));
  for (const double m : {5.0, 2.0, 1.0})
    if (m * p <= limit * (1.0 + 1e-12)) return m * p;
  return p;
}

// ---- Frames ------------------------------------------------------------------------------

// A frame's columns seen through the projection (the identity in 2D).
struct Projected {
  const FrameInput& f;
  Projection p;
  bool three_d;

  Projected(const FrameInput& frame, const Projection& projection)
      : f(frame),
        p(frame.dimension == 3 ? projection : Projection{}),
        three_d(frame.dimension == 3) {}

  [[nodiscard]] double along(const Vec3& axis, std::size_t i) const {
    double c = f.x[0][i] * axis[0] + f.x[1][i] * axis[1];
    if (three_d) c += f.x[2][i] * axis[2];
    return c;
  }
  [[nodiscard]] double u(std::size_t i) const { return along(p.right, i); }
  [[nodiscard]] double v(std::size_t i) const { return along(p.up, i); }
  [[nodiscard]] double depth(std::size_t i) const { return along(p.toward_viewer, i); }
  [[nodiscard]] double radius(std::size_t i) const {
    return f.species_radius[static_cast<std::size_t>(f.species[i])];
  }
  [[nodiscard]] ParticleStyle style(std::size_t i) const {
    return f.style.empty() ? ParticleStyle::kFree : f.style[i];
  }
  [[nodiscard]] bool by_category() const { return !f.category.empty(); }
  [[nodiscard]] bool by_value() const { return f.category.empty() && !f.value.empty(); }
};

// Throws std::invalid_argument unless every column fits; returns the largest radius.
double check_columns(const FrameInput& f) {
  if (f.dimension != 2 && f.dimension != 3)
    throw std::invalid_argument(fmt::format("dimension {} is not 2 or 3", f.dimension));
  const std::size_t n = f.x[0].size();
  for (int d = 1; d < f.dimension; ++d)
    if (f.x[d].size() != n) throw std::invalid_argument("position columns differ in length");
  if (f.species.size() != n) throw std::invalid_argument("species column length differs");
  if (n > 0xffffffffu) throw std::invalid_argument("more than 2^32 particles in one frame");
  if ((!f.category.empty() && f.category.size() != n) ||
      (!f.value.empty() && f.value.size() != n) || (!f.style.empty() && f.style.size() != n))
    throw std::invalid_argument("category, value or style column length differs");
  double max_radius = 0.0;
  for (const double r : f.species_radius) {
    if (!(r >= 0.0) || !std::isfinite(r))
      throw std::invalid_argument(fmt::format("species radius {} is not >= 0", r));
    max_radius = std::max(max_radius, r);
  }
  for (const int sp : f.species)
    if (sp < 0 || static_cast<std::size_t>(sp) >= f.species_radius.size())
      throw std::invalid_argument(fmt::format("species {} has no radius", sp));
  return max_radius;
}

// The projected box with one particle radius to spare on every side.
std::array<double, 4> fitted_view(const Projected& frame, double max_radius) {
  std::array<double, 4> view = {INFINITY, INFINITY, -INFINITY, -INFINITY};
  const FrameInput& f = frame.f;
  for (int corner = 0; corner < (frame.three_d ? 8 : 4); ++corner) {
    Vec3 r{};
    for (int d = 0; d < f.dimension; ++d) r[d] = (corner >> d) & 1 ? f.box_hi[d] : f.box_lo[d];
    const double u = dot3(r, frame.p.right), v = dot3(r, frame.p.up);
    view = {std::min(view[0], u), std::min(view[1], v), std::max(view[2], u), std::max(view[3], v)};
  }
  view = {view[0] - max_radius, view[1] - max_radius, view[2] + max_radius, view[3] + max_radius};
  if (!(view[2] > view[0]) || !(view[3] > view[1]))  // a degenerate box
    view = {view[0] - 1, view[1] - 1, view[0] + 1, view[1] + 1};
  return view;
}

inline std::size_t index_of(std::uint64_t key) {
  return static_cast<std::size_t>(key & 0xffffffffu);
}

// The particles in view (and in the slab), as keys: the index, and in 3D the depth above it
// so that sorting the keys orders by depth, equal depths by index.
void collect_visible(const Projected& frame, const std::array<double, 4>& view,
                     const std::optional<std::array<double, 2>>& slice,
                     std::vector<std::uint64_t>& visible) {
  visible.clear();
  for (std::size_t i = 0; i < frame.f.x[0].size(); ++i) {
    const double r = frame.radius(i), u = frame.u(i), v = frame.v(i);
    if (!(u + r >= view[0] && u - r <= view[2] && v + r >= view[1] && v - r <= view[3])) continue;
    std::uint64_t key = i;
    if (frame.three_d) {
      if (slice) {
        const double c = frame.along(frame.p.slice_axis, i);
        if (!(c >= (*slice)[0] && c <= (*slice)[1])) continue;
      }
      const auto depth = static_cast<float>(frame.depth(i));
      if (!std::isfinite(depth)) continue;
      key |= std::uint64_t{sortable_bits(depth)} << 32;
    }
    visible.push_back(key);
  }
}

// The colour range: as fixed, or over the free particles drawn (symmetric for a diverging
// map); nullopt when there is no finite value to take it from.
std::optional<std::array<double, 2>> colour_range(const Projected& frame,
                                                  std::span<const std::uint64_t> visible,
                                                  const RenderSettings& s) {
  if (s.range) return s.range;
  double lo = INFINITY, hi = -INFINITY;
  for (const std::uint64_t key : visible) {
    const std::size_t i = index_of(key);
    const double value = frame.f.value[i];
    if (frame.style(i) != ParticleStyle::kFree || !std::isfinite(value)) continue;
    lo = std::min(lo, value);
    hi = std::max(hi, value);
  }
  if (!(lo <= hi)) return std::nullopt;
  if (s.colormap.diverging()) {
    const double a = std::max(std::abs(lo), std::abs(hi));
    return std::array<double, 2>{-a, a};
  }
  return std::array<double, 2>{lo, hi};
}

struct LegendEntry {
  std::string name;
  std::uint32_t color;
  std::optional<std::uint32_t> rim;
};

// The categories present in the frame (all of it, so that the legend does not change as
// particles move in and out of view), then fixed and tool particles.
std::vector<LegendEntry> legend_of(const Projected& frame) {
  const FrameInput& f = frame.f;
  std::vector<char> present;
  bool fixed = false, tool = false;
  for (std::size_t i = 0; i < f.category.size(); ++i) {
    const ParticleStyle st = frame.style(i);
    fixed |= st == ParticleStyle::kFixed;
    tool |= st == ParticleStyle::kTool;
    if (st != ParticleStyle::kFree) continue;
    const auto c = static_cast<std::size_t>(std::max(f.category[i], 0));
    if (c >= present.size()) present.resize(c + 1, 0);
    present[c] = 1;
  }
  std::vector<LegendEntry> legend;
  for (std::size_t c = 0; c < present.size(); ++c) {
    if (!present[c]) continue;
    legend.push_back({c < f.category_names.size() ? f.category_names[c] : fmt::format("#{}", c),
                      pack(categorical_color(static_cast<int>(c))), std::nullopt});
  }
  if (fixed) legend.push_back({"fixed", pack(kFixedColor), pack(kFixedRimColor)});
  if (tool) legend.push_back({"tool", pack(kToolColor), std::nullopt});
  return legend;
}

// ---- Layout (sizes and strings only, see the header) ----------------------------------------

struct Metrics {  // pixels, all from the image size
  double font, margin, text_height, gap, bar_width;
  Metrics(int width, int height)
      : font(std::clamp(std::round(std::min(width, height) / 48.0), 8.0, 28.0)),
        margin(std::round(0.6 * font)),
        text_height(std::round(1.3 * font)),
        gap(std::round(0.4 * font)),
        bar_width(std::round(0.9 * font)) {}
};

// What the layout makes room for besides the plot.
struct Annotations {
  std::string title;
  bool colorbar = false;
  std::string quantity;
  std::vector<std::string> ticks;   // top, middle, bottom; or one for a single value
  std::vector<std::string> legend;  // names
  bool scale_bar = true;
  std::string length_unit;
};

FrameLayout lay_out(int width, int height, const std::array<double, 4>& view, const Annotations& a,
                    const Metrics& m) {
  FrameLayout layout;
  const bool legend = !a.legend.empty();
  double panel_width = 0.0;
  if (a.colorbar) {
    double tick_width = 0.0;
    for (const auto& t : a.ticks) tick_width = std::max(tick_width, estimated_width(t, m.font));
    panel_width = std::max(m.bar_width + m.gap + tick_width, estimated_width(a.quantity, m.font));
  } else if (legend) {
    double name_width = 0.0;
    for (const auto& name : a.legend)
      name_width = std::max(name_width, estimated_width(name, m.font));
    panel_width = m.bar_width + m.gap + name_width;
  }
  panel_width = std::ceil(std::min(panel_width, 0.4 * width));
  const bool panel = a.colorbar || legend;

  // The plot: the view scaled into what is left, centred (the title rides on it, the scale bar
  // under it, the panel beside it).
  const double area_top = a.title.empty() ? m.margin : m.margin + m.text_height + m.gap;
  const double area_bottom =
      height - m.margin - (a.scale_bar ? m.text_height + std::round(0.3 * m.font) : 0.0);
  const double area_left = m.margin;
  const double area_right = width - m.margin - (panel ? panel_width + m.margin : 0.0);
  const double area_width = std::max(1.0, area_right - area_left);
  const double area_height = std::max(1.0, area_bottom - area_top);
  const double view_width = view[2] - view[0], view_height = view[3] - view[1];
  const double scale = std::min(area_width / view_width, area_height / view_height);
  const double plot_width = std::clamp(std::round(view_width * scale), 1.0, area_width);
  const double plot_height = std::clamp(std::round(view_height * scale), 1.0, area_height);
  layout.plot = {area_left + std::floor(0.5 * (area_width - plot_width)),
                 area_top + std::floor(0.5 * (area_height - plot_height)), plot_width, plot_height};
  layout.view = view;
  layout.pixels_per_unit = scale;
  const PixelRect& plot = layout.plot;

  if (!a.title.empty())
    layout.labels.push_back({a.title,
                             {plot.x, plot.y - m.gap - m.text_height,
                              std::max(1.0, width - m.margin - plot.x), m.text_height}});

  const double panel_x = plot.x + plot.width + m.margin;
  const double panel_height = std::min(std::max(plot.height, 10.0 * m.font), area_height);
  const double panel_top = std::floor(std::clamp(plot.y + 0.5 * (plot.height - panel_height),
                                                 area_top, area_top + area_height - panel_height));
  if (a.colorbar) {
    if (!a.quantity.empty())
      layout.labels.push_back({a.quantity, {panel_x, panel_top, panel_width, m.text_height}});
    const double bar_top = panel_top + std::round(1.5 * m.text_height);
    const double bar_bottom = panel_top + panel_height - std::round(0.5 * m.text_height);
    layout.colorbar = PixelRect{panel_x, bar_top, m.bar_width, std::max(2.0, bar_bottom - bar_top)};
    const PixelRect& bar = *layout.colorbar;
    const auto tick_box = [&](double row_centre) {
      return PixelRect{bar.x + bar.width + m.gap, row_centre - 0.5 * m.text_height,
                       panel_width - m.bar_width - m.gap, m.text_height};
    };
    // The labels' centres are the centres of the bar's top, middle and bottom rows.
    if (a.ticks.size() == 3) {
      layout.labels.push_back({a.ticks[0], tick_box(bar.y + 0.5)});
      layout.labels.push_back({a.ticks[1], tick_box(bar.y + 0.5 * bar.height)});
      layout.labels.push_back({a.ticks[2], tick_box(bar.y + bar.height - 0.5)});
    } else if (a.ticks.size() == 1) {
      layout.labels.push_back({a.ticks[0], tick_box(bar.y + 0.5 * bar.height)});
    }
  } else if (legend) {
    const double row = std::round(1.4 * m.font);
    const auto rows = static_cast<std::size_t>(std::max(1.0, std::floor(panel_height / row)));
    std::size_t shown = a.legend.size();
    if (shown > rows) shown = rows - 1;  // the last row says how many more
    for (std::size_t k = 0; k < shown; ++k) {
      const double y = panel_top + static_cast<double>(k) * row;
      layout.legend.push_back({panel_x, y + 0.5 * (row - m.bar_width), m.bar_width, m.bar_width});
      layout.labels.push_back({a.legend[k],
                               {panel_x + m.bar_width + m.gap, y + 0.5 * (row - m.text_height),
                                panel_width - m.bar_width - m.gap, m.text_height}});
    }
    if (shown < a.legend.size())
      layout.labels.push_back(
          {fmt::format("+{} more", a.legend.size() - shown),
           {panel_x, panel_top + static_cast<double>(shown) * row, panel_width, m.text_height}});
  }
  if (a.scale_bar) {
    const double length = nice_length(0.25 * view_width);
    const double bar_pixels = std::max(1.0, std::round(length * scale));
    const double thickness = std::max(2.0, std::round(0.25 * m.font));
    const double centre = plot.y + plot.height + std::round(0.3 * m.font) + 0.5 * m.text_height;
    layout.scale_bar =
        PixelRect{plot.x, std::round(centre - 0.5 * thickness), bar_pixels, thickness};
    layout.scale_bar_length = length;
    const std::string text = fmt::format("{:g} {}", length, a.length_unit);
    layout.labels.push_back({text,
                             {plot.x + bar_pixels + m.gap, centre - 0.5 * m.text_height,
                              estimated_width(text, m.font), m.text_height}});
  }
  return layout;
}

// Frame lines, colour bar outline and ticks, scale bar and every label, drawn with cairo over
// the pixels.
void annotate(cairo_surface_t* surface, const FrameLayout& layout, const Metrics& m) {
  cairo_t* cr = cairo_create(surface);
  cairo_set_line_width(cr, 1.0);
  const PixelRect& plot = layout.plot;
  cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
  cairo_rectangle(cr, plot.x - 0.5, plot.y - 0.5, plot.width + 1.0, plot.height + 1.0);
  cairo_stroke(cr);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  if (layout.colorbar) {
    const PixelRect& bar = *layout.colorbar;
    cairo_rectangle(cr, bar.x - 0.5, bar.y - 0.5, bar.width + 1.0, bar.height + 1.0);
    for (const TextBox& label : layout.labels) {  // a tick beside each value label
      if (label.box.x != bar.x + bar.width + m.gap) continue;
      const double y = std::floor(label.box.y + 0.5 * label.box.height) + 0.5;
      cairo_move_to(cr, bar.x + bar.width, y);
      cairo_line_to(cr, bar.x + bar.width + 0.5 * m.gap, y);
    }
    cairo_stroke(cr);
  }
  if (layout.scale_bar) {
    const PixelRect& sb = *layout.scale_bar;
    cairo_rectangle(cr, sb.x, sb.y, sb.width, sb.height);
    cairo_fill(cr);
  }
  set_text_style(cr);
  for (const TextBox& label : layout.labels) {
    if (layout.empty && &label == &layout.labels.back()) {  // the note
      cairo_set_source_rgb(cr, 0.4, 0.4, 0.4);
      draw_text(cr, label, m.font, Align::kCenter);
    } else {
      draw_text(cr, label, m.font, Align::kLeft);
    }
  }
  cairo_destroy(cr);
  cairo_surface_flush(surface);
}

// The walls, seen edge-on when their normal lies in the image plane (always in 2D), and the
// outlines (2D), over the particles inside the plot.
void draw_frame_overlays(cairo_surface_t* surface, const FrameLayout& layout, const FrameInput& f,
                         const RenderSettings& s) {
  cairo_t* cr = cairo_create(surface);
  OverlayCanvas canvas;
  canvas.to_pixel = [&layout](double u, double v) { return layout.to_pixel(u, v); };
  canvas.view = layout.view;
  canvas.clip = {layout.plot.x, layout.plot.y, layout.plot.width, layout.plot.height};
  canvas.line_width = std::max(1.5, std::min(s.width, s.height) / 300.0);
  const Projection identity;
  const Projection& pr = f.dimension == 2 ? identity : s.projection;
  for (const WallMark& w : f.overlays->walls) {
    if (std::abs(pr.toward_viewer[static_cast<std::size_t>(w.axis)]) > 1e-9) continue;
    draw_wall_line(cr, canvas, pr.right[static_cast<std::size_t>(w.axis)],
                   pr.up[static_cast<std::size_t>(w.axis)], w.position, w.side);
  }
  if (f.dimension == 2)
    for (const Outline& o : f.overlays->outlines) draw_outline(cr, canvas, o);
  cairo_destroy(cr);
  cairo_surface_flush(surface);
}

// A 3D particle ready to be drawn.
struct Item {
  std::uint64_t key;   // as in collect_visible
  float x, y, radius;  // pixels
  std::uint32_t color;
  ParticleStyle style;
};

// The particles in view, into the plot's pixels; `items` and `cover` are scratch buffers.
void draw_particles(const Projected& frame, const FrameLayout& layout, const RenderSettings& s,
                    const Canvas& canvas, std::span<const std::uint64_t> visible,
                    std::vector<Item>& items, std::vector<std::uint16_t>& cover) {
  const FrameInput& f = frame.f;
  const PixelRect& plot = layout.plot;
  Canvas clip = canvas;  // particles stay inside the plot (and, in tiny images, the image)
  clip.x0 = std::clamp(static_cast<int>(plot.x), 0, canvas.x1);
  clip.y0 = std::clamp(static_cast<int>(plot.y), 0, canvas.y1);
  clip.x1 = std::clamp(static_cast<int>(plot.x + plot.width), clip.x0, canvas.x1);
  clip.y1 = std::clamp(static_cast<int>(plot.y + plot.height), clip.y0, canvas.y1);

  std::array<std::uint32_t, 256> lut{};
  for (int k = 0; k < 256; ++k) lut[k] = pack(s.colormap(k / 255.0));
  const std::array<double, 2>& range = layout.range;
  const double value_scale = range[1] > range[0] ? 1.0 / (range[1] - range[0]) : 0.0;
  const bool by_category = frame.by_category(), by_value = frame.by_value();
  const std::uint32_t tool = pack(kToolColor), fixed = pack(kFixedColor),
                      fixed_rim = pack(kFixedRimColor), invalid = pack(kInvalidColor),
                      uniform = pack(categorical_color(0));
  const auto color_of = [&](std::size_t i, ParticleStyle st) {
    if (st == ParticleStyle::kTool) return tool;
    if (st == ParticleStyle::kFixed) return fixed;
    if (by_category) return pack(categorical_color(f.category[i]));
    if (!by_value) return uniform;
    const double value = f.value[i];
    if (!std::isfinite(value)) return invalid;
    const double t = value_scale > 0.0 ? (value - range[0]) * value_scale : 0.5;
    return lut[static_cast<std::size_t>(std::lround(std::clamp(t, 0.0, 1.0) * 255.0))];
  };
  const std::array<double, 4>& view = layout.view;
  const double scale = layout.pixels_per_unit;
  const double u_mid = 0.5 * (view[0] + view[2]), v_mid = 0.5 * (view[1] + view[3]);
  const double x_mid = plot.x + 0.5 * plot.width, y_mid = plot.y + 0.5 * plot.height;
  const double square_side = std::sqrt(std::numbers::pi);  // a square of a unit disc's area

  // One particle: a square below a pixel, else a disc (flat in 2D, with a rim for fixed
  // groups, shaded as a sphere in 3D).
  const auto draw = [&](const auto& blend, double cx, double cy, double r, std::uint32_t color,
                        ParticleStyle st) {
    if (r < 1.0) {
      fill_square(blend, clip, cx, cy, 0.5 * square_side * r, color);
      return;
    }
    Paint paint;
    paint.color = color;
    paint.sphere = frame.three_d;
    if (st == ParticleStyle::kFixed && r >= 2.0) {
      paint.rim_color = fixed_rim;
      paint.rim_width = std::max(1.0, 0.2 * r);
    }
    if (paint.sphere || paint.rim_width > 0.0) {
      fill_disc<false>(blend, clip, cx, cy, r, paint);
    } else {
      fill_disc<true>(blend, clip, cx, cy, r, paint);
    }
  };

  if (!frame.three_d) {
    const Over over;
    for (const std::uint64_t key : visible) {
      const std::size_t i = index_of(key);
      const ParticleStyle st = frame.style(i);
      draw(over, x_mid + (frame.u(i) - u_mid) * scale, y_mid - (frame.v(i) - v_mid) * scale,
           frame.radius(i) * scale, color_of(i, st), st);
    }
    return;
  }
  if (visible.empty()) return;
  // Everything a particle's drawing needs is gathered in input order, where the columns are
  // read sequentially, and only then sorted by depth: reading the columns in depth order would
  // be a cache miss per column and particle.
  double depth_lo = INFINITY, depth_hi = -INFINITY;
  for (const std::uint64_t key : visible) {
    const double depth = frame.depth(index_of(key));
    depth_lo = std::min(depth_lo, depth);
    depth_hi = std::max(depth_hi, depth);
  }
  items.clear();
  for (const std::uint64_t key : visible) {
    const std::size_t i = index_of(key);
    const ParticleStyle st = frame.style(i);
    std::uint32_t color = color_of(i, st);
    if (depth_hi > depth_lo)  // the farthest down to 60 % brightness
      color = scaled(color, 0.6 + 0.4 * (frame.depth(i) - depth_lo) / (depth_hi - depth_lo));
    items.push_back({key, static_cast<float>(x_mid + (frame.u(i) - u_mid) * scale),
                     static_cast<float>(y_mid - (frame.v(i) - v_mid) * scale),
                     static_cast<float>(frame.radius(i) * scale), color, st});
  }
  std::sort(items.begin(), items.end(),
            [](const Item& a, const Item& b) { return a.key > b.key; });  // nearest first
  // The plot starts black and uncovered (see Under).
  cover.assign(static_cast<std::size_t>(clip.x1 - clip.x0) * (clip.y1 - clip.y0), 0);
  for (int y = clip.y0; y < clip.y1; ++y)
    std::fill(canvas.data + y * canvas.stride + clip.x0, canvas.data + y * canvas.stride + clip.x1,
              0u);
  const Under under{cover.data(), clip.x1 - clip.x0, clip.x0, clip.y0};
  for (const Item& item : items) draw(under, item.x, item.y, item.radius, item.color, item.style);
  under.finish(clip);
}

}  // namespace

struct FrameRenderer::Scratch {
  std::vector<std::uint64_t> visible;  // keys of the particles in view
  std::vector<Item> items;             // 3D: the particles in view, sorted by depth
  std::vector<std::uint16_t> cover;    // 3D: coverage of each plot pixel (see Under)
};

std::optional<Projection> axis_projection(std::string_view axis) {
  if (axis == "z") return Projection{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, 1}};
  if (axis == "x") return Projection{{0, 1, 0}, {0, 0, 1}, {1, 0, 0}, {1, 0, 0}};
  if (axis == "y") return Projection{{1, 0, 0}, {0, 0, 1}, {0, -1, 0}, {0, 1, 0}};
  return std::nullopt;
}

std::optional<Projection> direction_projection(const std::array<double, 3>& d) {
  const auto toward = normalized(d);
  if (!toward) return std::nullopt;
  const Vec3 up_hint = std::abs((*toward)[2]) < 0.99 ? Vec3{0, 0, 1} : Vec3{0, 1, 0};
  const Vec3 right = *normalized(cross(up_hint, *toward));
  return Projection{right, cross(*toward, right), *toward, *toward};
}

std::array<double, 2> FrameLayout::to_pixel(double u, double v) const {
  return {plot.x + 0.5 * plot.width + (u - 0.5 * (view[0] + view[2])) * pixels_per_unit,
          plot.y + 0.5 * plot.height - (v - 0.5 * (view[1] + view[3])) * pixels_per_unit};
}

const TextBox* FrameLayout::find_label(std::string_view text) const {
  for (const auto& l : labels)
    if (l.text == text) return &l;
  return nullptr;
}

FrameRenderer::FrameRenderer(RenderSettings settings)
    : settings_(std::move(settings)), scratch_(std::make_unique<Scratch>()) {
  if (settings_.width < 1 || settings_.height < 1 || settings_.width > 32767 ||
      settings_.height > 32767)
    throw std::invalid_argument(fmt::format("image size {} x {} is outside 1 ... 32767",
                                            settings_.width, settings_.height));
  // RGB24: opaque pixels, written to PNG without an alpha channel.
  surface_.reset(cairo_image_surface_create(CAIRO_FORMAT_RGB24, settings_.width, settings_.height));
  if (cairo_surface_status(surface_.get()) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(
        fmt::format("cannot create a {} x {} image: {}", settings_.width, settings_.height,
                    cairo_status_to_string(cairo_surface_status(surface_.get()))));
}

FrameRenderer::~FrameRenderer() = default;
FrameRenderer::FrameRenderer(FrameRenderer&&) noexcept = default;
FrameRenderer& FrameRenderer::operator=(FrameRenderer&&) noexcept = default;

const FrameLayout& FrameRenderer::render(const FrameInput& f) {
  const RenderSettings& s = settings_;
  const double max_radius = check_columns(f);
  if (s.view && !((*s.view)[2] > (*s.view)[0] && (*s.view)[3] > (*s.view)[1]))
    throw std::invalid_argument("the view window needs lo < hi on both axes");
  const Projected frame(f, s.projection);
  const std::array<double, 4> view = s.view ? *s.view : fitted_view(frame, max_radius);
  std::vector<std::uint64_t>& visible = scratch_->visible;
  collect_visible(frame, view, s.slice, visible);

  Annotations annotations;
  annotations.title = f.title;
  annotations.scale_bar = s.scale_bar;
  annotations.length_unit = s.length_unit;
  std::optional<std::array<double, 2>> range;
  std::vector<LegendEntry> legend;
  if (frame.by_value()) {
    range = colour_range(frame, visible, s);
    annotations.colorbar = true;
    annotations.quantity = f.quantity;
    if (range && (*range)[1] > (*range)[0]) {
      annotations.ticks = {format_value((*range)[1]),
                           format_value(0.5 * ((*range)[0] + (*range)[1])),
                           format_value((*range)[0])};
    } else if (range) {
      annotations.ticks = {format_value((*range)[0])};
    }
  } else if (frame.by_category()) {
    legend = legend_of(frame);
    for (const LegendEntry& e : legend) annotations.legend.push_back(e.name);
  }
  const Metrics metrics(s.width, s.height);
  FrameLayout layout = lay_out(s.width, s.height, view, annotations, metrics);
  layout.range = range.value_or(std::array<double, 2>{0.0, 0.0});
  layout.drawn = visible.size();
  layout.empty = visible.empty();
  if (layout.empty) {
    const PixelRect& plot = layout.plot;
    layout.labels.push_back({"no particles in view",
                             {plot.x, plot.y + 0.5 * (plot.height - metrics.text_height),
                              plot.width, metrics.text_height}});
  }

  cairo_surface_t* surface = surface_.get();
  cairo_surface_flush(surface);
  Canvas canvas;
  canvas.data = reinterpret_cast<std::uint32_t*>(cairo_image_surface_get_data(surface));
  canvas.stride = cairo_image_surface_get_stride(surface) / 4;
  canvas.x1 = s.width;
  canvas.y1 = s.height;
  for (int y = 0; y < s.height; ++y)
    std::fill_n(canvas.data + y * canvas.stride, s.width, 0xffffffffu);
  draw_particles(frame, layout, s, canvas, visible, scratch_->items, scratch_->cover);

  // The colour bar row by row, with the exact map colours: bottom row t = 0, top row t = 1.
  if (layout.colorbar) {
    const PixelRect& bar = *layout.colorbar;
    const int rows = static_cast<int>(bar.height);
    for (int k = 0; k < rows; ++k) {
      const double t = rows > 1 ? static_cast<double>(rows - 1 - k) / (rows - 1) : 0.5;
      fill_rect(canvas, static_cast<int>(bar.x), static_cast<int>(bar.y) + k,
                static_cast<int>(bar.width), 1, pack(s.colormap(t)));
    }
  }
  for (std::size_t k = 0; k < layout.legend.size(); ++k) {
    const PixelRect& sw = layout.legend[k];
    const int x = static_cast<int>(sw.x), y = static_cast<int>(sw.y);
    const int w = static_cast<int>(sw.width);
    if (legend[k].rim) {
      fill_rect(canvas, x, y, w, w, *legend[k].rim);
      fill_rect(canvas, x + 2, y + 2, w - 4, w - 4, legend[k].color);
    } else {
      fill_rect(canvas, x, y, w, w, legend[k].color);
    }
  }
  cairo_surface_mark_dirty(surface);
  if (f.overlays != nullptr && !f.overlays->empty()) draw_frame_overlays(surface, layout, f, s);
  annotate(surface, layout, metrics);
  layout_ = std::move(layout);
  return layout_;
}

std::string FrameRenderer::png() const {
  std::string out;
  const auto append = [](void* closure, const unsigned char* data, unsigned int length) {
    static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
    return CAIRO_STATUS_SUCCESS;
  };
  const cairo_status_t status = cairo_surface_write_to_png_stream(surface_.get(), append, &out);
  if (status != CAIRO_STATUS_SUCCESS)
    throw RunError(fmt::format("cannot encode PNG: {}", cairo_status_to_string(status)));
  return out;
}

void FrameRenderer::write_png(const std::string& path) const {
  std::string bytes;
  try {
    bytes = png();
  } catch (const RunError& e) {
    throw RunError(fmt::format("cannot write {}: {}", path, e.what()));
  }
  write_file_atomically(path, bytes);
}

std::uint32_t FrameRenderer::pixel(int x, int y) const {
  if (x < 0 || y < 0 || x >= width() || y >= height())
    throw std::out_of_range(fmt::format("pixel ({}, {}) is outside the image", x, y));
  cairo_surface_flush(surface_.get());
  const auto* data = cairo_image_surface_get_data(surface_.get());
  const int stride = cairo_image_surface_get_stride(surface_.get());
  return 0xff000000u | reinterpret_cast<const std::uint32_t*>(data + y * stride)[x];
}

}  // namespace macromd
