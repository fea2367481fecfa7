// The squeeze at tool velocities v, 2v, 4v (Fig. 5, which is Fig. 2's set-up) at its own size.
// (Fig. 4's penetration against temperature: fig4_depth_test.cpp.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "examples/example_run.hpp"
#include "support/temp_dir.hpp"

namespace macromd::testing {
namespace {

// All three runs take the tool 20 sigma deep; the faster it goes, the more work it takes.
TEST(Fig5ToolVelocity, SameDepthCostsMoreWorkAtHigherToolSpeed) {
  TempDir tmp;
  std::vector<double> work;
  for (const int k : {1, 2, 4}) {
    const ExampleRun run = run_example(
        "fig5-tool-velocity",
        fmt::format("--set body.tool.velocity=[0,-{}] --set stage.squeeze.steps={}", k, 4000 / k),
        tmp.path() / fmt::format("v{}", k));
    EXPECT_NEAR(run.last("tool.tool.travel"), 20.0, 1e-9);
    work.push_back(run.last("tool.tool.work"));
    EXPECT_TRUE(std::filesystem::exists(
        run.dir + fmt::format("/fields/velocity/speed_{:09d}.png", 1000 + 4000 / k)));
    if (k != 1) continue;
    // The squeeze lowers the slab under the tool by the tool's travel: every slab particle
    // below the tool's footprint (x 62.2-72.2) is beneath the tool's bottom, 50 - 20 = 30
    // (material squeezed up beside the tool may flow over its top, y > 36).
    ASSERT_EQ(run.frames.size(), 2u);
    const XyzFrame& last = run.frames.back();
    const XyzColumn* group = last.find("group");
    const XyzColumn* pos = last.find("pos");
    double highest = -1e300;
    for (std::size_t i = 0; i < last.n; ++i) {
      const double x = pos->real[3 * i];
      if (group->text[i] == "slab" && x > 63.0 && x < 71.4 && pos->real[3 * i + 1] < 33.0)
        highest = std::max(highest, pos->real[3 * i + 1]);
    }
    std::printf("highest slab particle under the tool: y = %.2f (was 48)\n", highest);
    EXPECT_LT(highest, 30.0);
    EXPECT_GT(highest, 25.0);
  }
  std::printf("tool work to 20 sigma: v %.0f, 2v %.0f, 4v %.0f\n", work[0], work[1], work[2]);
  EXPECT_GT(work[1], 1.2 * work[0]);
  EXPECT_GT(work[2], 1.2 * work[1]);
}

}  // namespace
}  // namespace macromd::testing
