#pragma once
// One snapshot image drawn from plain arrays (positions, species, a per-particle quantity), so
// that the run's snapshot observer and a later `macromd render` of a trajectory draw the same
// picture. docs/rendering.md shows what the picture holds.
//
// Particles are antialiased discs of radius sigma/2 (in length units, scaled to pixels); a
// particle smaller than a pixel is drawn as a square of the same area with exact box-filter
// coverage, which is what a disc that small looks like, at a few pixel writes. The discs are
// rasterised straight into the image's pixels (a cairo arc and fill per particle take 1.5-3.3 s
// for 1e6 particles; this takes 0.05-0.25 s, docs/rendering.md); cairo draws the lines and text
// on top.
//
// 3D frames are orthographic projections onto an image plane. Particles are sorted by depth and
// a nearer one covers a farther one, as if painted far to near; they are composited near to
// far instead, so that pixels already covered are skipped (a dense body costs about one layer,
// not its depth). They darken with depth and are shaded as spheres lit from the upper left; a
// slab `slice` keeps only the particles whose coordinate along the slice axis lies in [lo, hi].
//
// The layout (plot area, colour bar, legend, scale bar, text boxes) depends only on the image
// size and the strings shown, not on the installed fonts: text is fitted into boxes sized from
// its length (and shrunk when a font draws it wider), so pictures compare pixel for pixel
// across machines outside the text boxes.
#include <cairo.h>

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "macromd/observe/overlays.hpp"
#include "macromd/render/colormap.hpp"

namespace macromd {

// How a particle is drawn whatever the colouring: free particles in their colour, particles of
// fixed groups in mid grey with a dark rim, tools (kinematic groups) in dark grey.
enum class ParticleStyle : std::uint8_t { kFree, kFixed, kTool };

// Orthographic projection of 3D positions: r appears at image-plane coordinates
// (u, v) = (r . right, r . up), u to the right and v up; r . toward_viewer is its depth
// (larger = nearer the camera, drawn later) and r . slice_axis the coordinate `slice` selects.
// right x up = toward_viewer, so pictures are never mirrored. 2D frames ignore it (x right,
// y up).
struct Projection {
  std::array<double, 3> right{1.0, 0.0, 0.0};
  std::array<double, 3> up{0.0, 1.0, 0.0};
  std::array<double, 3> toward_viewer{0.0, 0.0, 1.0};
  std::array<double, 3> slice_axis{0.0, 0.0, 1.0};
};

// A view along a box axis, oriented so that the picture reads naturally:
//   "z": from above (camera on the +z side), x right, y up;
//   "x": from the +x side, y right, z up;
//   "y": from the front (camera on the -y side), x right, z up.
// The slice axis is the named axis itself (slice = [lo, hi] keeps lo <= y <= hi for "y").
// nullopt for any other name.
[[nodiscard]] std::optional<Projection> axis_projection(std::string_view axis);
// The camera on the side `d` points to, looking along -d; up is +z projected onto the image
// plane (+y when d is within ~8 degrees of the z axis); the slice axis is d / |d|. nullopt if
// d is zero or not finite.
[[nodiscard]] std::optional<Projection> direction_projection(const std::array<double, 3>& d);

// What one frame shows. The spans must outlive render(); every per-particle column has the
// length of x[0] (or is empty where allowed).
struct FrameInput {
  int dimension = 2;                         // 2 or 3
  std::array<std::span<const double>, 3> x;  // positions per axis; x[2] unused in 2D
  std::span<const int> species;              // per particle: index into species_radius
  std::vector<double> species_radius;        // disc radius per species, length units
  // Colour by category when `category` is not empty (per particle: palette index, e.g. the
  // species or group), else by `value` through the colour map when that is not empty, else
  // every particle in palette colour 0.
  std::span<const int> category;
  std::vector<std::string> category_names;  // legend label of each category index
  std::span<const double> value;
  std::string quantity;                      // colour bar label, e.g. "speed"
  std::span<const ParticleStyle> style;      // per particle; empty: all free
  std::array<double, 3> box_lo{}, box_hi{};  // fitted when no view is set
  std::string title;                         // the line above the picture; empty: none
  // Analytic walls (lines across the picture where their plane is seen edge-on) and outlines
  // (2D) drawn over the particles; nullptr: none.
  const Overlays* overlays = nullptr;
};

struct RenderSettings {
  int width = 800;  // pixels, 1 ... 32767 (cairo's limit)
  int height = 600;
  Colormap colormap = *Colormap::named("viridis");
  Projection projection;  // 3D only
  // The window shown, [u_lo, v_lo, u_hi, v_hi] on the image plane (2D: [x_lo, y_lo, x_hi,
  // y_hi]), fitted into the plot area with its aspect ratio kept; nullopt: the box, projected,
  // with a margin of one particle radius.
  std::optional<std::array<double, 4>> view;
  std::optional<std::array<double, 2>> slice;  // 3D: keep lo <= r . slice_axis <= hi
  // Values at the ends of the colour bar; nullopt: the minimum and maximum over the free
  // particles drawn (symmetric about zero for a diverging map).
  std::optional<std::array<double, 2>> range;
  bool scale_bar = true;
  std::string length_unit = "σ";  // after the scale bar's length
};

struct PixelRect {  // pixels, (x, y) the top-left corner, y down
  double x = 0.0, y = 0.0, width = 0.0, height = 0.0;
  [[nodiscard]] bool contains(double px, double py) const {
    return px >= x && px < x + width && py >= y && py < y + height;
  }
};

struct TextBox {
  std::string text;
  PixelRect box;  // the text is drawn inside (shrunk to fit if need be)
};

// Where render() put everything, for callers and tests.
struct FrameLayout {
  PixelRect plot;                      // the view window's pixels (particles are clipped to it)
  std::array<double, 4> view{};        // the window shown, as in RenderSettings::view
  double pixels_per_unit = 0.0;        // length unit -> pixels
  std::optional<PixelRect> colorbar;   // the gradient: bottom row colormap(0), top row colormap(1)
  std::array<double, 2> range{};       // the values at the bar's bottom and top
  std::vector<PixelRect> legend;       // category swatches, in the order of `legend_labels`
  std::vector<TextBox> labels;         // every text drawn: title, bar name and ticks, legend, ...
  std::optional<PixelRect> scale_bar;  // the bar itself
  double scale_bar_length = 0.0;       // length units
  std::size_t drawn = 0;               // particles drawn
  bool empty = false;                  // none in view: a note in the plot says so

