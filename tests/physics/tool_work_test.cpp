// Tools and fixed groups (group motion rules) and the books of a tool: a fixed group never
// moves, a kinematic group moves exactly as prescribed, and the work a tool does equals the
// energy the rest of the system gains. Also: the stage thermostat holds its temperature.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>

#include "macromd/io/thermo_log.hpp"
#include "macromd/scenario/parse.hpp"
#include "macromd/setup/build_model.hpp"
#include "macromd/setup/step_operations.hpp"

namespace macromd {
namespace {

// A 2D slab on a fixed base, and a tool above it moving down from t = 0.5 until t = 20.
const char* kPress = R"(
[simulation]
dimension = 2
seed = 11
timestep = 0.005
[[stage]]
steps = 4000
[box]
hi = [40.32, 30.0]
boundary = ["periodic", "reflecting"]
[[species]]
name = "soft"
[[species]]
name = "hard"
mass = 4.0
epsilon = 4.0
[[body]]
name = "base"
species = "hard"
role = "fixed"
shape = { type = "rectangle", lo = [0.0, 0.0], hi = [40.32, 3.0] }
lattice = { type = "hex", spacing = 1.12 }
[[body]]
name = "slab"
species = "soft"
temperature = 0.05
shape = { type = "rectangle", lo = [0.0, 3.88], hi = [40.32, 14.0] }
lattice = { type = "hex", spacing = 1.12 }
[[body]]
name = "tool"
species = "hard"
role = "tool"
velocity = [0.0, -0.4]
start = 0.5
stop = 20.0
shape = { type = "rectangle", lo = [15.0, 17.0], hi = [25.0, 20.0] }
lattice = { type = "hex", spacing = 1.12 }
)";

struct PressRun {
  std::vector<Thermo<2>> thermo;
  std::map<std::int64_t, Vec<2>> start, end;  // id -> position
  std::map<std::int64_t, int> group;
};

PressRun run_press(double dt, std::int64_t steps) {
  Scenario s =
      parse_scenario(kPress, "press.toml", std::filesystem::temp_directory_path().string());
  s.simulation.timestep = dt;
  Model<2> model = build_model<2>(s);
  PressRun out;
  const auto& p0 = model.system.particles;
  for (std::size_t i = 0; i < p0.n_local(); ++i) {
    out.start[p0.id[i]] = p0.position(i);
    out.group[p0.id[i]] = p0.group[i];
  }
  Simulation<2> sim = make_simulation(std::move(model), s);  // with the tools' books
  auto log = std::make_unique<ThermoLog<2>>(steps / 20, "", nullptr);
  const ThermoLog<2>* thermo = log.get();
  sim.add_observer(std::move(log));
  sim.setup();
  sim.run(steps);
  out.thermo = thermo->history();
  const auto& p = sim.system().particles;
  for (std::size_t i = 0; i < p.n_local(); ++i) out.end[p.id[i]] = p.position(i);
  return out;
}

TEST(Tools, FixedGroupNeverMovesAndToolMovesExactlyAsPrescribed) {
  const PressRun r = run_press(0.005, 3000);  // t = 15: the tool has moved 0.4 * 14.5 = 5.8
  std::size_t fixed = 0, tools = 0;
  for (const auto& [id, x0] : r.start) {
    const Vec<2>& x = r.end.at(id);
    if (r.group.at(id) == 0) {
      EXPECT_EQ(x, x0) << "fixed particle " << id << " moved";
      ++fixed;
    } else if (r.group.at(id) == 2) {
      EXPECT_EQ(x[0], x0[0]) << "tool particle " << id;
      EXPECT_NEAR(x[1], x0[1] - 0.4 * 14.5, 1e-11) << "tool particle " << id;
      ++tools;
    }
  }
  EXPECT_GT(fixed, 100u);
  EXPECT_GT(tools, 30u);
  const ToolAccount<2>& tool = r.thermo.back().tools.at(1);
  EXPECT_EQ(tool.name, "tool");
  EXPECT_NEAR(tool.travel, 5.8, 1e-9);
  // The tool starts 3 above the slab, which it feels from within the 2.5 cutoff: contact after
  // about half a length unit of travel, so penetration is most of the travel but not all.
  EXPECT_GT(tool.penetration, 3.0);
  EXPECT_LT(tool.penetration, tool.travel);
  EXPECT_GT(tool.force[1], 0.0) << "the slab pushes back on the tool, along +y";
}

// Energy gained by the system equals the tool's work, with an error that shrinks as dt^2.
TEST(Tools, WorkDoneByToolEqualsEnergyGainedAndConvergesWithTimestep) {
  std::vector<double> mismatch;
  for (const double dt : {0.005, 0.0025}) {
    const auto steps = static_cast<std::int64_t>(std::llround(16.0 / dt));
    const PressRun r = run_press(dt, steps);
    // From the first row with the tool moving (t >= 0.5), so that its own constant kinetic
    // energy is in both totals.
    const Thermo<2>* first = nullptr;
    for (const Thermo<2>& t : r.thermo)
      if (!first && t.time >= 0.5 + 1e-9) first = &t;
    ASSERT_NE(first, nullptr);
    const Thermo<2>& last = r.thermo.back();
    const double gained = (last.total_energy - first->total_energy) * static_cast<double>(last.n);
    const double work = last.tools.at(1).work - first->tools.at(1).work;
    EXPECT_GT(work, 50.0) << "the tool did hardly any work: the test would prove nothing";
    mismatch.push_back(std::abs(gained - work) / work);
  }
  EXPECT_LT(mismatch[0], 5e-4);
  EXPECT_LT(mismatch[1], mismatch[0] / 3.0) << "error should fall as dt^2";
}

TEST(Thermostat, VelocityRescalingHoldsTheStageTemperature) {
  Scenario s = parse_scenario(R"(
[simulation]
dimension = 2
seed = 5
[[stage]]
steps = 3000
thermostat = { temperature = 0.45, every = 5 }
[box]
hi = [40.0, 40.0]
[[species]]
name = "a"
[[body]]
name = "liquid"
species = "a"
temperature = 1.0
shape = { type = "rectangle", lo = [0.0, 0.0], hi = [40.0, 40.0] }
lattice = { type = "random", density = 0.7, min_distance = 0.9 }
)",
                              "thermostat.toml", std::filesystem::temp_directory_path().string());
  Model<2> model = build_model<2>(s);
  Simulation<2> sim = make_simulation(std::move(model), s);  // the stage's thermostat
  auto log = std::make_unique<ThermoLog<2>>(50, "", nullptr);
  const ThermoLog<2>* thermo = log.get();
  sim.add_observer(std::move(log));
  sim.setup();
  sim.run(3000);
  double mean = 0.0;
  int rows = 0;
  for (const Thermo<2>& t : thermo->history())
    if (t.step >= 1500) {
      mean += t.temperature;
      ++rows;
    }
  mean /= rows;
  EXPECT_NEAR(mean, 0.45, 0.45 * 0.03);
}

