// Walls and outlines over the pictures (observe/overlays, render/overlay_drawing): the convex
// hull of a body, a wall drawn as a dark line where it stands and hatched on the side away from
// the material, in frames and in field maps; an outline drawn around its body on a field map.
#include "macromd/observe/overlays.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "macromd/render/field_map.hpp"
#include "macromd/render/frame_renderer.hpp"
#include "render/render_test_support.hpp"
#include "support/temp_dir.hpp"

namespace macromd {
namespace {

bool dark(std::uint32_t c) { return testing::channel(c, 1) < 90; }

TEST(Overlays, ConvexHullOfASquareWithInteriorPointsIsItsFourCornersCounterClockwise) {
  const auto hull = convex_hull({{0, 0}, {2, 0}, {1, 1}, {2, 2}, {0, 2}, {1, 0}, {0.5, 1.5}});
  ASSERT_EQ(hull.size(), 4u);
  const std::array<double, 2> expected[] = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(hull[k][0], expected[k][0]);
    EXPECT_EQ(hull[k][1], expected[k][1]);
  }
}

TEST(Overlays, CollectedFromASystemHoldWallsAndTheToolsAndNamedBodiesOutlines) {
  System<2> system;
  system.groups.push_back({.name = "tool", .motion = Motion::kKinematic});
  system.groups.push_back({.name = "slab"});
  system.groups.push_back({.name = "object"});
  for (int g = 0; g < 4; ++g)
    for (int i = 0; i < 3; ++i) {
      Vec<2> x{};
      x[0] = 10.0 * g + i;
      x[1] = i % 2;
      system.particles.add(x, Vec<2>{}, 0, g * 3 + i, g);
    }
  Wall floor;
  floor.axis = 1;
  floor.position = -1.0;
  floor.side = WallSide::kLo;
  system.walls.push_back(floor);
  const Overlays o = collect_overlays(system, {"object"});
  ASSERT_EQ(o.walls.size(), 1u);
  EXPECT_EQ(o.walls[0].axis, 1);
  EXPECT_EQ(o.walls[0].position, -1.0);
  ASSERT_EQ(o.outlines.size(), 2u);  // the tool, always; the object, named; not the slab
  EXPECT_EQ(o.outlines[0].name, "tool");
  EXPECT_TRUE(o.outlines[0].tool);
  EXPECT_EQ(o.outlines[1].name, "object");
  EXPECT_FALSE(o.outlines[1].tool);
  EXPECT_EQ(o.outlines[1].hull.size(), 3u);
}

// A floor at y = 3 in a 10 x 10 view, no particles near it: dark pixels on the line, hatches
// below it (away from the material above), none a few pixels above it.
TEST(Overlays, FrameDrawsAFloorWithItsHatchesBelowIt) {
  std::vector<double> x = {8.0}, y = {8.0}, z = {0.0};
  std::vector<int> species = {0};
  FrameInput in;
  in.x = {x, y, z};
  in.species = species;
  in.species_radius = {0.5};
  Overlays overlays;
  overlays.walls.push_back({1, 3.0, WallSide::kLo});
  in.overlays = &overlays;
  RenderSettings s;
  s.width = 400;
  s.height = 400;
  s.view = std::array<double, 4>{0, 0, 10, 10};
  FrameRenderer r(s);
  const FrameLayout& layout = r.render(in);
  const auto on = layout.to_pixel(5.0, 3.0);
  const auto below = layout.to_pixel(5.0, 2.9), above = layout.to_pixel(5.0, 3.3);
  const auto dark_in_row = [&](double py) {
    int n = 0;
    for (int px = static_cast<int>(layout.plot.x) + 2; px < layout.plot.x + layout.plot.width - 2;
         ++px)
      n += dark(r.pixel(px, static_cast<int>(py)));
    return n;
  };
  EXPECT_GT(dark_in_row(on[1]), 0.9 * layout.plot.width);  // the line, across the view
  EXPECT_GT(dark_in_row(below[1]), 10);                    // hatches
  EXPECT_EQ(dark_in_row(above[1]), 0);
  // Without overlays, the same row is white.
  in.overlays = nullptr;
  r.render(in);
  EXPECT_EQ(dark_in_row(on[1]), 0);
}

// A field map with a wall at x = 5 (acting on both sides: no hatch) and an object outlined
// around cells (2, 2)-(6, 4): dark pixels along the wall's column and the outline's edges.
TEST(Overlays, FieldMapDrawsWallsAndOutlines) {
  FieldWindow w;
  w.grid = FieldGrid::over_box(2, {0, 0, 0}, {10, 10, 1}, {1, 1, 1});
  w.table.rows = w.grid.size();
  w.table.columns = {{"id", std::vector<double>(w.grid.size(), 1.0)}};
  w.overlays.walls.push_back({0, 5.0, WallSide::kBoth});
  w.overlays.outlines.push_back({"object", false, {{2, 2}, {6, 2}, {6, 4}, {2, 4}}});
  FieldMapSettings s;
  s.size = {400, 400};
  s.range = std::array<double, 2>{0.0, 2.0};  // uniform cells, mid-colour
  const FieldPlane p = field_plane(w, "id", s);
  ASSERT_EQ(p.overlays.walls.size(), 1u);
  ASSERT_EQ(p.overlays.outlines.size(), 1u);
  testing::TempDir dir;
  const std::string path = dir.file("map.png");
  std::ofstream(path, std::ios::binary) << render_field_map(p, "t", "id", s, false);
  const auto image = testing::read_png(path);
  ASSERT_TRUE(image.ok);
  // The map's pixels: find the columns of the darkest pixels in the middle row of the map.
  int dark_columns = 0, white_pixels = 0;
  for (int px = 0; px < image.width; ++px) dark_columns += dark(image.at(px, 200));
  for (const std::uint32_t c : image.pixels)
    white_pixels += testing::color_difference(c, 0xffffffffu) < 10;
  EXPECT_GT(dark_columns, 0);  // the wall crosses the middle row
  // Without overlays the map has no dark column in that row (mid-colour cells).
  FieldPlane bare = p;
  bare.overlays = {};
  const std::string bare_path = dir.file("bare.png");
  std::ofstream(bare_path, std::ios::binary) << render_field_map(bare, "t", "id", s, false);
  const auto plain = testing::read_png(bare_path);
  int plain_dark = 0, plain_white = 0;
  for (int px = 0; px < plain.width; ++px) plain_dark += dark(plain.at(px, 200));
  for (const std::uint32_t c : plain.pixels)
    plain_white += testing::color_difference(c, 0xffffffffu) < 10;
  EXPECT_LT(plain_dark, dark_columns);
  EXPECT_GT(white_pixels, plain_white);  // the outline's white line
}

}  // namespace
}  // namespace macromd
