// examples/fig12-soft-hard-wall.toml at its own size (3.4e3 particles): both walls in one run,
// side by side; the projectile goes through the soft wall, and the hard wall (2 epsilon,
// nothing else changed) stops its projectile more.
#include <gtest/gtest.h>

#include <cmath>

#include "examples/example_run.hpp"
#include "support/temp_dir.hpp"

namespace macromd::testing {
namespace {

TEST(Fig12SoftHardWall, HardWallSlowsTheProjectileMoreThanTheSoftOne) {
  TempDir tmp;
  const ExampleRun run = run_example("fig12-soft-hard-wall", "", tmp.path() / "run");
  ASSERT_EQ(run.frames.size(), 2u);
  EXPECT_EQ(run.last("lost"), 0.0);
  const XyzFrame& first = run.frames.front();
  const XyzFrame& last = run.frames.back();

  const double start_y = group_mean(first, "projectile_soft", "pos", 1);
  const double start_vy = group_mean(first, "projectile_soft", "velo", 1);
  EXPECT_NEAR(start_vy, -3.0, 1e-12);
  EXPECT_NEAR(group_mean(first, "projectile_hard", "pos", 1), start_y, 1e-9);
  const double soft_y = group_mean(last, "projectile_soft", "pos", 1);
  const double hard_y = group_mean(last, "projectile_hard", "pos", 1);
  const double soft_vy = group_mean(last, "projectile_soft", "velo", 1);
  const double hard_vy = group_mean(last, "projectile_hard", "velo", 1);
  std::printf("projectile: start y %.2f; soft wall: y %.2f vy %.3f; hard wall: y %.2f vy %.3f\n",
              start_y, soft_y, soft_vy, hard_y, hard_vy);

  // Through the soft wall: the disc (radius 5) is wholly below the wall's bottom face, y = 42.
  EXPECT_LT(soft_y + 5.0, 42.0);
  // The wall took momentum: the projectile is much slower than it came.
  EXPECT_GT(soft_vy, -0.8 * 3.0);
  // The hard wall held it back more: it is higher and slower.
  EXPECT_GT(hard_y, soft_y + 2.0);
  EXPECT_GT(hard_vy, soft_vy + 0.2);
}

}  // namespace
}  // namespace macromd::testing
