// Paper Fig. 4 by its series at a reduced size: `macromd sweep
// examples/fig4-penetration-temperature.toml --series temperatures` runs the five temperatures,
// and the projectile's deepest point (its centre's lowest height, the [[sweep]]'s
// `min:body.projectile.com_y` plot entry) sinks monotonically with the slab's temperature, and
// plot.png draws the depth against T.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "examples/example_run.hpp"
#include "support/temp_dir.hpp"

namespace macromd::testing {
namespace {

// The slab half as wide (54 spacings; its surface at y = 40, as in the example), a shot of
// 20000 steps instead of 30000. (At a third of the thickness and a projectile of radius 3 or 4
// the depths of neighbouring temperatures differ by less than their noise, about 0.5 sigma.)
constexpr double kSurface = 40.0;
const char* const kSmall =
    "--set box.hi=[60.48,100] --set body.base.shape.hi=[60.48,3] "
    "--set body.bed.shape.hi=[60.48,12.1] --set body.slab.shape.hi=[60.48,40] "
    "--set body.projectile.shape.center=[30.24,61] --set stage.shot.steps=20000 "
    "--set output.trajectory.0.every=100000 --set output.image.0.every=100000 "
    "--set output.image.0.movie=false";

TEST(Fig4PenetrationTemperature, DeepestPointSinksMonotonicallyWithTheSlabsTemperature) {
  TempDir tmp;
  const std::string out = (tmp.path() / "sweep").string();
  const std::string command = fmt::format(
      "sweep {}/examples/fig4-penetration-temperature.toml --series temperatures "
      "--out {} {}",
      MACROMD_SOURCE_DIR, out, kSmall);
  const Result result = run_macromd(command);
  ASSERT_EQ(result.status, 0) << command << "\n" << result.output;
  EXPECT_TRUE(std::filesystem::exists(out + "/plot.png"));

  std::ifstream in(out + "/summary.csv");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ',');) names.push_back(name);
  const auto at = [&](const std::string& name) {
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) throw std::runtime_error("summary.csv has no column " + name);
    return static_cast<std::size_t>(it - names.begin());
  };
  const std::size_t deepest_at = at("min:body.projectile.com_y"), x_at = at("x");
  std::vector<double> depth;
  std::size_t run = 0;
  while (std::getline(in, line)) {
    // The run directory names hold no commas: cells split plainly.
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    ASSERT_GT(cells.size(), deepest_at);
    depth.push_back(kSurface - std::stod(cells[deepest_at]));
    // How far it still moved over the last quarter of the shot, for the record: at this size
    // and length (20000 steps) it still rings and settles by up to a sigma; the example's
    // 30000-step shot at full width is where docs/gallery.md reports it at rest.
    const auto thermo = read_thermo_csv(fmt::format("{}/{}/thermo.csv", out, cells[0]));
    const std::vector<double>& y = thermo.at("body.projectile.com_y");
    std::printf(
        "paper T %s: deepest %.2f sigma below the surface, at the end %.2f, moved %.2f "
        "over the last quarter\n",
        cells[x_at].c_str(), depth.back(), kSurface - y.back(),
        std::abs(y.back() - y[y.size() * 3 / 4]));
    ++run;
  }
  ASSERT_EQ(run, 5u);
  for (std::size_t i = 1; i < depth.size(); ++i)
    EXPECT_GT(depth[i], depth[i - 1]) << "between runs " << i - 1 << " and " << i;
}

}  // namespace
}  // namespace macromd::testing
