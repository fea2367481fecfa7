// The examples judged by cell-averaged fields or by their energy books, at their own sizes:
// density in a sheared wall (Fig. 7), an explosion near a wall (Fig. 8) and the temperature
// field of the squeeze (Fig. 11).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "examples/example_run.hpp"
#include "support/temp_dir.hpp"

namespace macromd::testing {
namespace {

using Columns = std::map<std::string, std::vector<double>>;

// Values of `field` in the valid cells whose centre satisfies `where(x, y)`.
template <class Where>
std::vector<double> cells(const Columns& window, const std::string& field, Where where) {
  std::vector<double> out;
  const auto& x = window.at("x");
  const auto& y = window.at("y");
  const auto& valid = window.at("valid");
  const auto& value = window.at(field);
  for (std::size_t c = 0; c < x.size(); ++c)
    if (valid[c] == 1.0 && !std::isnan(value[c]) && where(x[c], y[c])) out.push_back(value[c]);
  return out;
}

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (const double x : v) s += x;
  return s / static_cast<double>(v.size());
}

// Cells of whole lattice rows: before the impact the wall's interior shows the crystal's exact
// density 2 / (sqrt(3) a^2); after it, compressed cells are denser and torn ones emptier.
TEST(Fig7WallDensity, ImpactCompressesAndTearsTheWall) {
  TempDir tmp;
  const ExampleRun run = run_example("fig7-wall-density", "", tmp.path() / "run");
  const double crystal = 2.0 / (std::sqrt(3.0) * 1.12 * 1.12);
  const auto interior = [](double, double y) { return y > 8.0 && y < 34.0; };
  const Columns before = read_field_csv(run.dir + "/fields/density/window_000001000.csv");
  const Columns after = read_field_csv(run.dir + "/fields/density/window_000006000.csv");
  const std::vector<double> rho0 = cells(before, "number_density", interior);
  const std::vector<double> rho1 = cells(after, "number_density", interior);
  ASSERT_GT(rho0.size(), 300u);
  const auto [lo0, hi0] = std::minmax_element(rho0.begin(), rho0.end());
  const auto [lo1, hi1] = std::minmax_element(rho1.begin(), rho1.end());
  std::printf("wall density / crystal density: before %.3f ... %.3f, after %.3f ... %.3f\n",
              *lo0 / crystal, *hi0 / crystal, *lo1 / crystal, *hi1 / crystal);
  EXPECT_LT(*hi0, 1.01 * crystal);
  EXPECT_GT(*lo0, 0.85 * crystal);
  EXPECT_GT(*hi1, 1.1 * crystal);
  EXPECT_LT(*lo1, 0.6 * crystal);
  EXPECT_TRUE(std::filesystem::exists(run.dir + "/fields/density/number_density_000006000.png"));
  EXPECT_TRUE(std::filesystem::exists(run.dir + "/fields/density.pvd"));
}

// The blast at step 1000 adds exactly its 8000 epsilon (thermo rows are energies per
// particle); then the wall under it is dented.
TEST(Fig8ExplosionNearWall, AddsItsEnergyAndDentsTheWall) {
  TempDir tmp;
  const ExampleRun run = run_example("fig8-explosion-near-wall", "", tmp.path() / "run");
  const auto& step = run.column("step");
  const auto row = std::find(step.begin(), step.end(), 1000.0) - step.begin();
  ASSERT_GT(row, 0);
  const double n = run.column("n_particles")[row];
  const double before = run.column("total_energy")[row - 1] * n;
  const double after = run.column("total_energy")[row] * n;
  const double kinetic =
      (run.column("kinetic_energy")[row] - run.column("kinetic_energy")[row - 1]) * n;
  std::printf("blast: total energy +%.3f, kinetic energy +%.3f (asked 8000)\n", after - before,
              kinetic);
  EXPECT_NEAR(after - before, 8000.0, 8000.0 * 1e-3);  // the rest is 50 steps of integration
  ASSERT_EQ(run.frames.size(), 2u);
  // The wall is damaged under the blast and hardly touched far from it: wall particles displaced
  // by more than 2 sigma, near (|x - 60.48| < 20 at the start) and far (> 40).
  const XyzFrame& first = run.frames.front();
  const XyzFrame& last = run.frames.back();
  std::map<std::int64_t, std::array<double, 2>> start;
  for (std::size_t i = 0; i < first.n; ++i)
    if (first.find("group")->text[i] == "wall")
      start[first.find("id")->integer[i]] = {first.find("pos")->real[3 * i],
                                             first.find("pos")->real[3 * i + 1]};
  int near = 0, far = 0;
  for (std::size_t i = 0; i < last.n; ++i) {
    const auto it = start.find(last.find("id")->integer[i]);
    if (it == start.end()) continue;
    double dx = last.find("pos")->real[3 * i] - it->second[0];
    dx -= 120.96 * std::round(dx / 120.96);  // periodic along x
    const double dy = last.find("pos")->real[3 * i + 1] - it->second[1];
    if (std::hypot(dx, dy) < 2.0) continue;
    (std::abs(it->second[0] - 60.48) < 20.0 ? near : far) +=
        std::abs(it->second[0] - 60.48) < 20.0 || std::abs(it->second[0] - 60.48) > 40.0;
  }
  std::printf("wall particles displaced by > 2 sigma: %d near the blast, %d far from it\n", near,
              far);
  EXPECT_GT(near, 200);
  EXPECT_GT(near, 10 * far);  // far away only debris landing on the surface moves a few
}

// The squeeze heats the material around the tool; far from it the slab stays at its
// preparation temperature (0.05, up to what the tool's pressure waves bring).
TEST(Fig11TemperatureField, MaterialHeatsAroundTheTool) {
  TempDir tmp;
  const ExampleRun run = run_example("fig11-temperature-field", "", tmp.path() / "run");
  const Columns last = read_field_csv(run.dir + "/fields/maps/window_000005000.csv");
  const double near = mean(cells(last, "temperature", [](double x, double y) {
    return x > 55.0 && x < 80.0 && y > 15.0 && y < 40.0;
  }));
  const double far = mean(cells(last, "temperature", [](double x, double y) {
    return (x < 30.0 || x > 105.0) && y > 5.0 && y < 40.0;
  }));
  std::printf("temperature at the end: around the tool %.3f, far from it %.3f\n", near, far);
  EXPECT_GT(near, 4.0 * far);
  EXPECT_LT(far, 0.2);
  EXPECT_TRUE(std::filesystem::exists(run.dir + "/fields/maps/temperature_000005000.png"));
}

}  // namespace
}  // namespace macromd::testing
