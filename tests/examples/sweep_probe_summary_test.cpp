// `macromd sweep` writes the final value of every probe into summary.csv (issue #15), next to
// the thermo columns, and needs no field output for it. Two runs of the cold sound-speed
// crystal with the pulse body at u = 0.01 and 0.02: a probe in the middle of the pulse body,
// which the waves from its edges (20 sigma away, at 9.5 sigma / tau) have not reached after
// 1 tau, still moves at u as a whole.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "examples/example_run.hpp"
#include "support/temp_dir.hpp"

namespace macromd::testing {
namespace {

// Cells of one CSV line; a quoted cell may hold commas (the swept vectors do).
std::vector<std::string> csv_cells(const std::string& text) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (const char c : text) {
    if (c == '"')
      quoted = !quoted;
    else if (c == ',' && !quoted)
      out.emplace_back();
    else
      out.back() += c;
  }
  return out;
}

TEST(SweepSummary, HoldsTheFinalValueOfEveryProbe) {
  TempDir tmp;
  const std::string out = (tmp.path() / "sweep").string();
  const std::string command = fmt::format(
      "sweep {}/examples/continuum-sound-speed.toml --out {} "
      "--set-list 'body.pulse.velocity=[0.01,0],[0.02,0]' --set stage.pulse.steps=200 "
      "--set 'output.trajectory=[]' "
      "--set 'output.probe=[{{name=\"centre\", every=10, samples=10, points=[[120.0,9.64]], "
      "radius=3.0, fields=[\"velocity\"]}}]'",
      MACROMD_SOURCE_DIR, out);
  const Result result = run_macromd(command);
  ASSERT_EQ(result.status, 0) << command << "\n" << result.output;

  std::ifstream in(out + "/summary.csv");
  ASSERT_TRUE(in) << result.output;
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> names = csv_cells(line);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = csv_cells(line);
    ASSERT_EQ(cells.size(), names.size()) << line;
    std::map<std::string, std::string> row;
    for (std::size_t c = 0; c < names.size(); ++c) row[names[c]] = cells[c];
    rows.push_back(row);
  }
  ASSERT_EQ(rows.size(), 2u);
  const double speeds[] = {0.01, 0.02};
  for (std::size_t r = 0; r < 2; ++r) {
    const auto& row = rows[r];
    ASSERT_TRUE(row.count("probe.centre.p0.velocity_x")) << line;
    // The probe's last window ends with the run, at step 200, as the thermo row does.
    EXPECT_EQ(std::stoi(row.at("probe.centre.step")), 200);
    EXPECT_EQ(std::stoi(row.at("step")), 200);
    EXPECT_GT(std::stoi(row.at("probe.centre.p0.samples")), 100);
    const double vx = std::stod(row.at("probe.centre.p0.velocity_x"));
    std::printf("pulse %.2f: probe velocity_x %.6g\n", speeds[r], vx);
    EXPECT_NEAR(vx, speeds[r], 1e-9);
    // The box is 20 rows high to 6 digits: the small strain that leaves sets the rows moving
    // along y by a few 1e-6.
    EXPECT_NEAR(std::stod(row.at("probe.centre.p0.velocity_y")), 0.0, 1e-4);
  }
}

}  // namespace
}  // namespace macromd::testing
