// Continuum check (a), the trend with temperature: the plane pulse of
// examples/continuum-sound-speed.toml runs slower in a hot crystal at zero pressure than in the
// cold one (the crystal expands and softens), while at the cold crystal's volume the heat
// raises the pressure. docs/gallery.md has the full c(T) at four temperatures.
//
// Thermal noise swamps a pulse of 0.01 sigma / tau (thermal speeds are 0.45 at T = 0.2), so
// each pulse run has a partner with the same seed and no pulse: both start from the same
// thermal velocities (keyed by particle id), and the difference of their x velocities, binned
// along x over the whole periodic strip and averaged over seeds, is the pulse. Its front is where
// the difference falls to a third of the plateau u / 2: a dispersing step front is an integral
// of the Airy function, which is 1/3 of its far value at x = c t.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <string>
#include <vector>

#include "examples/example_run.hpp"
#include "macromd/analysis/lattice_elasticity.hpp"
#include "support/temp_dir.hpp"

namespace macromd::testing {
namespace {

constexpr double kColdSpacing = 1.1132;  // zero pressure at T = 0 (the example's spacing)
constexpr double kPulse = 0.01;          // the pulse body's velocity, sigma / tau
constexpr double kBin = 2.0;             // sigma along x

// The example at nearest-neighbour spacing a (300 spacings by 20 rows, every length scaled),
// every body started at temperature t0 (equipartition halves it within a tau), the pulse body
// moving at u.
std::string settings(double a, double t0, double u, int seed, int steps, int every) {
  const double s = a / kColdSpacing;
  const double length = 300 * a, height = 20 * a * std::sqrt(3.0) / 2;
  std::string out = fmt::format(
      "--set box.hi=[{0},{1}] --set simulation.seed={2} --set stage.pulse.steps={3} "
      "--set output.trajectory.0.every={4} --set body.left.shape.hi=[{5},{1}] "
      "--set body.pulse.shape.lo=[{5},0] --set body.pulse.shape.hi=[{6},{1}] "
      "--set body.right.shape.lo=[{6},0] --set body.right.shape.hi=[{0},{1}] "
      "--set body.pulse.velocity=[{7},0]",
      length, height, seed, steps, every, 100 * s, 140 * s, u);
  for (const char* body : {"left", "pulse", "right"})
    out += fmt::format(" --set body.{0}.lattice.spacing={1} --set body.{0}.temperature={2}", body,
                       a, t0);
  return out;
}

// Mean of a thermo column over the second half of the run.
double late_mean(const ExampleRun& run, const std::string& name) {
  const std::vector<double>& v = run.column(name);
  const std::size_t from = v.size() / 2;
  return std::accumulate(v.begin() + static_cast<std::ptrdiff_t>(from), v.end(), 0.0) /
         static_cast<double>(v.size() - from);
}

// Per frame, the x-velocity difference of `with` minus `without` (matched by particle id),
// binned along x over the periodic length.
std::vector<std::vector<double>> difference_profiles(const ExampleRun& with,
                                                     const ExampleRun* without, double length) {
  const std::size_t bins = static_cast<std::size_t>(length / kBin);
  std::vector<std::vector<double>> out;
  for (std::size_t f = 0; f < with.frames.size(); ++f) {
    const XyzFrame& a = with.frames[f];
    std::map<std::int64_t, std::size_t> index_of;  // id -> row in the partner's frame
    const XyzFrame* b = without ? &without->frames[f] : nullptr;
    if (b)
      for (std::size_t i = 0; i < b->n; ++i) index_of[b->find("id")->integer[i]] = i;
    std::vector<double> sum(bins, 0.0), count(bins, 0.0);
    for (std::size_t i = 0; i < a.n; ++i) {
      double x = a.find("pos")->real[3 * i];
      double dv = a.find("velo")->real[3 * i];
      if (b) {
        const std::size_t j = index_of.at(a.find("id")->integer[i]);
        x = b->find("pos")->real[3 * j];
        dv -= b->find("velo")->real[3 * j];
      }
      x -= length * std::floor(x / length);
      const std::size_t k = std::min(bins - 1, static_cast<std::size_t>(x / kBin));
      sum[k] += dv;
      count[k] += 1.0;
    }
    for (std::size_t k = 0; k < bins; ++k) sum[k] /= std::max(count[k], 1.0);
    out.push_back(sum);
  }
  return out;
}

// The front's speed: the rightmost place (beyond the pulse body's right edge) where the profile
// is above 1/3 of the plateau u / 2, over 2 ... 9 tau, fitted by a line. The search starts
// where a front at 13 sigma / tau (faster than any sound here) would be: far ahead, the pair
// differs only by round-off that the crystal's chaos has grown.
double front_speed(const std::vector<double>& times,
                   const std::vector<std::vector<double>>& profiles, double start) {
  const double level = kPulse / 6;
  double st = 0, sx = 0, stt = 0, stx = 0, n = 0;
  for (std::size_t f = 0; f < times.size(); ++f) {
    if (times[f] < 2.0 || times[f] > 9.0) continue;
    const std::vector<double>& p = profiles[f];
    std::size_t k =
        std::min(p.size() - 2, static_cast<std::size_t>((start + 13.0 * times[f]) / kBin));
    while (k > 0 && !(p[k] > level)) --k;
    const double x0 = (k + 0.5) * kBin;
    const double x = x0 + (p[k] - level) / (p[k] - p[k + 1]) * kBin;
    EXPECT_GT(x, start) << "front behind the pulse's edge at t = " << times[f];
    st += times[f], sx += x, stt += times[f] * times[f], stx += times[f] * x, n += 1;
  }
  return (n * stx - st * sx) / (n * stt - st * st);
}

std::vector<double> frame_times(const ExampleRun& run) {
  std::vector<double> t;
  for (const XyzFrame& frame : run.frames) t.push_back(std::stod(frame.info.at("Time")));
  return t;
}

TEST(ContinuumSoundTrend, HotCrystalAtZeroPressureCarriesThePulseSlower) {
  TempDir tmp;
  const double hot = 0.4;  // start temperature: the crystal settles at T = 0.2, half of it
  // 1. At the cold crystal's volume the hot one is under pressure; with 2 % more spacing the
  //    pressure falls; the zero-pressure spacing is interpolated between the two.
  const double spacing[2] = {kColdSpacing, kColdSpacing * 1.02};
  double pressure[2], temperature = 0.0;
  for (int i = 0; i < 2; ++i) {
    const ExampleRun run =
        run_example("continuum-sound-speed", settings(spacing[i], hot, 0.0, 21, 1000, 1000),
                    tmp.path() / fmt::format("pressure{}", i));
    pressure[i] = late_mean(run, "pressure");
    temperature = late_mean(run, "temperature");
  }
  const double a_hot =
      spacing[0] + (spacing[1] - spacing[0]) * pressure[0] / (pressure[0] - pressure[1]);
  std::printf("T = %.3f: pressure %.3f at spacing %.4f, %.3f at %.4f -> zero at %.4f\n",
              temperature, pressure[0], spacing[0], pressure[1], spacing[1], a_hot);
  EXPECT_NEAR(temperature, 0.2, 0.02);
  EXPECT_GT(pressure[0], 0.5);  // thermal pressure at fixed volume (1.75 measured)
  EXPECT_LT(pressure[1], pressure[0]);

  // 2. The cold crystal: the pulse run alone is the difference (the partner is at rest).
  const ExampleRun cold =
      run_example("continuum-sound-speed", settings(kColdSpacing, 0.0, kPulse, 21, 2000, 50),
                  tmp.path() / "cold");
  ASSERT_EQ(cold.frames.size(), 41u);
  const double c_cold =
      front_speed(frame_times(cold), difference_profiles(cold, nullptr, 300 * kColdSpacing), 140.0);
  const double theory =
      lattice_elasticity(LatticeKind::kHex, kColdSpacing, PairParams{1.0, 1.0, 2.5}, 1.0)
          .sound_speed();
  std::printf("T = 0: front %.4f, sqrt(C11/rho) %.4f sigma/tau (%+.2f %%)\n", c_cold, theory,
              100.0 * (c_cold / theory - 1.0));
  EXPECT_NEAR(c_cold / theory, 1.0, 0.01);

  // 3. The hot crystal at its zero-pressure spacing: pairs of runs over three seeds.
  const double length = 300 * a_hot;
  std::vector<std::vector<double>> mean;
  std::vector<double> times;
  const int seeds[] = {21, 22, 23};
  for (const int seed : seeds) {
    const auto dir = tmp.path() / fmt::format("hot{}", seed);
    const ExampleRun with = run_example("continuum-sound-speed",
                                        settings(a_hot, hot, kPulse, seed, 2000, 50), dir / "u");
    const ExampleRun without =
        run_example("continuum-sound-speed", settings(a_hot, hot, 0.0, seed, 2000, 50), dir / "n");
    ASSERT_EQ(with.frames.size(), 41u);
    ASSERT_EQ(without.frames.size(), 41u);
    const auto profiles = difference_profiles(with, &without, length);
    if (mean.empty()) mean.assign(profiles.size(), std::vector<double>(profiles[0].size(), 0.0));
    for (std::size_t f = 0; f < profiles.size(); ++f)
      for (std::size_t k = 0; k < profiles[f].size(); ++k) mean[f][k] += profiles[f][k] / 3.0;
    times = frame_times(with);
  }
  const double c_hot = front_speed(times, mean, 140.0 * a_hot / kColdSpacing);
  std::printf("T = 0.2 at zero pressure (spacing %.4f): front %.4f sigma/tau, %.3f of the cold\n",
              a_hot, c_hot, c_hot / c_cold);
  // Measured 8.3 - 8.5 against 9.48 (0.88 - 0.90): the crystal softens as it heats.
  EXPECT_LT(c_hot / c_cold, 0.95);
  EXPECT_GT(c_hot / c_cold, 0.75);
}

}  // namespace
}  // namespace macromd::testing
