// Conservation laws of NVE Lennard-Jones runs: total energy (relative drift below 1e-4 over
// 10,000 steps at dt = 0.005) and total momentum (to 1e-12) in periodic boxes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "macromd/engine/simulation.hpp"
#include "macromd/force/lennard_jones.hpp"
#include "macromd/force/pair_force.hpp"
#include "macromd/io/thermo_log.hpp"
#include "macromd/scene/liquid.hpp"

namespace macromd {
namespace {

template <int D>
std::vector<Thermo<D>> run_liquid(const LiquidSpec& spec, std::int64_t steps,
                                  std::int64_t interval) {
  System<D> system = make_lattice_liquid<D>(spec);
  ForceField<D> forces;
  forces.add(std::make_unique<PairForce<D, LennardJones>>(system.pairs));
  Simulation<D> sim(std::move(system), std::move(forces), EngineSettings{});
  auto log = std::make_unique<ThermoLog<D>>(interval, "", nullptr);
  const ThermoLog<D>* thermo = log.get();
  sim.add_observer(std::move(log));
  sim.setup();
  sim.run(steps);
  sim.finish();
  return thermo->history();
}

template <int D>
void expect_energy_conserved(const std::vector<Thermo<D>>& history, double tolerance) {
  const double e0 = history.front().total_energy;
  double worst = 0.0;
  for (const Thermo<D>& t : history) worst = std::max(worst, std::abs(t.total_energy - e0));
  ::testing::Test::RecordProperty("relative_energy_drift", std::to_string(worst / std::abs(e0)));
  std::printf("relative energy drift %.3g (E(0) = %.6g per particle)\n", worst / std::abs(e0), e0);
  EXPECT_LT(worst / std::abs(e0), tolerance)
      << "E(0) = " << e0 << ", worst |E(t) - E(0)| = " << worst;
  // The run must have been a liquid, not a frozen lattice: the temperature moved.
  EXPECT_GT(std::abs(history.back().temperature - history.front().temperature), 0.05);
}

TEST(Conservation, LiquidEnergyDriftBelowOneIn1e4Over10000Steps2D) {
  LiquidSpec spec;  // hex lattice, density 0.8, T = 1, rc = 2.5, dt = 0.005
  spec.cells = 46;  // 2 * 46^2 = 4232 particles
  const auto history = run_liquid<2>(spec, 10000, 100);
  ASSERT_EQ(history.front().n, 4232);
  expect_energy_conserved(history, 1e-4);
}

TEST(Conservation, LiquidEnergyDriftBelowOneIn1e4Over10000Steps3D) {
  LiquidSpec spec;  // fcc lattice, density 0.8442, T = 1.44, rc = 2.5, dt = 0.005
  spec.cells = 10;  // 4 * 10^3 = 4000 particles
  spec.density = 0.8442;
  spec.temperature = 1.44;
  const auto history = run_liquid<3>(spec, 10000, 100);
  ASSERT_EQ(history.front().n, 4000);
  expect_energy_conserved(history, 1e-4);
}

template <int D>
void expect_momentum_conserved(const LiquidSpec& spec) {
  const auto history = run_liquid<D>(spec, 2000, 50);
  for (const Thermo<D>& t : history)
    for (int d = 0; d < D; ++d)
      EXPECT_LT(std::abs(t.momentum[d]), 1e-12 * t.n) << "step " << t.step << " axis " << d;
}

TEST(Conservation, TotalMomentumStaysZeroInPeriodicRun2D) {
  LiquidSpec spec;
  spec.cells = 20;
  expect_momentum_conserved<2>(spec);
}

TEST(Conservation, TotalMomentumStaysZeroInPeriodicRun3D) {
  LiquidSpec spec;
  spec.cells = 6;
  spec.density = 0.8442;
  spec.temperature = 1.44;
  expect_momentum_conserved<3>(spec);
}

}  // namespace
}  // namespace macromd
