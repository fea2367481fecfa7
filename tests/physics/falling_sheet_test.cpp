// The falling sheet of paper section 5 (Fig. 9), from a scenario: 400 particles on a 20 x 20
// square lattice joined by damped springs to their nearest neighbours and diagonals, falling
// under gravity onto a fixed ball. Internal forces (springs, dashpots, LJ) cancel in pairs, so
// until the sheet comes within the LJ cutoff of the ball its centre of mass falls exactly as a
// point would: z = z0 - g t^2 / 2 (leap-frog is exact for a constant force). Afterwards the
// ball holds the sheet up: the centre of mass lags behind free fall and comes to rest above
// the ball. A second, undamped sheet conserves its total energy, gravity's m g h included.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "macromd/io/thermo_log.hpp"
#include "macromd/scenario/parse.hpp"
#include "macromd/setup/build_model.hpp"

namespace macromd {
namespace {

const char* kSheet = R"(
[simulation]
dimension = 3
timestep = 0.005
[[stage]]
steps = 1
[box]
hi = [40, 40, 40]
boundary = "open"
[[species]]
name = "cloth"
[[species]]
name = "hard"
epsilon = 2.0
[[pair]]
species = ["cloth", "cloth"]
cutoff = 1.12
[[body]]
name = "sheet"
species = "cloth"
shape = { type = "box", lo = [10.0, 10.0, 32.0], hi = [30.0, 30.0, 32.5] }
lattice = { type = "sc", spacing = 1.0 }
bonds = { factor = 1.5, stiffness = 100.0, damping = 2.0 }
[[body]]
name = "ball"
species = "hard"
role = "fixed"
shape = { type = "sphere", center = [19.5, 19.5, 20.0], radius = 4.0 }
lattice = { type = "sc", spacing = 1.0 }
[[gravity]]
g = [0, 0, -1]
)";

struct Sheet {
  std::unique_ptr<Simulation<3>> sim;
  double mass = 0.0;
};

Sheet build(const std::string& text) {
  const Scenario scenario = parse_scenario(text, "sheet.toml", ".");
  Model<3> model = build_model<3>(scenario);
  EXPECT_EQ(model.bodies[0].particles, 400u);
  // 2 x 20 x 19 edges and 2 x 19 x 19 diagonals.
  EXPECT_EQ(model.bodies[0].bonds, 2u * 20 * 19 + 2u * 19 * 19);
  EXPECT_EQ(model.system.bonds.size(), model.bodies[0].bonds);
  Sheet sheet;
  sheet.mass = 400.0;
  sheet.sim = std::make_unique<Simulation<3>>(std::move(model.system), std::move(model.forces),
                                              model.settings);
  prepare_from_scenario(*sheet.sim, scenario);
  return sheet;
}

double sheet_height(const Simulation<3>& sim) {
  const auto& p = sim.system().particles;
  double z = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < p.n_local(); ++i)
    if (p.group[i] == 0) {
      z += p.x[2][i];
      ++n;
    }
  EXPECT_EQ(n, 400);
  return z / n;
}

double lowest_gap(const Simulation<3>& sim) {
  // The sheet's lowest particle above the ball's highest.
  const auto& p = sim.system().particles;
  double sheet = 1e300, ball = -1e300;
  for (std::size_t i = 0; i < p.n_local(); ++i)
    if (p.group[i] == 0) {
      sheet = std::min(sheet, p.x[2][i]);
    } else {
      ball = std::max(ball, p.x[2][i]);
    }
  return sheet - ball;
}

TEST(FallingSheet, CentreOfMassFallsFreelyUntilTheSheetMeetsTheBall) {
  Sheet sheet = build(kSheet);
  Simulation<3>& sim = *sheet.sim;
  const double z0 = sheet_height(sim), dt = 0.005;
  EXPECT_DOUBLE_EQ(z0, 32.0);
  ASSERT_GT(sim.system().particles.n_local(), 600u);  // sheet and ball
  // The sheet stays flat while it falls: its gap to the ball's top (9) closes to within the
  // sheet-ball LJ cutoff (2.5) at t = sqrt(2 (9 - 2.6)) = 3.6.
  const double gap0 = lowest_gap(sim);
  EXPECT_NEAR(gap0, 9.0, 1e-12);
  int steps = 0;
  while (lowest_gap(sim) > 2.6) {
    sim.run(10);
    steps += 10;
    const double t = steps * dt;
    const double free_fall = z0 - 0.5 * t * t;
    // Round-off: a few 1e-16 of the height per step; 1e-9 of the fall allows it from t = dt.
    ASSERT_NEAR(sheet_height(sim), free_fall, 1e-9 * (z0 - free_fall)) << "t = " << t;
  }
  const double t_contact = steps * dt;
  EXPECT_NEAR(t_contact, std::sqrt(2.0 * (gap0 - 2.6)), 10 * dt);
  // Then the ball holds it: draped over it, far above where free fall would be.
  sim.run(2000);
  const double t = (steps + 2000) * dt;
  EXPECT_GT(sheet_height(sim), z0 - 0.5 * t * t + 50.0);
  EXPECT_GT(sheet_height(sim), 16.0);
  EXPECT_LT(sheet_height(sim), 26.0);
  EXPECT_EQ(sim.system().broken_bonds(), 0u);
}

TEST(FallingSheet, UndampedSheetConservesEnergyWithGravitysPotential) {
  std::string text = kSheet;
  text.replace(text.find("damping = 2.0"), 13, "damping = 0.0");
  Sheet sheet = build(text);
  Simulation<3>& sim = *sheet.sim;
  auto log = std::make_unique<ThermoLog<3>>(50, "", nullptr);
  const ThermoLog<3>* thermo = log.get();
  sim.add_observer(std::move(log));
  sim.setup();
  sim.run(600);  // t = 3, before the sheet meets the ball: a fall of 4.5
  const auto& h = thermo->history();
  const double e0 = h.front().total_energy;
  double worst = 0.0;
  for (const auto& row : h) worst = std::max(worst, std::abs(row.total_energy - e0));
  // Per particle over sheet and ball: 4.5 x 400 / N of kinetic energy gained.
  const double fallen = h.back().kinetic_energy;
  EXPECT_GT(fallen, 2.0);
  EXPECT_LT(worst, 1e-4 * fallen) << "E(0) = " << e0;
}

}  // namespace
}  // namespace macromd
