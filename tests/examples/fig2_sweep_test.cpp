// The paper's convergence question on Fig. 2, at a reduced scale: `macromd sweep` runs the
// squeeze at three sizes (every side times s = 0.35, 0.5, 0.7; about 740, 1500 and 2950
// particles) with the tool velocity scaled as N^(1/D), i.e. as s, and writes the table of field
// differences between successive sizes (docs/fields.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "examples/example_run.hpp"
#include "support/temp_dir.hpp"

namespace macromd::testing {
namespace {

// The list of `key=` values, one per size, from a function of the scale s.
template <class Value>
std::string set_list(const std::string& key, Value value) {
  std::string out = "--set-list '" + key + "=";
  const double scales[] = {0.35, 0.5, 0.7};
  for (int i = 0; i < 3; ++i) out += (i ? "," : "") + value(scales[i]);
  return out + "' ";
}

TEST(Fig2Sweep, ThreeSizesGiveAFiniteConvergenceTable) {
  TempDir tmp;
  // The periodic x side stays a whole number of hex spacings (120 s of them).
  const auto length = [](double s) { return 1.12 * std::round(120 * s); };
  const auto vec = [](double x, double y) { return fmt::format("[{},{}]", x, y); };
  std::string args;
  args += set_list("box.hi", [&](double s) { return vec(length(s), 90 * s); });
  args += set_list("body.base.shape.hi", [&](double s) { return vec(length(s), 3.0); });
  args += set_list("body.slab.shape.hi", [&](double s) { return vec(length(s), 48 * s); });
  args += set_list("body.tool.shape.lo",
                   [&](double s) { return vec(length(s) / 2 - 5 * s, 48 * s + 2); });
  args += set_list("body.tool.shape.hi",
                   [&](double s) { return vec(length(s) / 2 + 5 * s, 54 * s + 2); });
  args += set_list("body.tool.velocity", [&](double s) { return vec(0.0, -s); });
  const std::string out = (tmp.path() / "sweep").string();
  const std::string command = fmt::format(
      "sweep {}/examples/fig2-squeeze.toml {} --out {} --set stage.settle.steps=500 "
      "--set stage.squeeze.steps=1500 --set output.image.0.movie=false",
      MACROMD_SOURCE_DIR, args, out);
  const Result result = run_macromd(command);
  const std::string& output = result.output;
  ASSERT_EQ(result.status, 0) << command << "\n" << output;

  std::ifstream table(out + "/convergence.csv");
  ASSERT_TRUE(table) << output;
  std::string line;
  std::getline(table, line);
  EXPECT_EQ(line, "from,to,x,field,cells,l1,l2,linf");
  int rows = 0, temperature_rows = 0;
  while (std::getline(table, line)) {
    std::stringstream row(line);
    std::vector<std::string> cells;
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    // Values hold commas inside their brackets; the last five columns are field ... linf.
    ASSERT_GE(cells.size(), 8u) << line;
    const std::size_t n = cells.size();
    const std::string& field = cells[n - 5];
    EXPECT_GT(std::stod(cells[n - 4]), 0.0) << line;  // cells compared
    for (std::size_t c = n - 3; c < n; ++c) EXPECT_TRUE(std::isfinite(std::stod(cells[c]))) << line;
    temperature_rows += field == "temperature";
    ++rows;
  }
  std::printf("convergence table: %d rows\n", rows);
  EXPECT_EQ(temperature_rows, 2);  // two pairs of successive sizes
  EXPECT_TRUE(std::filesystem::exists(out + "/convergence.png"));
}

}  // namespace
}  // namespace macromd::testing
