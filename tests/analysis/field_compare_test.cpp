// The field CSV reader and `compare`'s differences against values known exactly: a grid
// against itself, a field plus a constant, linear ramps on grids of different resolution.
#include "macromd/analysis/field_compare.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "macromd/analysis/field_statistics.hpp"
#include "macromd/core/error.hpp"
#include "macromd/io/field_csv_reader.hpp"
#include "support/field_grids.hpp"
#include "support/temp_dir.hpp"

namespace macromd {
namespace {

using testing::make_field_grid;

const testing::FieldFunction kWavy = [](const std::vector<double>& r) {
  return 0.8 + 0.1 * std::sin(r[0]) * std::cos(0.5 * r[1]);
};

TEST(FieldCsv, RoundTripsEveryValueAndTheMetadata) {
  testing::TempDir dir;
  const FieldData g = make_field_grid({0, 0}, {50, 40}, {25, 20}, {{"number_density", kWavy}}, 1000,
                                      5.0, [](const auto& r) { return r[0] < 2; });
  const std::string path = testing::write_window(dir.path(), g);
  EXPECT_EQ(std::filesystem::path(path).filename(), "window_000001000.csv");
  const FieldData back = read_field_csv(path);
  EXPECT_EQ(back.dimension, 2);
  EXPECT_EQ(back.step, 1000);
  EXPECT_EQ(back.time, 5.0);
  EXPECT_EQ(back.cells, (std::vector<int>{25, 20}));
  EXPECT_EQ(back.hi, (std::vector<double>{50, 40}));
  EXPECT_EQ(back.columns, g.columns);
  EXPECT_EQ(back.field_names(), std::vector<std::string>{"number_density"});
  for (std::size_t c = 0; c < g.columns.size(); ++c)
    for (std::size_t k = 0; k < g.cell_count(); ++k) {
      if (std::isnan(g.values[c][k])) {
        EXPECT_TRUE(std::isnan(back.values[c][k]));
      } else {
        EXPECT_EQ(back.values[c][k], g.values[c][k]) << g.columns[c] << " cell " << k;
      }
    }
  EXPECT_FALSE(back.valid(0));
  EXPECT_TRUE(back.valid(1));
}

TEST(FieldCsv, LooksColumnsUpByNameWhateverTheirOrder) {
  testing::TempDir dir;
  const std::string path = dir.file("window_000000010.csv");
  std::ofstream(path) << "# macromd field 1\n# dimension = 2\n# step = 10\n# time = 0.05\n"
                         "# samples = 1\n# lo = 0 0\n# hi = 2 1\n# cells = 2 1\n"
                         "# cell_size = 1 1\n# min_samples = 0\n"
                         "temperature,valid,x,samples,y,extra\n"
                         "0.5,1,0.5,3,0.5,7\n0.25,1,1.5,3,0.5,8\n";
  const FieldData g = read_field_csv(path);
  EXPECT_EQ(g.column("temperature"), (std::vector<double>{0.5, 0.25}));
  EXPECT_EQ(g.field_names(), (std::vector<std::string>{"temperature", "extra"}));
}

TEST(FieldCsv, MalformedFilesAreInputErrorsAtTheirLine) {
  testing::TempDir dir;
  const std::string path = dir.file("bad.csv");
  const std::string head =
      "# macromd field 1\n# dimension = 2\n# step = 10\n# time = 0.05\n# lo = 0 0\n"
      "# hi = 2 1\n# cells = 2 1\nx,y,valid,number_density\n";
  for (const auto& [body, line] :
       std::vector<std::pair<std::string, int>>{{"0.5,0.5,1,1\n1.5,0.5,1\n", 10},
                                                {"0.5,0.5,1,abc\n1.5,0.5,1,1\n", 9},
                                                {"0.5,0.5,1,1\n", 8}}) {
    std::ofstream(path) << head << body;
    try {
      (void)read_field_csv(path);
      FAIL() << body;
    } catch (const InputError& e) {
      EXPECT_EQ(e.where().file, path);
      EXPECT_EQ(e.where().line, line) << e.what();
    }
  }
  std::ofstream(path) << "step,time\n1,2\n";
  EXPECT_THROW((void)read_field_csv(path), InputError);
}

TEST(FieldCompare, AGridAgainstItselfIsExactlyZero) {
  const FieldData g = make_field_grid({0, 0}, {50, 40}, {25, 20},
                                      {{"number_density", kWavy}, {"temperature", kWavy}}, 100, 0.5,
                                      [](const auto& r) { return r[1] > 35; });
  for (const FieldDifference& d : compare_fields(g, g)) {
    EXPECT_EQ(d.l1, 0.0) << d.field;
    EXPECT_EQ(d.l2, 0.0);
    EXPECT_EQ(d.linf, 0.0);
    EXPECT_EQ(d.cells, 25u * 18u);  // the two top rows are invalid
  }
}

TEST(FieldCompare, AFieldShiftedByAConstantDiffersByThatConstant) {
  const double c = 0.125;
  const FieldData a = make_field_grid({0, 0}, {50, 40}, {25, 20}, {{"temperature", kWavy}});
  const FieldData b = make_field_grid(
      {0, 0}, {50, 40}, {25, 20}, {{"temperature", [&](const auto& r) { return kWavy(r) + c; }}});
  const FieldDifference d = compare_fields(a, b).at(0);
  EXPECT_NEAR(d.l1, c, 1e-15);
  EXPECT_NEAR(d.l2, c, 1e-15);
  EXPECT_NEAR(d.linf, c, 1e-15);
  EXPECT_EQ(d.cells, 500u);
}

TEST(FieldCompare, LinearRampsOnDifferentGridsAndBoxesMeetInScaledCoordinates) {
  // a on a fine 40 x 30 grid of a 100 x 60 box, b on a coarse 10 x 6 grid of a 50 x 30 box.
  // In scaled coordinates s both are ramps: a = 2 s_x + s_y, b = 2 s_x + 3 s_y + 0.5. Linear
  // interpolation is exact for a ramp and the coarse centres lie inside the fine ones, so on
  // the coarse centres (s_y = (j + 1/2) / 6) the difference is |2 s_y + 0.5|.
  const FieldData a =
      make_field_grid({0, 0}, {100, 60}, {40, 30},
                      {{"velocity_x", [](const auto& r) { return 2 * r[0] / 100 + r[1] / 60; }}});
  const FieldData b = make_field_grid(
      {0, 0}, {50, 30}, {10, 6},
      {{"velocity_x", [](const auto& r) { return 2 * r[0] / 50 + 3 * r[1] / 30 + 0.5; }}});
  EXPECT_EQ(coarser_grid(a, b), 1);
  double l1 = 0, l2 = 0, linf = 0;
  for (int j = 0; j < 6; ++j) {
    const double diff = 2 * (j + 0.5) / 6 + 0.5;
    l1 += diff / 6;
    l2 += diff * diff / 6;
    linf = std::max(linf, diff);
  }
  for (const auto& [x, y] : {std::pair{&a, &b}, std::pair{&b, &a}}) {
    const FieldDifference d = compare_fields(*x, *y).at(0);
    EXPECT_EQ(d.cells, 60u);
    EXPECT_NEAR(d.l1, l1, 1e-12);
    EXPECT_NEAR(d.l2, std::sqrt(l2), 1e-12);
    EXPECT_NEAR(d.linf, linf, 1e-12);
  }
}

TEST(FieldCompare, CellsInvalidInEitherRunAreLeftOut) {
  const FieldData a = make_field_grid({0, 0}, {10, 10}, {10, 10}, {{"pressure", kWavy}}, 1, 1,
                                      [](const auto& r) { return r[0] < 5; });
  const FieldData b = make_field_grid({0, 0}, {10, 10}, {5, 5}, {{"pressure", kWavy}});
  // Coarse centres at x = 1, 3, 5, 7, 9: x = 1 and 3 interpolate invalid fine cells, and x = 5
  // lies between the fine centres 4.5 (invalid) and 5.5.
  EXPECT_EQ(compare_fields(a, b).at(0).cells, 2u * 5u);
}

TEST(FieldCompare, DifferentDimensionsAndMissingFieldsAreRefused) {
  const FieldData a = make_field_grid({0, 0}, {10, 10}, {5, 5}, {{"pressure", kWavy}});
  const FieldData b = make_field_grid({0, 0, 0}, {10, 10, 10}, {5, 5, 5}, {{"pressure", kWavy}});
  try {
    (void)compare_fields(a, b);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("2D field"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)compare_fields(a, a, {"temperature"}), InputError);
}

TEST(FieldSpread, IdenticalReplicasHaveZeroSpreadAndDifferentOnesTheSampleDeviation) {
  const FieldData g = make_field_grid({0, 0}, {10, 10}, {5, 5}, {{"temperature", kWavy}});
  const FieldSpread same = field_spread(std::vector<FieldData>{g, g, g});
  for (std::size_t k = 0; k < g.cell_count(); ++k) {
    EXPECT_EQ(same.std.column("temperature")[k], 0.0);
    EXPECT_EQ(same.mean.column("temperature")[k], g.column("temperature")[k]);
  }
  EXPECT_EQ(same.mean.column("samples")[0], 30.0);
  // Values 1, 2, 4 in every cell: mean 7/3, sample deviation sqrt(7/3).
  std::vector<FieldData> three;
  for (const double v : {1.0, 2.0, 4.0})
    three.push_back(make_field_grid({0, 0}, {10, 10}, {5, 5},
                                    {{"temperature", [v](const auto&) { return v; }}}));
  const FieldSpread s = field_spread(three);
  EXPECT_NEAR(s.mean.column("temperature")[7], 7.0 / 3.0, 1e-15);
  EXPECT_NEAR(s.std.column("temperature")[7], std::sqrt(7.0 / 3.0), 1e-15);
}

}  // namespace
}  // namespace macromd
