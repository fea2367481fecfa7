// The Langevin stage thermostat: 1e4 particles of a 2D Lennard-Jones liquid settle at the
// target temperature; an ideal gas relaxes as T(t) = T + (T0 - T) exp(-2 t / tau_d) and settles
// at T; and the random forces, keyed by (seed, id, step), give bitwise-identical runs on 1 and
// 2 threads.
#include "macromd/integrate/langevin.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstring>
#include <map>

#include "macromd/scene/liquid.hpp"
#include "macromd/scene/velocities.hpp"
#include "support/test_systems.hpp"

namespace macromd {
namespace {

std::unique_ptr<StepOperation<2>> langevin(double temperature, double damping) {
  return std::make_unique<LangevinThermostat<2>>(
      std::vector<LangevinSettings>{{temperature, damping}});
}

double mean_temperature(const std::vector<Thermo<2>>& rows, std::int64_t from_step) {
  double sum = 0.0;
  int n = 0;
  for (const Thermo<2>& t : rows)
    if (t.step >= from_step) {
      sum += t.temperature;
      ++n;
    }
  return sum / n;
}

TEST(Langevin, LennardJonesLiquidOfTenThousandReachesTheTargetTemperature) {
  LiquidSpec spec;
  spec.cells = 71;  // hex, 2 x 71 x 71 = 10082 particles
  System<2> s = make_lattice_liquid<2>(spec);
  ASSERT_EQ(s.particles.n_local(), 10082u);
  ForceField<2> forces = testing::lj_forces(s);
  EngineSettings settings;
  settings.seed = 12;
  Simulation<2> sim(std::move(s), std::move(forces), settings);
  auto log = std::make_unique<ThermoLog<2>>(20, "", nullptr);
  const ThermoLog<2>* thermo = log.get();
  sim.add_observer(std::move(log));
  const double target = 0.6;
  sim.add_operation(langevin(target, 0.5));
  sim.setup();
  sim.run(1200);  // 6 tau, 12 damping times
  const double mean = mean_temperature(thermo->history(), 600);
  std::printf("[ measured ] LJ liquid (N = 1e4) Langevin T = %.5f, target %.3f (%.2f %%)\n", mean,
              target, 100.0 * (mean - target) / target);
  EXPECT_NEAR(mean, target, 0.02 * target);
}

// Non-interacting particles: only the thermostat acts.
Simulation<2> ideal_gas(double t0, std::uint64_t seed) {
  System<2> s;
  s.box = {{{0.0, 0.0}}, {{100.0, 100.0}}, {Boundary::kPeriodic, Boundary::kPeriodic}};
  s.pairs = PairTable({Species{"light", 1.0}, Species{"heavy", 4.0}}, 2.5);
  std::int64_t id = 1;
  for (int i = 0; i < 100; ++i)
    for (int j = 0; j < 100; ++j, ++id)
      s.particles.add(Vec<2>{{i + 0.5, j + 0.5}}, Vec<2>{}, static_cast<int>(id % 2), id);
  assign_temperature(s, t0, seed);
  EngineSettings settings;
  settings.seed = seed;
  settings.dt = 0.005;
  settings.skin = 1.0;  // nothing interacts: rebuild the (empty) list rarely
  return Simulation<2>(std::move(s), ForceField<2>{}, settings);
}

TEST(Langevin, IdealGasRelaxesWithTheDampingTimeToTheTargetTemperature) {
  Simulation<2> sim = ideal_gas(2.0, 3);
  auto log = std::make_unique<ThermoLog<2>>(10, "", nullptr);
  const ThermoLog<2>* thermo = log.get();
  sim.add_observer(std::move(log));
  const double target = 0.5, damping = 1.0;
  sim.add_operation(langevin(target, damping));
  sim.setup();
  sim.run(1200);  // 6 tau
  const auto& rows = thermo->history();
  // Relaxation: T(t) - T = (T0 - T) exp(-2 t / tau_d), checked where the excess is still large.
  // One row of 1e4 particles scatters by sqrt(2 / (D N)) = 1 %; a tau_d off by 20 % would move
  // T(0.5) by 8 %.
  for (const Thermo<2>& t : rows) {
    if (t.step == 0 || t.time > 1.0 + 1e-9 || t.step % 50 != 0) continue;
    const double expected = target + (2.0 - target) * std::exp(-2.0 * t.time / damping);
    EXPECT_NEAR(t.temperature, expected, 0.035 * expected) << "t = " << t.time;
  }
  const double mean = mean_temperature(rows, 600);
  std::printf("[ measured ] ideal gas Langevin T = %.5f, target %.3f\n", mean, target);
  EXPECT_NEAR(mean, target, 0.015 * target);
}

struct State {
  std::map<std::int64_t, std::vector<double>> by_id;
  std::vector<double> temperatures;
};

State langevin_run(int threads) {
  omp_set_num_threads(threads);
  LiquidSpec spec;
  spec.cells = 20;
  System<2> s = make_lattice_liquid<2>(spec);
  ForceField<2> forces = testing::lj_forces(s);
  EngineSettings settings;
  settings.seed = 99;
  Simulation<2> sim(std::move(s), std::move(forces), settings);
  auto log = std::make_unique<ThermoLog<2>>(10, "", nullptr);
  const ThermoLog<2>* thermo = log.get();
  sim.add_observer(std::move(log));
  sim.add_operation(langevin(1.2, 0.3));
  sim.setup();
  sim.run(200);
  State out;
  for (const Thermo<2>& t : thermo->history()) out.temperatures.push_back(t.temperature);
  const auto& p = sim.system().particles;
  for (std::size_t i = 0; i < p.n_local(); ++i)
    out.by_id[p.id[i]] = {p.x[0][i], p.x[1][i], p.v[0][i], p.v[1][i]};
  omp_set_num_threads(1);
  return out;
}

TEST(Langevin, OneAndTwoThreadsGiveBitwiseIdenticalRuns) {
  const State one = langevin_run(1);
  const State two = langevin_run(2);
  ASSERT_EQ(one.temperatures.size(), two.temperatures.size());
  EXPECT_EQ(std::memcmp(one.temperatures.data(), two.temperatures.data(),
                        one.temperatures.size() * sizeof(double)),
            0);
  ASSERT_EQ(one.by_id.size(), two.by_id.size());
  for (const auto& [id, row] : one.by_id)
    EXPECT_EQ(std::memcmp(row.data(), two.by_id.at(id).data(), 4 * sizeof(double)), 0)
        << "particle " << id;
  EXPECT_NE(one.temperatures.front(), one.temperatures.back()) << "the thermostat did act";
}

}  // namespace
}  // namespace macromd
