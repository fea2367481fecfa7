// examples/fig6-crack.toml at its own size: the brittle slab cracks below the tool and stays a
// perfect crystal far from it. A particle inside a hex crystal has 6 neighbours within 1.5
// sigma; one on a crack face has fewer.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "examples/example_run.hpp"
#include "support/temp_dir.hpp"

namespace macromd::testing {
namespace {

TEST(Fig6Crack, SlabCracksUnderTheToolAndNowhereElse) {
  TempDir tmp;
  const ExampleRun run = run_example("fig6-crack", "", tmp.path() / "run");
  ASSERT_EQ(run.frames.size(), 2u);
  const XyzFrame& last = run.frames.back();
  const XyzColumn* pos = last.find("pos");
  const XyzColumn* group = last.find("group");
  const double length = 134.4;  // periodic along x
  std::vector<std::size_t> slab;
  for (std::size_t i = 0; i < last.n; ++i)
    if (group->text[i] == "slab") slab.push_back(i);
  std::vector<int> coordination(last.n, 0);
  for (std::size_t a = 0; a < slab.size(); ++a)
    for (std::size_t b = a + 1; b < slab.size(); ++b) {
      double dx = pos->real[3 * slab[a]] - pos->real[3 * slab[b]];
      dx -= length * std::round(dx / length);
      const double dy = pos->real[3 * slab[a] + 1] - pos->real[3 * slab[b] + 1];
      if (dx * dx + dy * dy < 1.5 * 1.5) {
        ++coordination[slab[a]];
        ++coordination[slab[b]];
      }
    }
  // Interior particles (away from the surfaces, y 8 ... 40), under the tool and far from it.
  int centre = 0, centre_broken = 0, far = 0, far_broken = 0;
  for (const std::size_t i : slab) {
    const double x = pos->real[3 * i], y = pos->real[3 * i + 1];
    if (y < 8.0 || y > 40.0) continue;
    if (std::abs(x - 67.2) < 15.0) {
      ++centre;
      centre_broken += coordination[i] < 5;
    } else if (x < 25.0 || x > 110.0) {
      ++far;
      far_broken += coordination[i] < 5;
    }
  }
  const double centre_fraction = static_cast<double>(centre_broken) / centre;
  const double far_fraction = static_cast<double>(far_broken) / far;
  std::printf(
      "particles with fewer than 5 neighbours: %.1f %% of %d under the tool, %.1f %% of "
      "%d far from it\n",
      100 * centre_fraction, centre, 100 * far_fraction, far);
  EXPECT_GT(centre_fraction, 0.04);
  EXPECT_LT(far_fraction, 0.01);
  // The pictures are coloured by the damage the engine tracked.
  EXPECT_TRUE(std::filesystem::exists(run.dir + "/images/frame_000002500.png"));
}

}  // namespace
}  // namespace macromd::testing
