// Analytic walls through the scenario path (parse -> build_model -> Simulation): a particle
// bouncing off each kind of wall keeps its energy, a moving Lennard-Jones wall's work closes the
// energy books with an error that falls as dt^2, a moving reflecting wall's work is exact, and
// a floor carries the weight of the gas resting on it.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "macromd/io/thermo_log.hpp"
#include "macromd/scenario/parse.hpp"
#include "macromd/setup/build_model.hpp"
#include "macromd/setup/step_operations.hpp"

namespace macromd {
namespace {

Scenario parse(const std::string& text) {
  return parse_scenario(text, "walls.toml", std::filesystem::temp_directory_path().string());
}

template <int D>
struct WallRun {
  std::unique_ptr<Simulation<D>> sim;
  const ThermoLog<D>* thermo = nullptr;
};

template <int D>
WallRun<D> start(const Scenario& s, std::int64_t thermo_every) {
  Model<D> model = build_model<D>(s);
  WallRun<D> run;
  // With the scenario's step operations: walls move and keep their books.
  run.sim = std::make_unique<Simulation<D>>(make_simulation(std::move(model), s));
  auto log = std::make_unique<ThermoLog<D>>(thermo_every, "", nullptr);
  run.thermo = log.get();
  run.sim->add_observer(std::move(log));
  run.sim->setup();
  return run;
}

// One particle dropped from y = 8 onto a floor at y = 1 under g = 1 (2D, or 3D with y up).
std::string bounce(int dimension, const std::string& kind, double dt) {
  const bool three = dimension == 3;
  return fmt::format(R"(
[simulation]
dimension = {0}
timestep = {2}
[[stage]]
steps = 1
[box]
hi = {3}
boundary = "reflecting"
[[species]]
name = "ball"
[[body]]
name = "ball"
species = "ball"
velocity = {4}
shape = {{ type = "{5}", lo = {6}, hi = {7} }}
lattice = {{ type = "{8}", spacing = 1.0, origin = {6} }}
[[gravity]]
g = {9}
[[wall]]
name = "floor"
axis = "y"
position = 1.0
side = "lo"
kind = "{1}"
{10}
)",
                     dimension, kind, dt, three ? "[20, 20, 20]" : "[20, 20]",
                     three ? "[0.3, 0, 0.2]" : "[0.3, 0]", three ? "box" : "rectangle",
                     three ? "[10, 8, 10]" : "[10, 8]", three ? "[10.5, 8.5, 10.5]" : "[10.5, 8.5]",
                     three ? "sc" : "square", three ? "[0, -1, 0]" : "[0, -1]",
                     // The spring's default (epsilon 1, cutoff 2.5) is too soft to stop a ball
                     // that falls 4.5 before it touches: with 4 it turns at y = 2.3.
                     kind == "harmonic" ? "epsilon = 4.0" : "");
}

// Largest |E(t) - E(0)| / E(0) over the fall, the bounce and the rise (t = 8 tau).
template <int D>
double bounce_drift(const std::string& kind, double dt) {
  WallRun<D> run = start<D>(parse(bounce(D, kind, dt)), 1);
  EXPECT_EQ(run.sim->system().particles.n_local(), 1u);
  double lowest = 1e9;
  const auto steps = static_cast<int>(std::lround(8.0 / dt));
  for (int k = 0; k < steps; ++k) {
    run.sim->run(1);
    lowest = std::min(lowest, run.sim->system().particles.x[1][0]);
  }
  const auto& rows = run.thermo->history();
  double drift = 0.0;
  for (const Thermo<D>& t : rows)
    drift = std::max(drift, std::abs(t.total_energy - rows.front().total_energy));
  EXPECT_LT(lowest, 2.5) << kind << ": the ball never reached the floor";
  EXPECT_GT(lowest, 1.0) << kind << ": the ball went through the floor";
  EXPECT_GT(run.sim->system().particles.x[1][0], 5.0) << kind << ": the ball did not bounce";
  std::printf("[ measured ] %s %dD bounce, dt %g: max |E - E0| / E0 = %.3g, lowest y = %.4f\n",
              kind.c_str(), D, dt, drift / rows.front().total_energy, lowest);
  return drift / rows.front().total_energy;
}

// Soft walls: the energy error is leap-frog's, small and falling as dt^2.
template <int D>
void expect_bounce_conserves_energy(const std::string& kind) {
  const double coarse = bounce_drift<D>(kind, 0.002), fine = bounce_drift<D>(kind, 0.001);
  EXPECT_LT(coarse, 2e-3) << kind;
  EXPECT_LT(fine, coarse / 3.0) << kind << ": error should fall as dt^2";
}

TEST(Walls, ParticleBouncingOffEachWallKindKeepsItsEnergy) {
  expect_bounce_conserves_energy<3>("lj93");
  expect_bounce_conserves_energy<2>("lj104");
  expect_bounce_conserves_energy<2>("lj126");
  expect_bounce_conserves_energy<3>("harmonic");
  // The mirror x -> 2X - x moves the particle up by at most 2 |v| dt within its step, so in
  // gravity a reflection may change the energy by up to 2 m g |v| dt (|v| < 3.8 here).
  EXPECT_LT(bounce_drift<2>("reflecting", 0.002), 2.0 * 3.8 * 0.002 / 8.0);
}

TEST(Walls, FixedReflectingWallKeepsEverySpeedExactly) {
  Scenario s = parse(bounce(2, "reflecting", 0.002));
  s.gravity.clear();
  s.bodies[0].velocity = {0.7, -3.0};
  WallRun<2> run = start<2>(s, 1);
  run.sim->run(2000);  // 6 down, 6 back up: one reflection
  const auto& p = run.sim->system().particles;
  EXPECT_DOUBLE_EQ(p.v[0][0], 0.7);
  EXPECT_DOUBLE_EQ(p.v[1][0], 3.0);
  EXPECT_NEAR(p.x[1][0], 1.0 + (3.0 * 4.0 - 7.0), 1e-9) << "mirrored about y = 1";
}

// A 2D slab on a fixed 10/4 floor under a 10/4 piston that moves down 3.5 sigma, into its top rows.
// (A floor of the box itself would not do: its mirror moves particles by O(dt) and spoils the
// O(dt^2) books.)
std::string piston(double dt) {
  return fmt::format(R"(
[simulation]
dimension = 2
seed = 3
timestep = {}
[[stage]]
steps = 1
[box]
hi = [30.24, 30]
boundary = ["periodic", "reflecting"]
[[species]]
name = "m"
[[body]]
name = "slab"
species = "m"
temperature = 0.05
shape = {{ type = "rectangle", lo = [0, 1], hi = [30.24, 12] }}
lattice = {{ type = "hex", spacing = 1.12 }}
[[wall]]
name = "floor"
axis = "y"
position = 0.0
side = "lo"
kind = "lj104"
[[wall]]
name = "piston"
axis = "y"
position = 15.0
side = "hi"
kind = "lj104"
epsilon = 0.5
velocity = -0.35
start = 0.5
stop = 10.5
)",
                     dt);
}

