// Field maps: the plane of cells drawn (2D grid, 3D slices along each axis) and the picture,
// read back through cairo's PNG reader: its size, the colours of the lowest and highest cell,
// grey for cells without a value.
#include "macromd/render/field_map.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

#include "macromd/render/colormap.hpp"
#include "render/render_test_support.hpp"
#include "support/temp_dir.hpp"

namespace macromd {
namespace {

// A window whose column `id` holds each cell's flat index, and velocity (1, 0[, 0]).
FieldWindow indexed_window(int dimension, std::array<std::int64_t, 3> cells) {
  FieldWindow w;
  w.step = 500;
  w.time = 2.5;
  const std::vector<double> lo(3, 0.0), hi = {2.0 * cells[0], 1.0 * cells[1], 3.0 * cells[2]};
  w.grid = FieldGrid::over_box(dimension, lo, hi, {2.0, 1.0, 3.0});
  const std::size_t n = w.grid.size();
  w.table.rows = n;
  FieldColumn id{"id", {}}, vx{"velocity_x", {}}, vy{"velocity_y", {}}, vz{"velocity_z", {}};
  for (std::size_t b = 0; b < n; ++b) {
    id.values.push_back(static_cast<double>(b));
    vx.values.push_back(1.0);
    vy.values.push_back(0.0);
    vz.values.push_back(0.0);
  }
  w.table.columns = {id, vx, vy};
  if (dimension == 3) w.table.columns.push_back(vz);
  return w;
}

TEST(FieldMap, PlaneOf2DGridHasRowZeroAtTheLowerFace) {
  const FieldWindow w = indexed_window(2, {4, 3, 1});
  const FieldPlane p = field_plane(w, "id", FieldMapSettings{});
  ASSERT_EQ(p.width, 4);
  ASSERT_EQ(p.height, 3);
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 4; ++col) EXPECT_EQ(p.value[row * 4 + col], col + 4 * row);
  const FieldPlane speed = field_plane(w, "speed", FieldMapSettings{});
  EXPECT_EQ(speed.value[5], 1.0);
}

TEST(FieldMap, SlicesOf3DGridPickTheLayerHoldingThePosition) {
  const FieldWindow w = indexed_window(3, {4, 3, 5});  // cells 2 x 1 x 3 sigma
  FieldMapSettings s;
  s.slice_axis = 1;
  s.slice_position = 2.5;  // y layer 2
  const FieldPlane p = field_plane(w, "id", s);
  ASSERT_EQ(p.width, 4);   // x
  ASSERT_EQ(p.height, 5);  // z
  EXPECT_EQ(p.axes, (std::array<int, 2>{0, 2}));
  for (int z = 0; z < 5; ++z)
    for (int x = 0; x < 4; ++x) EXPECT_EQ(p.value[z * 4 + x], x + 4 * (2 + 3 * z));
  s.slice_axis = 0;
  s.slice_position.reset();  // box centre: x = 4, layer 2
  const FieldPlane q = field_plane(w, "id", s);
  EXPECT_EQ(q.axes, (std::array<int, 2>{1, 2}));
  EXPECT_EQ(q.value[0], 2);
  EXPECT_EQ(q.value[1], 2 + 4);  // next y
}

TEST(FieldMap, PictureShowsTheRangeEndsAndGreyForCellsWithoutValue) {
  FieldWindow w = indexed_window(2, {4, 3, 1});
  w.table.columns[0].values[5] = std::numeric_limits<double>::quiet_NaN();
  FieldMapSettings s;
  s.size = {320, 200};
  const FieldPlane p = field_plane(w, "id", s);
  testing::TempDir dir;
  const std::string path = dir.file("map.png");
  std::ofstream(path, std::ios::binary) << render_field_map(p, "title", "id (1)", s, true);
  const auto image = testing::read_png(path);
  ASSERT_TRUE(image.ok);
  EXPECT_EQ(image.width, 320);
  EXPECT_EQ(image.height, 200);
  const Colormap map = *Colormap::named("viridis");
  // Within 2 of 255 per channel: cairo rounds colours through 16 bits, pack() directly.
  const auto near = [](std::uint32_t a, std::uint32_t b) {
    for (int shift = 0; shift < 24; shift += 8)
      if (std::abs(static_cast<int>((a >> shift) & 0xff) - static_cast<int>((b >> shift) & 0xff)) >
          2)
        return false;
    return true;
  };
  int low = 0, high = 0, grey = 0;
  for (const std::uint32_t px : image.pixels) {
    low += near(px, pack(map(0.0)));
    high += near(px, pack(map(1.0)));
    grey += near(px, pack(Rgb{0.85, 0.85, 0.85}));
  }
  EXPECT_GT(low, 100);   // cell 0 (value 0), the lowest
  EXPECT_GT(high, 100);  // cell 11, the highest
  EXPECT_GT(grey, 100);  // cell 5, no value
}

}  // namespace
}  // namespace macromd
