// examples/fig12-soft-hard-wall.toml at its own size (1656 particles): the projectile goes
// through the soft wall, and the hard wall (2 epsilon, nothing else changed) stops it more.
#include <gtest/gtest.h>

#include <cmath>

#include "examples/example_run.hpp"
#include "support/temp_dir.hpp"

namespace macromd::testing {
namespace {

TEST(Fig12SoftHardWall, HardWallSlowsTheProjectileMoreThanTheSoftOne) {
  TempDir tmp;
  const ExampleRun soft = run_example("fig12-soft-hard-wall", "", tmp.path() / "soft");
  const ExampleRun hard =
      run_example("fig12-soft-hard-wall", "--set species.wall.epsilon=2", tmp.path() / "hard");
  ASSERT_EQ(soft.frames.size(), 2u);
  ASSERT_EQ(hard.frames.size(), 2u);
  EXPECT_EQ(soft.last("lost"), 0.0);

  const double start_y = group_mean(soft.frames.front(), "projectile", "pos", 1);
  const double start_vy = group_mean(soft.frames.front(), "projectile", "velo", 1);
  EXPECT_NEAR(start_vy, -8.0, 1e-12);
  const double soft_y = group_mean(soft.frames.back(), "projectile", "pos", 1);
  const double hard_y = group_mean(hard.frames.back(), "projectile", "pos", 1);
  const double soft_vy = group_mean(soft.frames.back(), "projectile", "velo", 1);
  const double hard_vy = group_mean(hard.frames.back(), "projectile", "velo", 1);
  std::printf("projectile: start y %.2f; soft wall: y %.2f vy %.3f; hard wall: y %.2f vy %.3f\n",
              start_y, soft_y, soft_vy, hard_y, hard_vy);

  // Through the soft wall: the disc (radius 5) is wholly below the wall's bottom face, y = 42.
  EXPECT_LT(soft_y + 5.0, 42.0);
  // The wall took momentum: the projectile is much slower than it came.
  EXPECT_GT(soft_vy, -0.6 * 8.0);
  // The hard wall held it back more: it is higher and slower.
  EXPECT_GT(hard_y, soft_y + 0.5);
  EXPECT_GT(hard_vy, soft_vy + 0.05);
}

}  // namespace
}  // namespace macromd::testing