TEST(Walls, MovingLjWallWorkEqualsEnergyGainedAndConvergesWithTimestep) {
  std::vector<double> mismatch;
  for (const double dt : {0.005, 0.0025}) {
    const auto steps = static_cast<std::int64_t>(std::llround(12.0 / dt));
    WallRun<2> run = start<2>(parse(piston(dt)), steps / 24);
    run.sim->run(steps);
    const auto& rows = run.thermo->history();
    const Thermo<2>& first = rows.front();
    const Thermo<2>& last = rows.back();
    const double gained = (last.total_energy - first.total_energy) * static_cast<double>(last.n);
    const double work = last.walls.at(1).work;
    EXPECT_EQ(last.walls.at(0).work, 0.0) << "a fixed floor does no work";
    EXPECT_NE(last.walls.at(0).force, 0.0) << "the slab touches the floor";
    EXPECT_NEAR(last.walls.at(1).position, 15.0 - 0.35 * 10.0, 1e-9);
    EXPECT_GT(work, 20.0) << "the piston did hardly any work: the test would prove nothing";
    mismatch.push_back(std::abs(gained - work) / work);
    std::printf("[ measured ] piston dt = %g: work %.6g, energy gained %.6g, |dE - W| / W = %.3g\n",
                dt, work, gained, mismatch.back());
  }
  EXPECT_LT(mismatch[0], 1e-3);
  EXPECT_LT(mismatch[1], mismatch[0] / 3.0) << "error should fall as dt^2";
}

