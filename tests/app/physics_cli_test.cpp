// Walls, explosions, a Langevin stage and bonds through the real binary: `macromd check`
// reports bonds, walls and explosions; `macromd run` writes the wall and bonds_broken columns
// to thermo.csv, and the explosion's energy shows in it.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/run_macromd.hpp"
#include "support/temp_dir.hpp"

namespace macromd {
namespace {

using testing::read_text;

using testing::Result;
using testing::run_macromd;

constexpr const char* kScenario = R"(
[simulation]
name = "walls"
dimension = 2
[[stage]]
name = "warm"
steps = 100
thermostat = { type = "langevin", temperature = 0.1, damping = 0.5 }
[[stage]]
name = "blast"
steps = 100
[box]
hi = [30, 30]
boundary = ["periodic", "reflecting"]
[[species]]
name = "a"
[[body]]
name = "sheet"
species = "a"
shape = { type = "rectangle", lo = [0, 2], hi = [30, 8] }
lattice = { type = "square", spacing = 1.0 }
bonds = { stiffness = 50.0 }
[[wall]]
name = "floor"
axis = "y"
position = 1.0
side = "lo"
kind = "lj104"
[[explosion]]
name = "bang"
time = 0.75
region = { type = "disc", center = [15, 5], radius = 2.5 }
energy = 30.0
[output]
thermo = 25
)";

TEST(PhysicsCli, CheckReportsBondsWallsAndExplosions) {
  const testing::TempDir dir("macromd_physics_cli");
  std::ofstream(dir.file("walls.toml")) << kScenario;
  const Result r = run_macromd("check " + dir.file("walls.toml"));
  ASSERT_EQ(r.status, 0) << r.output;
  // 30 x 6 square lattice bonded to its 4 neighbours, periodic along x: 30 x 6 + 30 x 5 bonds.
  EXPECT_NE(r.output.find("180 particles, 330 bonds"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("wall floor: lj104 plane y = 1 (side lo)"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("explosion bang: radial energy 30 at t = 0.75"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("Langevin T = 0.1 damping 0.5"), std::string::npos) << r.output;
}

TEST(PhysicsCli, RunWritesWallAndBondColumnsAndTheBlastShows) {
  const testing::TempDir dir("macromd_physics_cli");
  std::ofstream(dir.file("walls.toml")) << kScenario;
  const Result r =
      run_macromd("run --quiet " + dir.file("walls.toml") + " --out " + dir.file("run"));
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream csv(dir.path() / "run" / "thermo.csv");
  std::string header, line;
  std::getline(csv, header);
  EXPECT_NE(header.find(",bonds_broken,wall.floor.force_y,wall.floor.work,wall.floor.position"),
            std::string::npos)
      << header;
  std::vector<std::vector<double>> rows;
  while (std::getline(csv, line)) {
    std::vector<double> row;
    std::stringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  ASSERT_EQ(rows.size(), 9u);  // steps 0, 25, ..., 200
  // Column 5 is kinetic_energy per particle: the blast at step 150 adds 30 / 180 to it.
  const double before = rows[5][4], after = rows[6][4];
  EXPECT_EQ(rows[6][0], 150.0);
  EXPECT_GT(after - before, 0.5 * 30.0 / 180.0)
      << "kinetic energy per particle " << before << " -> " << after;
  std::ifstream resolved(dir.path() / "run" / "scenario.resolved.toml");
  std::stringstream text;
  text << resolved.rdbuf();
  EXPECT_NE(text.str().find("[[wall]]"), std::string::npos);
  EXPECT_NE(text.str().find("[[explosion]]"), std::string::npos);
}

// Walls (serial sums), a Langevin stage (counter-based noise) and a thermal blast (likewise):
// the same thermo.csv, byte for byte, on 1 and 2 threads.
TEST(PhysicsCli, WallsLangevinAndThermalBlastGiveTheSameRunOnOneAndTwoThreads) {
  const testing::TempDir dir("macromd_physics_cli");
  std::string scenario = kScenario;
  scenario +=
      "[[explosion]]\nname = \"heat\"\ntime = 0.6\nmode = \"thermal\"\nenergy = 20.0\n"
      "region = { type = \"rectangle\", lo = [0, 2], hi = [10, 8] }\n";
  std::ofstream(dir.file("walls.toml")) << scenario;
  for (const int threads : {1, 2}) {
    const Result r = run_macromd(fmt::format("run --quiet {} --out {}", dir.file("walls.toml"),
                                             dir.file("run" + std::to_string(threads))),
                                 threads);
    ASSERT_EQ(r.status, 0) << r.output;
  }
  const std::string one = read_text(dir.path() / "run1" / "thermo.csv");
  EXPECT_GT(one.size(), 1000u);
  EXPECT_EQ(one, read_text(dir.path() / "run2" / "thermo.csv"));
}

}  // namespace
}  // namespace macromd
