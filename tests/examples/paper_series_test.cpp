// The paper's multi-panel figures by one command (`macromd sweep FILE --series NAME`, the
// scenario's own [[sweep]]) and its Fig. 3 round-off experiment (`simulation.perturb`), at
// reduced sizes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "examples/example_run.hpp"
#include "support/temp_dir.hpp"

namespace macromd::testing {
namespace {

// Rows of a CSV file whose cells hold no quoted commas in the columns read, by column name.
std::vector<std::map<std::string, std::string>> read_rows(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  const auto cells = [](const std::string& text) {
    std::vector<std::string> out;
    std::string cell;
    bool quoted = false;
    for (const char c : text) {
      if (c == '"') quoted = !quoted;
      if (c == ',' && !quoted) {
        out.push_back(cell);
        cell.clear();
      } else {
        cell += c;
      }
    }
    out.push_back(cell);
    return out;
  };
  const std::vector<std::string> names = cells(line);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> values = cells(line);
    std::map<std::string, std::string> row;
    for (std::size_t c = 0; c < names.size() && c < values.size(); ++c) row[names[c]] = values[c];
    rows.push_back(row);
  }
  return rows;
}

// Width and height of a PNG, from its IHDR chunk.
std::array<int, 2> png_size(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char header[24] = {};
  in.read(reinterpret_cast<char*>(header), sizeof header);
  const auto be32 = [&](int at) {
    return (header[at] << 24) | (header[at + 1] << 16) | (header[at + 2] << 8) | header[at + 3];
  };
  return {be32(16), be32(20)};
}

// Fig. 5's [[sweep]] "velocities" on a slab a third as wide: three runs, one command; the
// summary has one row per run with the swept values and the final thermo values, the tool's
// work to the same depth grows with its speed, and the panel puts the three last frames side
// by side.
TEST(PaperSeries, Fig5VelocitiesRunAsOneCommandWithSummaryAndPanel) {
  TempDir tmp;
  const std::string out = (tmp.path() / "sweep").string();
  const std::string command = fmt::format(
      "sweep {}/examples/fig5-tool-velocity.toml --series velocities --out {} "
      "--set box.hi=[40.32,30] --set body.base.shape.hi=[40.32,3] "
      "--set body.slab.shape.hi=[40.32,15] --set body.tool.shape.lo=[17.16,17] "
      "--set body.tool.shape.hi=[23.16,20] --set simulation.timestep=0.0025 "
      "--set stage.settle.steps=300 --set output.image.0.movie=false "
      "--set output.image.0.size=[320,240] --set output.image.0.every=5000",
      MACROMD_SOURCE_DIR, out);
  const Result result = run_macromd(command);
  ASSERT_EQ(result.status, 0) << command << "\n" << result.output;

  const auto rows = read_rows(out + "/summary.csv");
  ASSERT_EQ(rows.size(), 3u) << result.output;
  const double speeds[] = {1.0, 2.0, 4.0};
  const int squeeze_steps[] = {4000, 2000, 1000};
  double previous_work = 0.0;
  for (int i = 0; i < 3; ++i) {
    const auto& row = rows[static_cast<std::size_t>(i)];
    EXPECT_EQ(std::stod(row.at("x")), speeds[i]);
    EXPECT_EQ(std::stoi(row.at("stage.squeeze.steps")), squeeze_steps[i]);
    EXPECT_EQ(std::stoi(row.at("step")), 300 + squeeze_steps[i]);
    // The tool went equally deep in each run: v t is the same.
    EXPECT_NEAR(std::stod(row.at("tool.tool.travel")), 10.0, 1e-6) << row.at("run");
    const double work = std::stod(row.at("tool.tool.work"));
    std::printf("tool speed %g: work %.1f epsilon\n", speeds[i], work);
    EXPECT_GT(work, previous_work * 1.2);
    previous_work = work;
  }
  EXPECT_TRUE(std::filesystem::exists(out + "/convergence.csv"));
  // Three panels of the image's size, side by side.
  const auto size = png_size(out + "/panel.png");
  EXPECT_EQ(size[0], 3 * 320);
  EXPECT_EQ(size[1], 240);
}

TEST(PaperSeries, AnUnknownSeriesIsRefusedWithTheScenariosSweeps) {
  const Result result = run_macromd(
      fmt::format("sweep {}/examples/fig2-squeeze.toml --series size --out /nonexistent/x",
                  MACROMD_SOURCE_DIR));
  EXPECT_EQ(result.status, 2) << result.output;
  EXPECT_NE(result.output.find("no sweep of that name"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("sizes"), std::string::npos) << result.output;
}

// Paper Fig. 3: "the transients are entirely different" for identical physical conditions.
// Moving every starting position by at most 1e-12 sigma (simulation.perturb) is such a pair:
// the first frames agree to 1e-12, the last ones differ by sigmas, while the same run repeated
// is bitwise the same.
TEST(PaperSeries, Fig3RoundOffPerturbationGivesAnEntirelyDifferentTransient) {
  TempDir tmp;
  const std::string small =
      "--set box.hi=[40,30] --set body.light.shape.hi=[40,12.5] "
      "--set body.heavy.shape.lo=[0,13.3] --set body.heavy.shape.hi=[40,26] "
      "--set body.heavy.lattice.origin=[0,13.3] --set stage.melt.steps=500 "
      "--set stage.mix.steps=1500 --set output.trajectory.0.every=2000 "
      "--set output.image.0.every=100000 --set output.image.0.movie=false";
  const ExampleRun a = run_example("fig3-heavy-light-mixing", small, tmp.path() / "a");
  const ExampleRun again = run_example("fig3-heavy-light-mixing", small, tmp.path() / "again");
  const ExampleRun b = run_example("fig3-heavy-light-mixing",
                                   small + " --set simulation.perturb=1e-12", tmp.path() / "b");
  ASSERT_EQ(a.frames.size(), 2u);
  ASSERT_EQ(b.frames.size(), 2u);
  ASSERT_EQ(again.frames.size(), 2u);
  const auto difference = [](const XyzFrame& p, const XyzFrame& q, bool max) {
    const XyzColumn* x = p.find("pos");
    const XyzColumn* y = q.find("pos");
    double worst = 0.0, sum = 0.0;
    for (std::size_t i = 0; i < p.n; ++i) {
      double d2 = 0.0;
      for (int k = 0; k < 2; ++k) {
        double d = x->real[3 * i + k] - y->real[3 * i + k];
        if (k == 0) d -= 40.0 * std::round(d / 40.0);  // the periodic x axis, 40 sigma
        d2 += d * d;
      }
      worst = std::max(worst, std::sqrt(d2));
      sum += std::sqrt(d2);
    }
    return max ? worst : sum / static_cast<double>(p.n);
  };
  const double start = difference(a.frames.front(), b.frames.front(), true);
  const double end = difference(a.frames.back(), b.frames.back(), false);
  std::printf("perturb 1e-12: start max |dr| = %.3g, end mean |dr| = %.3g sigma\n", start, end);
  EXPECT_GT(start, 0.0);
  EXPECT_LE(start, std::sqrt(2.0) * 1e-12 * 1.01);
  EXPECT_GT(end, 1.0);
  EXPECT_EQ(difference(a.frames.back(), again.frames.back(), true), 0.0);
}

}  // namespace
}  // namespace macromd::testing