TEST(Walls, MovingReflectingWallBooksItsWorkExactly) {
  // A gas of particles that do not interact (epsilon 1e-300 within a short cutoff): between
  // reflections nothing acts, so the energy gained is exactly the reflections' kinetic energy.
  Scenario s = parse(R"(
[simulation]
dimension = 2
seed = 9
[[stage]]
steps = 1
[box]
hi = [20, 20]
boundary = ["periodic", "reflecting"]
[[species]]
name = "g"
[[pair]]
species = ["g", "g"]
epsilon = 1e-300
cutoff = 0.3
allow_short_cutoff = true
[[body]]
name = "gas"
species = "g"
temperature = 1.0
shape = { type = "rectangle", lo = [0, 0.5], hi = [20, 9] }
lattice = { type = "random", count = 60, min_distance = 1.0 }
[[wall]]
name = "piston"
axis = "y"
position = 10.0
side = "hi"
kind = "reflecting"
velocity = -0.3
stop = 15.0
)");
  WallRun<2> run = start<2>(s, 100);
  run.sim->run(4000);
  const auto& rows = run.thermo->history();
  const double gained =
      (rows.back().total_energy - rows.front().total_energy) * static_cast<double>(rows[0].n);
  const Wall& wall = rows.back().walls.at(0);
  EXPECT_GT(wall.work, 1.0);
  EXPECT_NEAR(gained, wall.work, 1e-10 * wall.work);
  EXPECT_NEAR(wall.position, 10.0 - 0.3 * 15.0, 1e-9);
}

TEST(Walls, FloorCarriesTheWeightOfTheGasOnIt) {
  // Momentum balance: averaged over time, the floor pushes up on the gas with its weight, so
  // the force the gas exerts on the floor is -N m g.
  Scenario s = parse(R"(
[simulation]
dimension = 2
seed = 4
[[stage]]
steps = 1
[box]
hi = [40, 60]
boundary = ["periodic", "reflecting"]
[[species]]
name = "g"
mass = 2.0
[[body]]
name = "gas"
species = "g"
temperature = 0.5
shape = { type = "rectangle", lo = [0, 2], hi = [40, 12] }
lattice = { type = "random", count = 150, min_distance = 1.0 }
[[gravity]]
g = [0, -0.5]
[[wall]]
name = "floor"
axis = "y"
position = 0.5
side = "lo"
kind = "lj104"
)");
  WallRun<2> run = start<2>(s, 5);
  run.sim->run(4000);  // settle
  double sum = 0.0;
  int rows = 0;
  const std::size_t from = run.thermo->history().size();
  run.sim->run(16000);
  const auto& history = run.thermo->history();
  for (std::size_t k = from; k < history.size(); ++k, ++rows) sum += history[k].walls.at(0).force;
  const double weight = 150 * 2.0 * 0.5;
  std::printf("[ measured ] floor force %.4f, weight of the gas %.4f\n", sum / rows, weight);
  EXPECT_NEAR(sum / rows, -weight, 0.03 * weight);
}

TEST(Walls, ThermoColumnsNameEachWallAlongItsAxis) {
  Wall w;
  w.name = "floor";
  w.axis = 1;
  const std::string h = ThermoLog<2>::csv_header({}, {w});
  EXPECT_NE(h.find(",bonds_broken,wall.floor.force_y,wall.floor.work,wall.floor.position"),
            std::string::npos)
      << h;
}

}  // namespace
}  // namespace macromd