  // Pixel position of image-plane point (u, v): x right, y down, pixel (i, j) covers
  // [i, i + 1) x [j, j + 1).
  [[nodiscard]] std::array<double, 2> to_pixel(double u, double v) const;
  // The label showing exactly `text`, or nullptr.
  [[nodiscard]] const TextBox* find_label(std::string_view text) const;
};

class FrameRenderer {
 public:
  // Throws std::invalid_argument on a size outside 1 ... 32767.
  explicit FrameRenderer(RenderSettings settings);
  ~FrameRenderer();
  FrameRenderer(FrameRenderer&&) noexcept;
  FrameRenderer& operator=(FrameRenderer&&) noexcept;

  // Draws `frame` into the renderer's image (reused from frame to frame). Throws
  // std::invalid_argument on inconsistent columns (a species index without a radius, columns
  // of different lengths).
  const FrameLayout& render(const FrameInput& frame);

  // The image as PNG (8-bit RGB).
  [[nodiscard]] std::string png() const;
  // Writes png() to `path` atomically (`path.tmp`, then renamed); RunError naming the file.
  void write_png(const std::string& path) const;

  [[nodiscard]] std::uint32_t pixel(int x, int y) const;  // 0xffRRGGBB
  [[nodiscard]] int width() const { return settings_.width; }
  [[nodiscard]] int height() const { return settings_.height; }
  [[nodiscard]] const FrameLayout& layout() const { return layout_; }
  [[nodiscard]] const RenderSettings& settings() const { return settings_; }
  [[nodiscard]] cairo_surface_t* surface() const { return surface_.get(); }

 private:
  struct SurfaceDeleter {
    void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
  };
  RenderSettings settings_;
  std::unique_ptr<cairo_surface_t, SurfaceDeleter> surface_;
  FrameLayout layout_;
  struct Scratch;  // buffers kept from frame to frame for their memory (frame_renderer.cpp)
  std::unique_ptr<Scratch> scratch_;
};

}  // namespace macromd
