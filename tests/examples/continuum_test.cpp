// Macro-scale results against continuum mechanics, which the paper's method claims to replace:
// the speed of a plane sound pulse and the stiffness under confined compression of the 2D hex
// crystal, each against its elastic constants from lattice sums (analysis/lattice_elasticity).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>

#include "examples/example_run.hpp"
#include "macromd/analysis/lattice_elasticity.hpp"
#include "support/temp_dir.hpp"

namespace macromd::testing {
namespace {

constexpr double kSpacing = 1.1132;  // the examples' zero-pressure spacing at rc = 2.5 sigma
constexpr double kRow = kSpacing * 0.8660254037844386;

LatticeElasticity crystal() {
  return lattice_elasticity(LatticeKind::kHex, kSpacing, PairParams{1.0, 1.0, 2.5}, 1.0);
}

// Least-squares polynomial of degree 1 or 2 through (x, y): coefficients, constant first.
std::vector<double> polyfit(const std::vector<double>& x, const std::vector<double>& y,
                            int degree) {
  const int n = degree + 1;
  std::vector<std::vector<double>> a(n, std::vector<double>(n + 1, 0.0));
  for (std::size_t i = 0; i < x.size(); ++i)
    for (int r = 0; r < n; ++r) {
      for (int c = 0; c < n; ++c) a[r][c] += std::pow(x[i], r + c);
      a[r][n] += y[i] * std::pow(x[i], r);
    }
  for (int p = 0; p < n; ++p)  // Gauss-Jordan; the normal matrix is positive definite
    for (int r = 0; r < n; ++r) {
      if (r == p) continue;
      const double f = a[r][p] / a[p][p];
      for (int c = p; c <= n; ++c) a[r][c] -= f * a[p][c];
    }
  std::vector<double> out(n);
  for (int r = 0; r < n; ++r) out[r] = a[r][n] / a[r][r];
  return out;
}

// (a) A 40 sigma strip of the cold crystal starts at 0.01 sigma / tau along x; the pulse that
// runs to the right carries its kinetic energy at the speed of sound. Its kinetic-energy
// centroid (over x > 120, the strip's middle, once the two pulses have parted) moves at
// c = sqrt(C11 / rho) within 3 %. (The centroid lags c by about 1 %: the strip's sharp edges
// hold short waves, which the lattice slows.)
TEST(Continuum, PlanePulseRunsAtTheSoundSpeedOfTheElasticConstants) {
  TempDir tmp;
  const ExampleRun run = run_example("continuum-sound-speed", "", tmp.path() / "run");
  ASSERT_EQ(run.frames.size(), 21u);
  std::vector<double> t, centroid;
  for (const XyzFrame& frame : run.frames) {
    const double time = std::stod(frame.info.at("Time"));
    if (time < 3.0 || time > 9.0) continue;
    const XyzColumn* pos = frame.find("pos");
    const XyzColumn* velo = frame.find("velo");
    double sum = 0.0, weighted = 0.0;
    for (std::size_t i = 0; i < frame.n; ++i) {
      const double x = pos->real[3 * i];
      if (x < 120.0) continue;
      const double ke =
          velo->real[3 * i] * velo->real[3 * i] + velo->real[3 * i + 1] * velo->real[3 * i + 1];
      sum += ke;
      weighted += ke * x;
    }
    t.push_back(time);
    centroid.push_back(weighted / sum);
  }
  const double measured = polyfit(t, centroid, 1)[1];
  const double theory = crystal().sound_speed();
  std::printf("sound speed: pulse %.4f, sqrt(C11/rho) %.4f sigma/tau (%+.2f %%)\n", measured,
              theory, 100.0 * (measured / theory - 1.0));
  EXPECT_NEAR(measured / theory, 1.0, 0.03);
}

// (b) The tool spanning the periodic width presses the column at 0.002 sigma / tau to 0.57 %
// strain; the stress F / L_x against the strain between rows 8 and 21 is fitted by a quadratic
// (the crystal stiffens as it is compressed), whose slope at zero strain is C11 within 5 %.
TEST(Continuum, ConfinedCompressionGivesC11) {
  TempDir tmp;
  const ExampleRun run = run_example("continuum-confined-compression", "", tmp.path() / "run");
  ASSERT_GE(run.frames.size(), 100u);
  const double width = 11.1319;
  const XyzFrame& first = run.frames.front();
  const XyzColumn* y0 = first.find("pos");
  std::vector<int> row(first.n);
  for (std::size_t i = 0; i < first.n; ++i)
    row[i] = static_cast<int>(std::lround(y0->real[3 * i + 1] / kRow));
  const auto gap = [&](const XyzFrame& frame) {  // mean y of row 21 minus that of row 8
    const XyzColumn* pos = frame.find("pos");
    double lo = 0.0, hi = 0.0;
    int n_lo = 0, n_hi = 0;
    for (std::size_t i = 0; i < frame.n; ++i) {
      if (row[i] == 8) lo += pos->real[3 * i + 1], ++n_lo;
      if (row[i] == 21) hi += pos->real[3 * i + 1], ++n_hi;
    }
    return hi / n_hi - lo / n_lo;
  };
  const double gap0 = gap(first);
  EXPECT_NEAR(gap0, 13 * kRow, 1e-9);
  // Thermo rows are every 100 steps, as the frames are.
  const std::vector<double>& steps = run.column("step");
  const std::vector<double>& force = run.column("tool.tool.force_y");
  std::vector<double> strain, stress;
  for (std::size_t f = 0; f < run.frames.size(); ++f) {
    const double e = 1.0 - gap(run.frames[f]) / gap0;
    ASSERT_EQ(steps[f], std::stod(run.frames[f].info.at("Step")));
    if (e < 0.0005) continue;
    strain.push_back(e);
    stress.push_back(force[f] / width);
  }
  ASSERT_GT(strain.size(), 50u);
  const std::vector<double> q = polyfit(strain, stress, 2);
  const double secant = polyfit(strain, stress, 1)[1];
  const double c11 = crystal().c11;
  std::printf(
      "confined compression to %.2f %% strain: tangent at 0 %.3f, linear fit %.3f, C11 "
      "%.3f epsilon/sigma^2 (%+.2f %%)\n",
      100.0 * strain.back(), q[1], secant, c11, 100.0 * (q[1] / c11 - 1.0));
  EXPECT_NEAR(q[1] / c11, 1.0, 0.05);
  EXPECT_GT(q[2], 0.0);  // stiffens in compression
}

}  // namespace
}  // namespace macromd::testing