// thermostat.bodies: the rescaling acts on the listed bodies only. A projectile flying far from
// the thermostatted slab keeps its velocity exactly; the slab is rescaled to the target, with
// its own centre of mass (at rest) kept.
TEST(Thermostat, RescalingOnlyTheListedBodiesLeavesAProjectileAlone) {
  Scenario s = parse_scenario(R"(
[simulation]
dimension = 2
seed = 6
[[stage]]
steps = 200
thermostat = { temperature = 0.3, every = 5, bodies = ["slab"] }
[box]
hi = [100.0, 60.0]
boundary = "open"
[[species]]
name = "a"
[[body]]
name = "slab"
species = "a"
temperature = 0.6
shape = { type = "rectangle", lo = [0.0, 0.0], hi = [30.0, 20.0] }
lattice = { type = "hex", spacing = 1.12 }
[[body]]
name = "projectile"
species = "a"
velocity = [1.5, 0.25]
shape = { type = "disc", center = [60.0, 40.0], radius = 3.0 }
lattice = { type = "hex", spacing = 1.12 }
)",
                              "bodies.toml", std::filesystem::temp_directory_path().string());
  Model<2> model = build_model<2>(s);
  Simulation<2> sim = make_simulation(std::move(model), s);  // the stage's thermostat
  sim.setup();
  sim.run(200);
  const auto v = sim.whole_step_velocities();
  const auto& p = sim.system().particles;
  Vec<2> drift{};
  double slab_ke = 0.0;
  int slab = 0;
  for (std::size_t i = 0; i < p.n_local(); ++i) {
    if (p.group[i] == 1) {
      // A crystal disc in free flight: its particles vibrate, but the whole keeps its momentum.
      drift[0] += v[0][i];
      drift[1] += v[1][i];
    } else {
      slab_ke += 0.5 * (v[0][i] * v[0][i] + v[1][i] * v[1][i]);
      ++slab;
    }
  }
  const std::size_t disc = p.n_local() - static_cast<std::size_t>(slab);
  EXPECT_NEAR(drift[0] / static_cast<double>(disc), 1.5, 1e-12);
  EXPECT_NEAR(drift[1] / static_cast<double>(disc), 0.25, 1e-12);
  // Just after a rescaling (step 200 is one), the slab's thermal energy is the target's
  // (the rescaling acts on half-step velocities, the check on whole-step ones: a few %).
  EXPECT_NEAR(2.0 * slab_ke / (2.0 * slab - 2.0), 0.3, 0.3 * 0.1);
}

}  // namespace
}  // namespace macromd
