// The field averager against exact values: density of a lattice, mean velocity and zero
// temperature of a system moving as a whole, Maxwell-Boltzmann temperature, the virial pressure
// summed over the box against the engine's global pressure, the ideal gas p = n k T, and the
// window arithmetic.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/field_test_systems.hpp"
#include "macromd/observe/thermo.hpp"
#include "macromd/scenario/parse.hpp"
#include "macromd/setup/build_model.hpp"

namespace macromd {
namespace {

using testing::field_run;
using testing::lattice_system;
using testing::values;

FieldAveragerSettings settings(double cell, std::int64_t every = 1, std::int64_t samples = 1,
                               int dim = 2) {
  FieldAveragerSettings s;
  s.every = every;
  s.samples = samples;
  s.cell_size.assign(static_cast<std::size_t>(dim), cell);
  return s;
}

TEST(FieldAverager, UniformLatticeGivesTheExactDensityInEveryCell2D) {
  // 20 x 20 points of spacing 1.1, cells of 2.2: four points in every cell.
  auto run = field_run(lattice_system<2>(20, 1.1), settings(2.2));
  run.sim->setup();  // step 0 completes a one-snapshot window
  const auto& w = *run.averager->last_window();
  EXPECT_EQ(w.grid.cells[0], 10);
  EXPECT_EQ(w.grid.cells[1], 10);
  const double exact = 4.0 / (2.2 * 2.2);
  for (std::size_t b = 0; b < w.table.rows; ++b) {
    EXPECT_EQ(values(w, "samples")[b], 4.0);
    EXPECT_DOUBLE_EQ(values(w, "number_density")[b], exact);
    EXPECT_DOUBLE_EQ(values(w, "mass_density")[b], exact);
    EXPECT_EQ(values(w, "fraction.a")[b], 1.0);
  }
}

TEST(FieldAverager, UniformLatticeGivesTheExactDensityInEveryCell3D) {
  auto run = field_run(lattice_system<3>(8, 1.2), settings(2.4, 1, 1, 3));
  run.sim->setup();
  const auto& w = *run.averager->last_window();
  ASSERT_EQ(w.table.rows, 64u);
  for (std::size_t b = 0; b < w.table.rows; ++b)
    EXPECT_DOUBLE_EQ(values(w, "number_density")[b], 8.0 / std::pow(2.4, 3));
}

TEST(FieldAverager, MotionAsAWholeGivesMeanVelocityAndZeroTemperature) {
  const Vec<2> u{{0.3, -0.7}};
  auto run = field_run(lattice_system<2>(16, 1.1, u), settings(2.2, 2, 10));
  run.sim->setup();
  run.sim->run(20);
  const auto& w = *run.averager->last_window();
  EXPECT_EQ(w.step, 20);
  EXPECT_EQ(w.samples, 10);
  for (std::size_t b = 0; b < w.table.rows; ++b) {
    EXPECT_NEAR(values(w, "velocity_x")[b], u[0], 1e-12);
    EXPECT_NEAR(values(w, "velocity_y")[b], u[1], 1e-12);
    EXPECT_LT(std::abs(values(w, "temperature")[b]), 1e-24) << "cell " << b;
  }
}

TEST(FieldAverager, MaxwellBoltzmannSampleGivesItsTemperature) {
  // 2500 particles 3 sigma apart (beyond the cutoff: no forces) at T = 0.7.
  System<2> s = lattice_system<2>(50, 3.0);
  testing::maxwell_boltzmann(s, 0.7, 11);
  auto run = field_run(std::move(s), settings(75.0));
  run.sim->setup();
  const auto& w = *run.averager->last_window();
  ASSERT_EQ(w.table.rows, 4u);
  for (std::size_t b = 0; b < 4; ++b) {
    // The estimator's relative standard deviation is sqrt(2 / (D (N - 1))) = 0.040 for 625.
    const double t = values(w, "temperature")[b];
    const double sd = 0.7 * std::sqrt(2.0 / (2.0 * 624.0));
    std::printf("cell %zu: T = %.4f (expected 0.7 +- %.3f)\n", b, t, sd);
    EXPECT_NEAR(t, 0.7, 4.0 * sd);
  }
}

TEST(FieldAverager, IdealGasPressureIsDensityTimesTemperature) {
  System<2> s = lattice_system<2>(40, 3.0, {}, 1.0);  // cutoff 1 sigma: an ideal gas
  testing::maxwell_boltzmann(s, 1.3, 5);
  auto run = field_run(std::move(s), settings(30.0, 5, 4));
  run.sim->setup();
  run.sim->run(20);
  const auto& w = *run.averager->last_window();
  double mean_p = 0.0;
  for (std::size_t b = 0; b < w.table.rows; ++b) {
    const double n = values(w, "number_density")[b], t = values(w, "temperature")[b];
    const double p = values(w, "pressure")[b];
    EXPECT_NEAR(p, n * t, 1e-12 * std::abs(p)) << "cell " << b;  // no virial: p = n k T
    EXPECT_EQ(values(w, "pe_density")[b], 0.0);
    mean_p += p / static_cast<double>(w.table.rows);
  }
  // And n T close to the set-up's: n = 1/9, T = 1.3 within the sampling error (1600 particles,
  // four correlated snapshots: about 3.5 %).
  EXPECT_NEAR(mean_p, 1.3 / 9.0, 0.1 * 1.3 / 9.0);
}

// Sum over cells of (P_cell - n_cell T_cell) V_cell / V_box: the virial part only, to compare
// with the engine's global pressure minus its kinetic part.
template <int D>
void expect_virial_sum_matches(System<D> s, double cell, int steps) {
  auto run = field_run(std::move(s), settings(cell, 1, 1, D));
  run.sim->setup();
  run.sim->run(steps);
  const auto& w = *run.averager->last_window();
  const auto& sys = run.sim->system();
  const auto v = run.sim->whole_step_velocities();
  const Thermo<D> thermo = measure_thermo(sys, v);
  const double volume = sys.box.volume();
  double sum = 0.0, kinetic_sum = 0.0;
  for (std::size_t b = 0; b < w.table.rows; ++b) {
    ASSERT_EQ(values(w, "valid")[b], 1.0);
    const double n = values(w, "number_density")[b], t = values(w, "temperature")[b];
    sum += (values(w, "pressure")[b] - n * t) * w.grid.cell_volume() / volume;
    kinetic_sum += n * t;
  }
  // Global: P = (2 K_th + W) / (D V), with K_th = (D N - D) T / 2.
  const double n_total = static_cast<double>(sys.particles.n_local());
  const double virial_part =
      thermo.pressure - (D * n_total - D) * thermo.temperature / (D * volume);
  std::printf("virial pressure: cells %.15g, engine %.15g\n", sum, virial_part);
  EXPECT_NEAR(sum, virial_part, 1e-10 * std::abs(virial_part));
  EXPECT_GT(std::abs(virial_part), 0.01);  // the test means something
}

TEST(FieldAverager, VirialPressureSummedOverTheBoxIsTheEnginesPressure2D) {
  System<2> s;
  s.box = {{{0.0, 0.0}}, {{12.0, 12.0}}, {Boundary::kPeriodic, Boundary::kPeriodic}};
  s.pairs = PairTable({Species{"a", 1.0, 1.0, 1.0}, Species{"b", 2.0, 0.5, 1.1}}, 2.5);
  testing::add_random_particles(s, 110, 0.95, 3, 2);
  expect_virial_sum_matches(std::move(s), 3.0, 5);
}

TEST(FieldAverager, VirialPressureSummedOverTheBoxIsTheEnginesPressure3D) {
  System<3> s;
  s.box = {{{0.0, 0.0, 0.0}},
           {{7.0, 7.0, 7.0}},
           {Boundary::kPeriodic, Boundary::kPeriodic, Boundary::kReflecting}};
  s.pairs = PairTable({Species{"a", 1.0, 1.0, 1.0}}, 2.5);
  testing::add_random_particles(s, 250, 0.95, 4);
  expect_virial_sum_matches(std::move(s), 3.5, 5);
}

// Bonds (springs with dashpots) and gravity: the springs' virial is in the cells' pressure as
// in the engine's; gravity adds energy but no virial.
TEST(FieldAverager, VirialPressureSumIncludesBondsAsTheEngineDoes) {
  const Scenario scenario = parse_scenario(R"(
[simulation]
dimension = 2
[[stage]]
steps = 10
[box]
hi = [30, 20]
boundary = ["periodic", "reflecting"]
[[species]]
name = "a"
[[body]]
name = "sheet"
species = "a"
shape = { type = "rectangle", lo = [5, 5], hi = [25, 12] }
lattice = { type = "square", spacing = 1.0 }
temperature = 0.3
bonds = { stiffness = 80.0, damping = 1.0, exclude_lj = false }
[[gravity]]
g = [0, -0.5]
)",
                                           "bonded.toml", ".");
  Model<2> model = build_model<2>(scenario);
  ASSERT_FALSE(model.system.bonds.empty());
  auto averager =
      std::make_unique<FieldAverager<2>>(settings(3.0), std::vector<std::unique_ptr<FieldSink>>{});
  auto* fields = averager.get();
  Simulation<2> sim(std::move(model.system), std::move(model.forces), model.settings);
  sim.add_observer(std::move(averager));
  sim.setup();
  sim.run(10);
  const auto& w = *fields->last_window();
  const auto& sys = sim.system();
  const Thermo<2> thermo = measure_thermo(sys, sim.whole_step_velocities());
  const double volume = sys.box.volume();
  const double n_total = static_cast<double>(sys.particles.n_local());
  const double engine = thermo.pressure - (2.0 * n_total - 2.0) * thermo.temperature / (2 * volume);
  // Every particle is free: the kinetic part of a cell is n T (0 with a single sample).
  double cells = 0.0;
  for (std::size_t b = 0; b < w.table.rows; ++b) {
    if (values(w, "valid")[b] == 0.0) continue;
    const double t = values(w, "temperature")[b];
    const double kinetic = std::isnan(t) ? 0.0 : values(w, "number_density")[b] * t;
    cells += (values(w, "pressure")[b] - kinetic) * w.grid.cell_volume() / volume;
  }
  std::printf("bonded virial pressure: cells %.15g, engine %.15g\n", cells, engine);
  EXPECT_NEAR(cells, engine, 1e-10 * std::abs(engine));
  EXPECT_GT(std::abs(engine), 1e-3);
}

TEST(FieldAverager, WindowsAreAlignedToTheStepCountAndOnlyCompleteOnesAreWritten) {
  auto run = field_run(lattice_system<2>(10, 1.1), settings(2.2, 2, 3));
  run.sim->setup();  // step 0: a window ending at 0 never completes with 3 snapshots
  EXPECT_EQ(run.averager->windows_written(), 0);
  run.sim->run(13);  // windows end at 6 and 12; 13 is not sampled
  run.sim->finish();
  EXPECT_EQ(run.averager->windows_written(), 2);
  EXPECT_EQ(run.averager->last_window()->step, 12);
  EXPECT_EQ(run.averager->last_window()->samples, 3);
}

TEST(FieldAverager, CellsBelowTheThresholdAreInvalidAndNan) {
  System<2> s = lattice_system<2>(10, 1.1);
  // Empty the left half: remove particles with x < 5.5.
  std::vector<char> remove(s.particles.n_local());
  for (std::size_t i = 0; i < remove.size(); ++i) remove[i] = s.particles.x[0][i] < 5.5;
  s.particles.remove_flagged(remove);
  FieldAveragerSettings set = settings(2.2);
  set.min_samples = 3;
  auto run = field_run(std::move(s), set);
  run.sim->setup();
  // Columns of points remain at x = 6.05 ... 10.45: cells along x hold 0, 0, 2, 4, 4 samples.
  const auto& w = *run.averager->last_window();
  const double expected[5] = {0, 0, 2, 4, 4};
  for (std::size_t b = 0; b < w.table.rows; ++b) {
    const std::size_t column = b % 5;
    EXPECT_EQ(values(w, "samples")[b], expected[column]);
    EXPECT_EQ(values(w, "valid")[b], column >= 3 ? 1.0 : 0.0);
    EXPECT_EQ(std::isnan(values(w, "number_density")[b]), column < 3);
    EXPECT_EQ(std::isnan(values(w, "pressure_xy")[b]), column < 3);
  }
}

TEST(FieldAverager, SelectedFieldsAreWrittenInTheContractOrder) {
  FieldAveragerSettings set = settings(2.2, 1, 1, 3);
  set.fields = FieldSelection{false, true, false, true, false, true, false};
  auto run = field_run(lattice_system<3>(6, 1.1), set);
  run.sim->setup();
  std::vector<std::string> names;
  for (const auto& c : run.averager->last_window()->table.columns) names.push_back(c.name);
  EXPECT_EQ(names, (std::vector<std::string>{"samples", "valid", "mass_density", "velocity_x",
                                             "velocity_y", "velocity_z", "pressure", "pressure_xx",
                                             "pressure_yy", "pressure_zz", "pressure_xy",
                                             "pressure_xz", "pressure_yz"}));
}

}  // namespace
}  // namespace macromd
