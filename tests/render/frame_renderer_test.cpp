#include "macromd/render/frame_renderer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <numbers>

#include "macromd/core/error.hpp"
#include "render/render_test_support.hpp"

namespace macromd {
namespace {

using testing::color_difference;
using testing::hex;
using testing::read_png;
using testing::ScratchDir;

constexpr std::uint32_t kWhite = 0xffffffffu;

// A scene's columns, owned here; input() lends them to the renderer.
struct Scene {
  int dimension = 2;
  std::array<std::vector<double>, 3> x;
  std::vector<int> species;
  std::vector<double> radius = {0.5, 0.5, 0.7};
  std::vector<double> value;
  std::vector<ParticleStyle> style;
  bool by_species = true;
  std::array<double, 3> lo{0, 0, 0}, hi{10, 10, 10};
  std::string title;

  void add(double px, double py, double pz, int s, double v = 0.0,
           ParticleStyle st = ParticleStyle::kFree) {
    x[0].push_back(px);
    x[1].push_back(py);
    x[2].push_back(pz);
    species.push_back(s);
    value.push_back(v);
    style.push_back(st);
  }
  [[nodiscard]] FrameInput input() const {
    FrameInput in;
    in.dimension = dimension;
    for (int d = 0; d < 3; ++d) in.x[d] = x[d];
    in.species = species;
    in.species_radius = radius;
    if (by_species) {
      in.category = species;
      in.category_names = {"metal", "glass", "rubber"};
    } else {
      in.value = value;
      in.quantity = "speed";
    }
    in.style = style;
    in.box_lo = lo;
    in.box_hi = hi;
    in.title = title;
    return in;
  }
};

std::uint32_t pixel_at(const FrameRenderer& r, double u, double v) {
  const auto p = r.layout().to_pixel(u, v);
  return r.pixel(static_cast<int>(std::floor(p[0])), static_cast<int>(std::floor(p[1])));
}

// Whether any pixel of `rect` has colour `c` (within `tolerance` per channel).
bool rect_has_color(const FrameRenderer& r, const PixelRect& rect, std::uint32_t c,
                    int tolerance = 0) {
  for (int y = static_cast<int>(rect.y); y < static_cast<int>(rect.y + rect.height); ++y)
    for (int x = static_cast<int>(rect.x); x < static_cast<int>(rect.x + rect.width); ++x)
      if (color_difference(r.pixel(x, y), c) <= tolerance) return true;
  return false;
}

// Ink: a pixel clearly darker than the white background.
bool has_ink(const FrameRenderer& r, const PixelRect& rect) {
  for (int y = static_cast<int>(rect.y); y < static_cast<int>(rect.y + rect.height); ++y)
    for (int x = static_cast<int>(rect.x); x < static_cast<int>(rect.x + rect.width); ++x)
      if (testing::channel(r.pixel(x, y), 1) < 128) return true;
  return false;
}

TEST(FrameRenderer, SingleParticleAppearsAtItsPixelInItsSpeciesColour) {
  Scene scene;
  scene.add(3.0, 7.0, 0.0, 1);
  RenderSettings settings;
  settings.width = 240;
  settings.height = 200;
  settings.view = std::array<double, 4>{0, 0, 10, 10};
  FrameRenderer renderer(settings);
  const FrameLayout& layout = renderer.render(scene.input());

  EXPECT_EQ(layout.drawn, 1u);
  EXPECT_FALSE(layout.empty);
  // The view is square, so the plot is too, and y runs up: (3, 7) is left of centre, above it.
  EXPECT_DOUBLE_EQ(layout.plot.width, layout.plot.height);
  const auto centre = layout.to_pixel(3.0, 7.0);
  EXPECT_NEAR(centre[0], layout.plot.x + 0.3 * layout.plot.width, 1e-9);
  EXPECT_NEAR(centre[1], layout.plot.y + 0.3 * layout.plot.height, 1e-9);
  const std::uint32_t glass = pack(categorical_color(1));
  EXPECT_EQ(hex(pixel_at(renderer, 3.0, 7.0)), hex(glass));
  // Radius sigma/2 = 0.5: inside at 0.4, background at 0.65.
  EXPECT_EQ(hex(pixel_at(renderer, 3.4, 7.0)), hex(glass));
  EXPECT_EQ(hex(pixel_at(renderer, 3.0, 6.6)), hex(glass));
  EXPECT_EQ(hex(pixel_at(renderer, 3.65, 7.0)), hex(kWhite));
  EXPECT_EQ(hex(pixel_at(renderer, 7.0, 3.0)), hex(kWhite));
  // The legend names the species present, with its colour.
  ASSERT_NE(layout.find_label("glass"), nullptr);
  EXPECT_EQ(layout.find_label("metal"), nullptr);
  ASSERT_EQ(layout.legend.size(), 1u);
  const PixelRect& swatch = layout.legend[0];
  EXPECT_EQ(hex(renderer.pixel(static_cast<int>(swatch.x + 0.5 * swatch.width),
                               static_cast<int>(swatch.y + 0.5 * swatch.height))),
            hex(glass));
}

TEST(FrameRenderer, ParticleOutsideTheViewIsNotDrawn) {
  Scene scene;
  scene.add(5.0, 5.0, 0.0, 0);
  scene.add(12.0, 5.0, 0.0, 1);  // its disc ends at 11.5, beyond the view's 10
  RenderSettings settings;
  settings.width = 200;
  settings.height = 160;
  settings.view = std::array<double, 4>{0, 0, 10, 10};
  FrameRenderer renderer(settings);
  const FrameLayout& layout = renderer.render(scene.input());
  EXPECT_EQ(layout.drawn, 1u);
  EXPECT_TRUE(rect_has_color(renderer, layout.plot, pack(categorical_color(0))));
  EXPECT_FALSE(rect_has_color(renderer, layout.plot, pack(categorical_color(1)), 40));
}

TEST(FrameRenderer, ParticleAcrossTheViewEdgeIsClippedToThePlot) {
  Scene scene;
  scene.add(10.0, 5.0, 0.0, 1);  // half in view
  RenderSettings settings;
  settings.width = 200;
  settings.height = 160;
  settings.view = std::array<double, 4>{0, 0, 10, 10};
  FrameRenderer renderer(settings);
  const FrameLayout& layout = renderer.render(scene.input());
  EXPECT_EQ(layout.drawn, 1u);
  const auto c = layout.to_pixel(10.0, 5.0);
  const std::uint32_t glass = pack(categorical_color(1));
  EXPECT_EQ(hex(renderer.pixel(static_cast<int>(c[0]) - 2, static_cast<int>(c[1]))), hex(glass));
  // Right of the plot's frame line there is no particle colour.
  EXPECT_NE(hex(renderer.pixel(static_cast<int>(c[0]) + 2, static_cast<int>(c[1]))), hex(glass));
}

TEST(FrameRenderer, ColourBarSpansTheDataRange) {
  Scene scene;
  scene.by_species = false;
  scene.add(2.0, 2.0, 0.0, 0, 1.5);
  scene.add(5.0, 5.0, 0.0, 0, 4.0);
  scene.add(8.0, 8.0, 0.0, 0, 2.0);
  scene.add(30.0, 30.0, 0.0, 0, 100.0);  // out of view: not in the range
  RenderSettings settings;
  settings.width = 300;
  settings.height = 200;
  settings.view = std::array<double, 4>{0, 0, 10, 10};
  FrameRenderer renderer(settings);
  const FrameLayout& layout = renderer.render(scene.input());

  EXPECT_EQ(layout.range[0], 1.5);
  EXPECT_EQ(layout.range[1], 4.0);
  ASSERT_TRUE(layout.colorbar.has_value());
  const PixelRect& bar = *layout.colorbar;
  const int mid_x = static_cast<int>(bar.x + 0.5 * bar.width);
  const int bottom = static_cast<int>(bar.y + bar.height) - 1, top = static_cast<int>(bar.y);
  EXPECT_EQ(hex(renderer.pixel(mid_x, bottom)), hex(pack(settings.colormap(0.0))));
  EXPECT_EQ(hex(renderer.pixel(mid_x, top)), hex(pack(settings.colormap(1.0))));
  // The colour bar is outside the plot, and the extreme particles wear the end colours.
  EXPECT_GE(bar.x, layout.plot.x + layout.plot.width);
  EXPECT_EQ(hex(pixel_at(renderer, 2.0, 2.0)), hex(pack(settings.colormap(0.0))));
  EXPECT_EQ(hex(pixel_at(renderer, 5.0, 5.0)), hex(pack(settings.colormap(1.0))));
  EXPECT_LE(color_difference(pixel_at(renderer, 8.0, 8.0), pack(settings.colormap(0.2))), 2);

  // Labelled: the quantity, the ends at the bar's ends, the middle; each with ink in its box.
  for (const char* text : {"speed", "4", "2.75", "1.5"}) {
    const TextBox* label = layout.find_label(text);
    ASSERT_NE(label, nullptr) << text;
    EXPECT_TRUE(has_ink(renderer, label->box)) << text;
  }
  const auto row_centre = [](const TextBox* t) { return t->box.y + 0.5 * t->box.height; };
  EXPECT_NEAR(row_centre(layout.find_label("4")), top + 0.5, 1.0);
  EXPECT_NEAR(row_centre(layout.find_label("1.5")), bottom + 0.5, 1.0);
  EXPECT_GT(layout.find_label("4")->box.x, bar.x + bar.width);
}

TEST(FrameRenderer, DivergingRangeIsSymmetricAboutZero) {
  Scene scene;
  scene.by_species = false;
  scene.add(2.0, 2.0, 0.0, 0, -1.0);
  scene.add(8.0, 8.0, 0.0, 0, 3.0);
  RenderSettings settings;
  settings.colormap = *Colormap::named("diverging");
  FrameRenderer renderer(settings);
  const FrameLayout& layout = renderer.render(scene.input());
  EXPECT_EQ(layout.range[0], -3.0);
  EXPECT_EQ(layout.range[1], 3.0);
  EXPECT_LE(color_difference(pixel_at(renderer, 2.0, 2.0), pack(settings.colormap(1.0 / 3.0))), 2);
}

TEST(FrameRenderer, FixedRangeIsKeptAndValuesBeyondItClamp) {
  Scene scene;
  scene.by_species = false;
  scene.add(2.0, 2.0, 0.0, 0, 5.0);
  scene.add(8.0, 8.0, 0.0, 0, 50.0);
  RenderSettings settings;
  settings.range = std::array<double, 2>{0.0, 10.0};
  settings.colormap = *Colormap::named("magma");
  FrameRenderer renderer(settings);
  const FrameLayout& layout = renderer.render(scene.input());
  EXPECT_EQ(layout.range[0], 0.0);
  EXPECT_EQ(layout.range[1], 10.0);
  EXPECT_NE(layout.find_label("10"), nullptr);
  EXPECT_LE(color_difference(pixel_at(renderer, 2.0, 2.0), pack(settings.colormap(0.5))), 2);
  EXPECT_EQ(hex(pixel_at(renderer, 8.0, 8.0)), hex(pack(settings.colormap(1.0))));
}

TEST(FrameRenderer, ToolsAndFixedGroupsAreGreyWhateverTheColouring) {
  for (const bool by_species : {true, false}) {
    Scene scene;
    scene.by_species = by_species;
    scene.add(2.0, 2.0, 0.0, 0, 1.0, ParticleStyle::kTool);
    scene.add(5.0, 5.0, 0.0, 0, 2.0, ParticleStyle::kFixed);
    scene.add(8.0, 8.0, 0.0, 0, 3.0);
    RenderSettings settings;
    settings.width = 300;
    settings.height = 300;
    settings.view = std::array<double, 4>{0, 0, 10, 10};
    FrameRenderer renderer(settings);
    const FrameLayout& layout = renderer.render(scene.input());
    EXPECT_EQ(hex(pixel_at(renderer, 2.0, 2.0)), hex(pack(kToolColor)));
    EXPECT_EQ(hex(pixel_at(renderer, 5.0, 5.0)), hex(pack(kFixedColor)));
    EXPECT_EQ(hex(pixel_at(renderer, 5.45, 5.0)), hex(pack(kFixedRimColor)));  // the rim
    if (by_species) {
      EXPECT_NE(layout.find_label("tool"), nullptr);
      EXPECT_NE(layout.find_label("fixed"), nullptr);
    } else {
      // Prescribed motion does not stretch the colour range: only the free particle counts.
      EXPECT_EQ(layout.range[0], 3.0);
      EXPECT_EQ(layout.range[1], 3.0);
    }
  }
}

TEST(FrameRenderer, SubPixelParticleKeepsItsArea) {
  Scene scene;
  scene.radius = {0.5};
  scene.add(50.3, 49.1, 0.0, 0);
  RenderSettings settings;
  settings.width = 200;
  settings.height = 200;
  settings.scale_bar = false;
  settings.view = std::array<double, 4>{0, 0, 100, 100};
  FrameRenderer renderer(settings);
  const FrameLayout& layout = renderer.render(scene.input());
  const double r = 0.5 * layout.pixels_per_unit;
  ASSERT_LT(r, 1.0);
  // Coverage per pixel from the blend white + (colour - white) a, summed over the plot.
  const std::uint32_t c = pack(categorical_color(0));
  const int red = testing::channel(c, 0);
  double covered = 0.0;
  for (int y = static_cast<int>(layout.plot.y); y < layout.plot.y + layout.plot.height; ++y)
    for (int x = static_cast<int>(layout.plot.x); x < layout.plot.x + layout.plot.width; ++x)
      covered += (255.0 - testing::channel(renderer.pixel(x, y), 0)) / (255.0 - red);
  EXPECT_NEAR(covered, std::numbers::pi * r * r, 0.05 * std::numbers::pi * r * r + 0.02);
}

TEST(FrameRenderer, ImageHasTheAskedSize) {
  ScratchDir dir;
  Scene scene;
  scene.add(5.0, 5.0, 0.0, 0);
  RenderSettings settings;
  settings.width = 321;
  settings.height = 123;
  FrameRenderer renderer(settings);
  renderer.render(scene.input());
  const std::string path = dir.file("frame.png");
  renderer.write_png(path);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  const auto png = read_png(path);
  ASSERT_TRUE(png.ok);
  EXPECT_EQ(png.width, 321);
  EXPECT_EQ(png.height, 123);
  // What was written is what was drawn.
  const auto c = renderer.layout().to_pixel(5.0, 5.0);
  EXPECT_EQ(hex(png.at(static_cast<int>(c[0]), static_cast<int>(c[1]))),
            hex(pack(categorical_color(0))));
}

TEST(FrameRenderer, EmptyFrameStillWritesAValidPngWithANote) {
  ScratchDir dir;
  for (const bool by_species : {true, false}) {
    Scene scene;
    scene.by_species = by_species;
    RenderSettings settings;
    settings.width = 200;
    settings.height = 150;
    FrameRenderer renderer(settings);
    const FrameLayout& layout = renderer.render(scene.input());
    EXPECT_TRUE(layout.empty);
    EXPECT_EQ(layout.drawn, 0u);
    const TextBox* note = layout.find_label("no particles in view");
    ASSERT_NE(note, nullptr);
    EXPECT_TRUE(has_ink(renderer, note->box));
    const std::string path = dir.file(by_species ? "species.png" : "value.png");
    renderer.write_png(path);
    const auto png = read_png(path);
    ASSERT_TRUE(png.ok);
    EXPECT_EQ(png.width, 200);
    EXPECT_EQ(png.height, 150);
  }
}

TEST(FrameRenderer, WritingWhereNoFolderIsRaisesRunErrorNamingTheFile) {
  Scene scene;
  FrameRenderer renderer(RenderSettings{});
  renderer.render(scene.input());
  const std::string path = "/nonexistent-macromd-folder/frame.png";
  try {
    renderer.write_png(path);
    FAIL() << "no error";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-macromd-folder/frame.png"),
              std::string::npos)
        << e.what();
  }
}

TEST(FrameRenderer, TitleAndScaleBarAreLaidOutAndInked) {
  Scene scene;
  scene.title = "squeeze   step 100   t = 0.5";
  scene.add(5.0, 5.0, 0.0, 0);
  RenderSettings settings;
  settings.view = std::array<double, 4>{0, 0, 40, 30};
  FrameRenderer renderer(settings);
  const FrameLayout& layout = renderer.render(scene.input());
  const TextBox* title = layout.find_label(scene.title);
  ASSERT_NE(title, nullptr);
  EXPECT_TRUE(has_ink(renderer, title->box));
  EXPECT_LE(title->box.y + title->box.height, layout.plot.y);
  ASSERT_TRUE(layout.scale_bar.has_value());
  // A 1-2-5 length of at most a quarter of the view, drawn to scale, in black.
  EXPECT_EQ(layout.scale_bar_length, 10.0);
  EXPECT_NEAR(layout.scale_bar->width, 10.0 * layout.pixels_per_unit, 0.5);
  EXPECT_GE(layout.scale_bar->y, layout.plot.y + layout.plot.height);
  const TextBox* label = layout.find_label("10 σ");
  ASSERT_NE(label, nullptr);
  EXPECT_TRUE(has_ink(renderer, label->box));
  EXPECT_TRUE(rect_has_color(renderer, *layout.scale_bar, 0xff1a1a1au, 2));
}

TEST(FrameRenderer, AutoViewFitsTheBoxWithItsAspect) {
  Scene scene;
  scene.lo = {0, 0, 0};
  scene.hi = {40, 10, 0};
  scene.add(1.0, 1.0, 0.0, 0);
  RenderSettings settings;
  settings.width = 800;
  settings.height = 600;
  FrameRenderer renderer(settings);
  const FrameLayout& layout = renderer.render(scene.input());
  // The box plus a particle radius (0.7, the largest species) on each side.
  EXPECT_DOUBLE_EQ(layout.view[0], -0.7);
  EXPECT_DOUBLE_EQ(layout.view[3], 10.7);
  EXPECT_NEAR(layout.plot.width / layout.plot.height, 41.4 / 11.4, 0.02);
  EXPECT_LE(layout.plot.x + layout.plot.width, 800.0);
}

// ---- 3D ----

Scene two_in_line(const std::array<double, 3>& near, const std::array<double, 3>& far) {
  Scene scene;
  scene.dimension = 3;
  scene.radius = {1.0, 1.0};
  scene.add(near[0], near[1], near[2], 1);  // orange, first in the input
  scene.add(far[0], far[1], far[2], 0);     // blue
  return scene;
}

// Orange (#ff7f0e) rather than blue (#1f77b4), however shaded.
bool looks_orange(std::uint32_t c) { return testing::channel(c, 0) > testing::channel(c, 2); }

TEST(FrameRenderer, NearParticleCoversAFarOneAtTheSameProjectedSpot) {
  struct Case {
    const char* view;
    std::array<double, 3> near, far;
    double u, v;  // where both appear
  };
  for (const Case& c :
       {Case{"z", {5, 5, 8}, {5, 5, 2}, 5, 5}, Case{"x", {8, 4, 6}, {2, 4, 6}, 4, 6},
        Case{"y", {3, 2, 6}, {3, 8, 6}, 3, 6}}) {
    Scene scene = two_in_line(c.near, c.far);
    RenderSettings settings;
    settings.projection = *axis_projection(c.view);
    FrameRenderer renderer(settings);
    renderer.render(scene.input());
    EXPECT_TRUE(looks_orange(pixel_at(renderer, c.u, c.v)))
        << c.view << ": " << hex(pixel_at(renderer, c.u, c.v));
    // Swapped depths: the blue one is nearer now.
    scene = two_in_line(c.far, c.near);
    renderer.render(scene.input());
    EXPECT_FALSE(looks_orange(pixel_at(renderer, c.u, c.v))) << c.view;
  }
}

TEST(FrameRenderer, DirectionVectorLooksFromItsSide) {
  // From below (camera on the -z side): the lower particle is the near one.
  Scene scene = two_in_line({5, 5, 2}, {5, 5, 8});
  RenderSettings settings;
  settings.projection = *direction_projection({0, 0, -1});
  FrameRenderer renderer(settings);
  renderer.render(scene.input());
  const auto& p = renderer.settings().projection;
  EXPECT_TRUE(
      looks_orange(pixel_at(renderer, 5 * p.right[0] + 5 * p.right[1], 5 * p.up[0] + 5 * p.up[1])));
  // The basis is right-handed (never a mirror image) for any direction.
  for (const std::array<double, 3> d : {std::array<double, 3>{1, 2, 3}, {0, 0, 1}, {-1, 0, 0}}) {
    const auto q = *direction_projection(d);
    const std::array<double, 3> n = {q.right[1] * q.up[2] - q.right[2] * q.up[1],
                                     q.right[2] * q.up[0] - q.right[0] * q.up[2],
                                     q.right[0] * q.up[1] - q.right[1] * q.up[0]};
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(n[k], q.toward_viewer[k], 1e-12);
  }
  EXPECT_FALSE(direction_projection({0, 0, 0}).has_value());
  EXPECT_FALSE(axis_projection("w").has_value());
}

TEST(FrameRenderer, FarParticlesAreDarkerAndSpheresShaded) {
  Scene scene;
  scene.dimension = 3;
  scene.radius = {1.0};
  scene.add(2, 5, 9, 0);  // near
  scene.add(8, 5, 1, 0);  // far
  RenderSettings settings;
  settings.width = 400;
  settings.height = 400;
  settings.projection = *axis_projection("z");
  FrameRenderer renderer(settings);
  renderer.render(scene.input());
  const auto brightness = [](std::uint32_t c) {
    return testing::channel(c, 0) + testing::channel(c, 1) + testing::channel(c, 2);
  };
  EXPECT_GT(brightness(pixel_at(renderer, 2, 5)), brightness(pixel_at(renderer, 8, 5)));
  // Lit from the upper left: that side of a sphere is brighter than the lower right.
  EXPECT_GT(brightness(pixel_at(renderer, 1.6, 5.4)), brightness(pixel_at(renderer, 2.4, 4.6)));
}

TEST(FrameRenderer, SliceRemovesParticlesOutsideTheSlab) {
  Scene scene;
  scene.dimension = 3;
  scene.add(3, 5, 2, 0);
  scene.add(7, 5, 8, 1);
  RenderSettings settings;
  settings.projection = *axis_projection("z");
  settings.slice = std::array<double, 2>{0.0, 5.0};
  FrameRenderer renderer(settings);
  const FrameLayout& layout = renderer.render(scene.input());
  EXPECT_EQ(layout.drawn, 1u);
  EXPECT_NE(hex(pixel_at(renderer, 3, 5)), hex(kWhite));
  EXPECT_EQ(hex(pixel_at(renderer, 7, 5)), hex(kWhite));
  // Along y, the slab keeps y in [4, 6]: both particles.
  settings.projection = *axis_projection("y");
  settings.slice = std::array<double, 2>{4.0, 6.0};
  FrameRenderer side(settings);
  EXPECT_EQ(side.render(scene.input()).drawn, 2u);
  settings.slice = std::array<double, 2>{6.0, 9.0};
  FrameRenderer none(settings);
  EXPECT_TRUE(none.render(scene.input()).empty);
}

TEST(FrameRenderer, TinyAndThinImagesStillRender) {
  ScratchDir dir;
  for (const bool three_d : {false, true}) {
    for (const bool by_species : {true, false}) {
      Scene scene;
      scene.dimension = three_d ? 3 : 2;
      scene.by_species = by_species;
      scene.title = "a long title that cannot fit";
      for (int k = 0; k < 20; ++k) scene.add(0.5 * k, 0.3 * k, 0.4 * k, k % 3, 0.1 * k);
      for (const auto& [w, h] : {std::pair{1, 1}, {16, 16}, {16, 300}, {300, 16}, {40, 30}}) {
        RenderSettings settings;
        settings.width = w;
        settings.height = h;
        FrameRenderer renderer(settings);
        renderer.render(scene.input());
        const std::string path = dir.file("tiny.png");
        renderer.write_png(path);
        const auto png = read_png(path);
        ASSERT_TRUE(png.ok) << w << " x " << h;
        EXPECT_EQ(png.width, w);
        EXPECT_EQ(png.height, h);
      }
    }
  }
}

TEST(FrameRenderer, InconsistentColumnsAreRefused) {
  Scene scene;
  scene.add(1, 1, 0, 5);  // no radius for species 5
  FrameRenderer renderer(RenderSettings{});
  EXPECT_THROW(renderer.render(scene.input()), std::invalid_argument);
  RenderSettings tiny;
  tiny.width = 0;
  EXPECT_THROW(FrameRenderer{tiny}, std::invalid_argument);
  RenderSettings inverted;
  inverted.view = std::array<double, 4>{10, 0, 0, 10};
  FrameRenderer backwards(inverted);
  EXPECT_THROW(backwards.render(Scene{}.input()), std::invalid_argument);
}

// ---- Golden images ----
//
// Reference scenes compared with PNGs committed in tests/render/golden/. Text boxes are left
// out of the comparison (glyphs depend on the installed fonts; the layout does not). After an
// intended change of the picture, regenerate and look at the new files before committing:
//   MACROMD_REGENERATE_GOLDEN=1 ./build/release/tests/test_render --gtest_filter='*Golden*'

Scene reference_scene_2d() {
  Scene scene;
  scene.by_species = false;
  scene.title = "reference   step 1000   t = 5";
  scene.lo = {0, 0, 0};
  scene.hi = {24, 14, 0};
  // A hexagonal slab of two species with a fixed floor row and a tool row on top; the value
  // is a smooth field, so every part of the colour map shows.
  for (int row = 0; row < 13; ++row) {
    for (int col = 0; col < 22; ++col) {
      const double x = 1.0 + col + 0.5 * (row % 2), y = 0.8 + row * 0.866;
      const ParticleStyle st = row == 0    ? ParticleStyle::kFixed
                               : row == 12 ? ParticleStyle::kTool
                                           : ParticleStyle::kFree;
      scene.add(x, y, 0.0, (col / 7) % 2, std::sin(0.3 * x) * std::cos(0.4 * y) + 0.05 * x, st);
    }
  }
  return scene;
}

Scene reference_scene_3d() {
  Scene scene;
  scene.dimension = 3;
  scene.title = "reference 3D";
  scene.lo = {0, 0, 0};
  scene.hi = {8, 8, 8};
  scene.radius = {0.6, 0.45};
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      for (int k = 0; k < 6; ++k)
        scene.add(1.0 + 1.2 * i + 0.1 * k, 1.0 + 1.2 * j + 0.05 * k, 1.0 + 1.2 * k,
                  (i + j + k) % 2);
  return scene;
}

void compare_with_golden(const FrameRenderer& renderer, const std::string& name) {
  const std::string golden = std::string(MACROMD_TEST_DATA) + "/golden/" + name;
  if (std::getenv("MACROMD_REGENERATE_GOLDEN") != nullptr) {
    // Regenerating: write the new reference, then compare against it as usual below.
    renderer.write_png(golden);
    std::printf("regenerated %s\n", golden.c_str());
  }
  const auto expected = read_png(golden);
  ASSERT_TRUE(expected.ok) << "cannot read " << golden;
  ASSERT_EQ(expected.width, renderer.width());
  ASSERT_EQ(expected.height, renderer.height());
  const auto in_text = [&](int x, int y) {
    for (const TextBox& t : renderer.layout().labels)
      if (x >= t.box.x - 2 && x < t.box.x + t.box.width + 2 && y >= t.box.y - 2 &&
          y < t.box.y + t.box.height + 2)
        return true;
    return false;
  };
  // Tolerance: a channel may differ by 3 levels anywhere (rounding in another libm or pixman);
  // beyond that, at most 0.1 % of the pixels (antialiasing of the frame lines).
  long compared = 0, differing = 0;
  int worst = 0;
  for (int y = 0; y < renderer.height(); ++y) {
    for (int x = 0; x < renderer.width(); ++x) {
      if (in_text(x, y)) continue;
      ++compared;
      const int d = color_difference(renderer.pixel(x, y), expected.at(x, y));
      worst = std::max(worst, d);
      if (d > 3) ++differing;
    }
  }
  EXPECT_GT(compared, renderer.width() * renderer.height() / 2);
  if (differing > compared / 1000) {
    const std::string actual =
        (std::filesystem::temp_directory_path() / ("actual_" + name)).string();
    renderer.write_png(actual);
    ADD_FAILURE() << differing << " of " << compared << " pixels differ by more than 3 (worst "
                  << worst << ") from " << golden << "; this picture: " << actual;
  }
}

TEST(FrameRendererGolden, ReferenceScene2dMatches) {
  RenderSettings settings;
  settings.width = 360;
  settings.height = 220;
  FrameRenderer renderer(settings);
  renderer.render(reference_scene_2d().input());
  compare_with_golden(renderer, "reference_2d.png");
}

TEST(FrameRendererGolden, ReferenceScene3dMatches) {
  RenderSettings settings;
  settings.width = 240;
  settings.height = 200;
  settings.projection = *direction_projection({1.0, -0.8, 0.6});
  FrameRenderer renderer(settings);
  renderer.render(reference_scene_3d().input());
  compare_with_golden(renderer, "reference_3d.png");
}

}  // namespace
}  // namespace macromd
