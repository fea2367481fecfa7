// Profiles and probes against exact values: a strip through a uniform lattice holds a known
// number of points per bin; probes in a system moving as a whole see its velocity and no heat.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/field_test_systems.hpp"
#include "macromd/analysis/line_profile.hpp"
#include "macromd/analysis/probe_series.hpp"

namespace macromd {
namespace {

TEST(LineProfile, StripThroughALatticeGivesTheExactDensityPerBin) {
  // Points at (i + 1/2) * 1.1; a line along x at y = 11 with width 2.2 holds the rows at
  // y = 10.45 and 11.55; bins of 2.2 along x hold two columns: 4 points in 2.2 x 2.2.
  System<2> s = testing::lattice_system<2>(20, 1.1);
  ForceField<2> forces = testing::lj_forces(s);
  Simulation<2> sim(std::move(s), std::move(forces), EngineSettings{});
  auto owned = std::make_unique<LineProfile<2>>(WindowClock{1, 1}, 1, std::vector<double>{0, 11},
                                                std::vector<double>{22, 11}, 10, 2.2,
                                                FieldSelection{}, nullptr);
  auto* profile = owned.get();
  sim.add_observer(std::move(owned));
  sim.setup();
  const ProfileWindow& w = *profile->last_window();
  ASSERT_EQ(w.table.rows, 10u);
  for (std::size_t k = 0; k < 10; ++k) {
    EXPECT_DOUBLE_EQ(w.distance[k], 1.1 + 2.2 * static_cast<double>(k));
    EXPECT_EQ(testing::values(FieldWindow{0, 0, 0, 0, {}, w.table, {}}, "samples")[k], 4.0);
    EXPECT_DOUBLE_EQ(w.table.find("number_density")->values[k], 4.0 / (2.2 * 2.2));
  }
}

TEST(ProbeSeries, ProbesInAMovingSystemSeeItsVelocityAndNoHeat) {
  const Vec<3> u{{0.2, 0.1, -0.4}};
  System<3> s = testing::lattice_system<3>(8, 1.1, u);
  ForceField<3> forces = testing::lj_forces(s);
  Simulation<3> sim(std::move(s), std::move(forces), EngineSettings{});
  std::vector<ProbeWindow> windows;
  auto owned = std::make_unique<ProbeSeries<3>>(
      WindowClock{2, 3}, 5, std::vector<std::vector<double>>{{3, 3, 3}, {6, 5, 4.4}}, 1.7,
      FieldSelection{}, [&windows](const ProbeWindow& w) { windows.push_back(w); });
  sim.add_observer(std::move(owned));
  sim.setup();
  sim.run(12);
  ASSERT_EQ(windows.size(), 2u);  // ending at steps 6 and 12
  const ProbeWindow& w = windows.back();
  EXPECT_EQ(w.step, 12);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(w.table.find("valid")->values[k], 1.0);
    EXPECT_NEAR(w.table.find("velocity_x")->values[k], u[0], 1e-12);
    EXPECT_NEAR(w.table.find("velocity_z")->values[k], u[2], 1e-12);
    EXPECT_LT(w.table.find("temperature")->values[k], 1e-24);
  }
}

}  // namespace
}  // namespace macromd
