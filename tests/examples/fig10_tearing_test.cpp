// The examples built from springs at their own sizes: the parachute of Fig. 10 and the
// tearing-off experiment (the paper's ref. [14]).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "examples/example_run.hpp"
#include "support/temp_dir.hpp"

namespace macromd::testing {
namespace {

constexpr double kLoadMass = 0.5;  // examples/fig10-parachute.toml, species "load"

// Centre of mass height of the whole parachute (cloth mass 1, load kLoadMass).
double centre_of_mass_height(const XyzFrame& frame) {
  const XyzColumn* species = frame.find("type_name");
  const XyzColumn* pos = frame.find("pos");
  double m_sum = 0.0, my = 0.0;
  for (std::size_t i = 0; i < frame.n; ++i) {
    const double m = species->text[i] == "load" ? kLoadMass : 1.0;
    m_sum += m;
    my += m * pos->real[3 * i + 1];
  }
  return my / m_sum;
}

// The canopy's extent: its width, and its height above its lowest particle (the rim).
struct CanopyShape {
  double width = 0.0, height = 0.0;
};
CanopyShape canopy_shape(const XyzFrame& frame) {
  const XyzColumn* group = frame.find("group");
  const XyzColumn* pos = frame.find("pos");
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  for (std::size_t i = 0; i < frame.n; ++i)
    if (group->text[i] == "canopy")
      for (int k = 0; k < 2; ++k) {
        lo[k] = std::min(lo[k], pos->real[3 * i + k]);
        hi[k] = std::max(hi[k], pos->real[3 * i + k]);
      }
  return {hi[0] - lo[0], hi[1] - lo[1]};
}

// Drag acts on the canopy only: in steady fall M g = gamma N_canopy v.
TEST(Fig10Parachute, FallsAtTheTerminalVelocityTheDragSets) {
  TempDir tmp;
  const ExampleRun run = run_example("fig10-parachute", "", tmp.path() / "run");
  ASSERT_EQ(run.frames.size(), 31u);  // every 1000 steps of 30000, and step 0
  std::size_t canopy = 0, cloth = 0, load = 0;
  const XyzFrame& first = run.frames.front();
  for (std::size_t i = 0; i < first.n; ++i) {
    canopy += first.find("group")->text[i] == "canopy";
    (first.find("type_name")->text[i] == "load" ? load : cloth) += 1;
  }
  const double mass = static_cast<double>(cloth) + kLoadMass * static_cast<double>(load);
  const double terminal = mass * 0.1 / (5.0 * static_cast<double>(canopy));
  // Mean velocity over the last 50 tau (10 000 steps, 10 frames).
  const double fall = centre_of_mass_height(run.frames[20]) - centre_of_mass_height(run.frames[30]);
  const double velocity = fall / 50.0;
  std::printf("%zu canopy particles, mass %.0f: terminal velocity %.4f, measured %.4f\n", canopy,
              mass, terminal, velocity);
  EXPECT_NEAR(velocity, terminal, 0.03 * terminal);
  // Without drag the same parachute falls freely: after 150 tau it would be 1125 sigma lower.
  EXPECT_LT(centre_of_mass_height(run.frames[0]) - centre_of_mass_height(run.frames[30]), 80.0);
  // The light load keeps the canopy open: a dome at least 3/4 of its first width (28 sigma),
  // not taller than it is wide (a load of mass 5 made it a bell 19 wide and 25 tall).
  const CanopyShape before = canopy_shape(run.frames.front());
  const CanopyShape after = canopy_shape(run.frames.back());
  std::printf("canopy width %.1f -> %.1f, height above its rim %.1f -> %.1f sigma\n", before.width,
              after.width, before.height, after.height);
  EXPECT_GT(after.width, 0.75 * before.width);
  EXPECT_LT(after.height, after.width);
}

// The paper's version, without air: every particle falls with g, no spring is stretched, and
// the canopy keeps its shape (to 1 %) while the whole has fallen g t^2 / 2.
TEST(Fig10Parachute, WithoutAirItFallsFreelyAndKeepsItsShape) {
  TempDir tmp;
  const ExampleRun run =
      run_example("fig10-parachute",
                  "--set drag.0.gamma=0 --set stage.fall.steps=4000 "
                  "--set output.image.0.every=100000 --set output.image.0.movie=false",
                  tmp.path() / "run");
  ASSERT_EQ(run.frames.size(), 5u);
  const double t = 4000 * 0.005;
  const double fall =
      centre_of_mass_height(run.frames.front()) - centre_of_mass_height(run.frames.back());
  EXPECT_NEAR(fall, 0.5 * 0.1 * t * t, 1e-6 * fall);
  const CanopyShape before = canopy_shape(run.frames.front());
  const CanopyShape after = canopy_shape(run.frames.back());
  EXPECT_NEAR(after.width, before.width, 0.01 * before.width);
  EXPECT_NEAR(after.height, before.height, 0.01 * before.height);
}

// Clusters of the strip's particles: joined when closer than 1.5 sigma.
std::vector<std::size_t> cluster_sizes(const XyzFrame& frame, const std::string& group) {
  const XyzColumn* groups = frame.find("group");
  const XyzColumn* pos = frame.find("pos");
  std::vector<std::size_t> members;
  for (std::size_t i = 0; i < frame.n; ++i)
    if (groups->text[i] == group) members.push_back(i);
  std::vector<std::size_t> parent(members.size());
  std::iota(parent.begin(), parent.end(), 0);
  const auto root = [&](std::size_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  for (std::size_t a = 0; a < members.size(); ++a)
    for (std::size_t b = a + 1; b < members.size(); ++b) {
      const double dx = pos->real[3 * members[a]] - pos->real[3 * members[b]];
      const double dy = pos->real[3 * members[a] + 1] - pos->real[3 * members[b] + 1];
      if (dx * dx + dy * dy < 1.5 * 1.5) parent[root(a)] = root(b);
    }
  std::vector<std::size_t> sizes(members.size(), 0);
  for (std::size_t a = 0; a < members.size(); ++a) ++sizes[root(a)];
  sizes.erase(std::remove(sizes.begin(), sizes.end(), 0u), sizes.end());
  std::sort(sizes.rbegin(), sizes.rend());
  return sizes;
}

TEST(TearingOff, StripTearsInTwoAndTheToolStopsDoingWork) {
  TempDir tmp;
  const ExampleRun run = run_example("tearing-off", "", tmp.path() / "run");
  ASSERT_EQ(run.frames.size(), 2u);
  EXPECT_EQ(cluster_sizes(run.frames.front(), "strip").size(), 1u);
  const std::vector<std::size_t> pieces = cluster_sizes(run.frames.back(), "strip");
  ASSERT_GE(pieces.size(), 2u);
  std::printf("strip pieces at the end: %zu, the two largest %zu and %zu particles\n",
              pieces.size(), pieces[0], pieces[1]);
  EXPECT_GT(pieces[1], 50u);  // torn in two, not just a few particles plucked off

  // The work the grip does: it grows while the strip is stretched, and no longer once it has
  // torn (travel 10 sigma onwards).
  const auto& travel = run.column("tool.grip.travel");
  const auto& work = run.column("tool.grip.work");
  const auto at = [&](double t) {
    return work[std::lower_bound(travel.begin(), travel.end(), t - 1e-9) - travel.begin()];
  };
  std::printf("tool work: travel 1: %.1f, 10: %.1f, 25: %.1f\n", at(1.0), at(10.0), at(25.0));
  EXPECT_GT(at(10.0), 1.3 * at(1.0));
  EXPECT_NEAR(at(25.0), at(10.0), 0.1 * at(10.0));
}

}  // namespace
}  // namespace macromd::testing
