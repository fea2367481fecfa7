// The gravity examples at their own sizes: the heavy-over-light mixing of Fig. 3 and the
// falling sheet of Fig. 9.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "examples/example_run.hpp"
#include "support/temp_dir.hpp"

namespace macromd::testing {
namespace {

double group_extreme(const XyzFrame& frame, const std::string& group, int axis, bool max) {
  const XyzColumn* groups = frame.find("group");
  const XyzColumn* pos = frame.find("pos");
  double best = max ? -1e300 : 1e300;
  for (std::size_t i = 0; i < frame.n; ++i)
    if (groups->text[i] == group)
      best =
          max ? std::max(best, pos->real[3 * i + axis]) : std::min(best, pos->real[3 * i + axis]);
  return best;
}

// Heavy fluid (y 30.6-60) above light fluid (y 0-30): the heavy one sinks in fingers below the
// old interface and the light one rises above it.
TEST(Fig3HeavyLightMixing, HeavyFluidSinksAndLightFluidRises) {
  TempDir tmp;
  const ExampleRun run = run_example("fig3-heavy-light-mixing", "", tmp.path() / "run");
  ASSERT_EQ(run.frames.size(), 2u);
  const XyzFrame& first = run.frames.front();
  const XyzFrame& last = run.frames.back();
  const double heavy0 = group_mean(first, "heavy", "pos", 1);
  const double heavy1 = group_mean(last, "heavy", "pos", 1);
  const double heavy_lowest = group_extreme(last, "heavy", 1, false);
  const double light_highest = group_extreme(last, "light", 1, true);
  std::printf("heavy mean height %.2f -> %.2f; lowest heavy %.2f, highest light %.2f\n", heavy0,
              heavy1, heavy_lowest, light_highest);
  EXPECT_LT(heavy1, heavy0 - 2.0);
  EXPECT_LT(heavy_lowest, 30.0 - 5.0);
  EXPECT_GT(light_highest, 30.6 + 5.0);
  EXPECT_EQ(run.last("lost"), 0.0);
}

// Until it comes within reach of the ball (its bottom at z = 32 must fall to 24 + 2.5), the
// sheet's centre of mass falls as z0 - g t^2 / 2 to round-off; later it rests on the ball.
TEST(Fig9FallingSheet, FallsFreelyThenDrapesOverTheBall) {
  TempDir tmp;
  const ExampleRun run = run_example("fig9-falling-sheet", "", tmp.path() / "run");
  ASSERT_EQ(run.frames.size(), 31u);  // every 200 steps of 6000, and step 0
  for (const XyzFrame& frame : run.frames) {
    const double t = std::stod(frame.info.at("Time"));
    if (t > 3.0) break;
    EXPECT_NEAR(group_mean(frame, "sheet", "pos", 2), 32.0 - 0.5 * t * t, 1e-9) << "t = " << t;
    EXPECT_NEAR(group_mean(frame, "sheet", "velo", 2), -t, 1e-9) << "t = " << t;
  }
  const XyzFrame& last = run.frames.back();
  const double z = group_mean(last, "sheet", "pos", 2);
  std::printf("sheet centre of mass at the end: z = %.3f, vz = %.3f, top %.3f\n", z,
              group_mean(last, "sheet", "velo", 2), group_extreme(last, "sheet", 2, true));
  EXPECT_GT(z, 12.0);  // held up by the ball (centre 20, radius 4), not fallen through
  EXPECT_LT(group_extreme(last, "sheet", 2, true), 24.0 + 1.5);  // draped over the top
  EXPECT_LT(std::abs(group_mean(last, "sheet", "velo", 2)), 0.5);
}

}  // namespace
}  // namespace macromd::testing
