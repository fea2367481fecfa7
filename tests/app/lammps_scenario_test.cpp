// The LAMMPS cross-check driven through a scenario: LAMMPS builds a two-species 2D liquid and
// writes it as a data file, a macromd scenario imports that file, and both programs run 100
// steps with identical pair coefficients; potential energy and pressure must agree at every
// thermo step to 1e-9 relative.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "macromd/io/lammps_data.hpp"

namespace {

namespace fs = std::filesystem;

// step -> (pe, pressure) from a LAMMPS log with `thermo_style custom step pe press`.
std::map<long, std::pair<double, double>> lammps_thermo(const fs::path& log) {
  std::map<long, std::pair<double, double>> out;
  std::ifstream in(log);
  std::string line;
  bool table = false;
  while (std::getline(in, line)) {
    if (line.rfind("   Step", 0) == 0 || line.rfind("Step", 0) == 0) {
      table = true;
      continue;
    }
    if (table && line.rfind("Loop time", 0) == 0) break;
    if (!table) continue;
    std::istringstream row(line);
    long step;
    double pe, press;
    if (row >> step >> pe >> press) out[step] = {pe, press};
  }
  return out;
}

// step -> (pe, pressure) from macromd's thermo.csv.
std::map<long, std::pair<double, double>> macromd_thermo(const fs::path& csv) {
  std::map<long, std::pair<double, double>> out;
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
    // step,time,n_particles,temperature,kinetic_energy,potential_energy,total_energy,pressure
    out[std::stol(cells[0])] = {std::stod(cells[5]), std::stod(cells[7])};
  }
  return out;
}

TEST(LammpsScenario, ImportedDataFileRunMatchesLammpsEveryThermoStep) {
  const fs::path dir = fs::temp_directory_path() / "macromd_lammps_scenario";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "in.lammps") << R"(units lj
dimension 2
boundary p p p
atom_style atomic
lattice hex 0.75
region box block 0 22 0 13 -0.5 0.5
create_box 2 box
create_atoms 1 box
set type 1 type/fraction 2 0.3 12345
mass 1 1.0
mass 2 2.0
velocity all create 1.2 87287 loop geom
write_data start.data
pair_style lj/cut 3.0
pair_coeff 1 1 1.0 1.0 2.5
pair_coeff 2 2 0.5 1.1 2.75
pair_coeff 1 2 0.7 1.05 2.6
pair_modify shift yes
neighbor 0.3 bin
neigh_modify delay 0 every 1 check yes
fix 1 all nve
fix 2 all enforce2d
timestep 0.005
thermo 10
thermo_style custom step pe press
thermo_modify format float %.17g
run 100
)";
  const int lammps = std::system(
      ("cd " + dir.string() + " && lmp -in in.lammps -log log.lammps -screen none").c_str());
  ASSERT_EQ(lammps, 0) << "lmp failed or is missing: install the Debian package lammps";

  const macromd::LammpsData data = macromd::read_lammps_data((dir / "start.data").string());
  ASSERT_GT(data.atoms.size(), 500u);
  std::ofstream scenario(dir / "imported.toml");
  scenario.precision(17);  // the box must be the same to the last bit
  scenario << "[simulation]\nname = \"imported\"\ndimension = 2\n"
           << "timestep = 0.005\nskin = 0.3\n\n"
           << "[[stage]]\nsteps = 100\n\n[box]\n"
           << "lo = [" << data.lo[0] << ", " << data.lo[1] << "]\n"
           << "hi = [" << data.hi[0] << ", " << data.hi[1] << "]\n"
           << R"(boundary = "periodic"

[[species]]
name = "a"
mass = 1.0

[[species]]
name = "b"
mass = 2.0

[[pair]]
species = ["a", "a"]
epsilon = 1.0
sigma = 1.0
cutoff = 2.5

[[pair]]
species = ["b", "b"]
epsilon = 0.5
sigma = 1.1
cutoff = 2.75

[[pair]]
species = ["a", "b"]
epsilon = 0.7
sigma = 1.05
cutoff = 2.6

[[body]]
name = "liquid"
import = { format = "lammps-data", file = "start.data", species_map = { "1" = "a", "2" = "b" } }

[output]
thermo = 10
)";
  scenario.close();
  const std::string run = std::string("OMP_NUM_THREADS=1 ") + MACROMD_BINARY + " run --quiet " +
                          (dir / "imported.toml").string() + " --out " + (dir / "run").string();
  ASSERT_EQ(std::system(run.c_str()), 0);

  const auto reference = lammps_thermo(dir / "log.lammps");
  const auto ours = macromd_thermo(dir / "run" / "thermo.csv");
  ASSERT_EQ(reference.size(), 11u);
  ASSERT_EQ(ours.size(), 11u);
  // Pressure crosses zero in a liquid near this state: its error scale is the kinetic part.
  double pressure_scale = 0.0;
  for (const auto& [step, v] : reference)
    pressure_scale = std::max(pressure_scale, std::abs(v.second));
  pressure_scale = std::max(pressure_scale, 1.0);
  for (const auto& [step, v] : reference) {
    ASSERT_TRUE(ours.count(step)) << "step " << step;
    const auto [pe, press] = ours.at(step);
    EXPECT_LE(std::abs(pe - v.first), 1e-9 * std::abs(v.first)) << "pe at step " << step;
    EXPECT_LE(std::abs(press - v.second), 1e-9 * pressure_scale) << "pressure at step " << step;
  }
  fs::remove_all(dir);
}

}  // namespace
