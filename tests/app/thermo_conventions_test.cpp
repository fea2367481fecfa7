// thermo.csv's per-term and per-body columns and its conventions ([output] thermo_norm,
// thermo_com), through the binary:
//   - LAMMPS (`lmp`) builds a wall-bounded two-species fluid with a tool above it and writes it as
//     one data file; a scenario takes its box from the file (`[box] from`) and makes three bodies
//     of it by type (`import.types`); with thermo_com = "kept" both programs' temperature,
//     pressure, energies and the per-group kinetic energy (`compute ke`) agree at every one of
//     100 steps, and so do a body's temperature (`compute temp` of the group; with "removed",
//     `compute temp/com`), centre of mass (`xcm()`) and its velocity (`vcm()`);
//   - on a bonded sheet falling onto a Lennard-Jones wall under gravity, pair + bond + wall +
//     gravity energy is the potential energy at every row, and "extensive" is "per-particle"
//     times N.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

using Columns = std::map<std::string, std::vector<double>>;

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::stringstream s(line);
  for (std::string cell; std::getline(s, cell, sep);) out.push_back(cell);
  return out;
}

Columns read_csv(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  const auto header = split(line, ',');
  Columns out;
  while (std::getline(in, line)) {
    const auto cells = split(line, ',');
    for (std::size_t k = 0; k < header.size() && k < cells.size(); ++k)
      out[header[k]].push_back(std::stod(cells[k]));
  }
  return out;
}

// The thermo table of a LAMMPS log with its column names from the "Step ..." header.
Columns read_lammps_thermo(const fs::path& log) {
  std::ifstream in(log);
  std::string line;
  std::vector<std::string> header;
  Columns out;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::vector<std::string> words;
    for (std::string w; row >> w;) words.push_back(w);
    if (words.empty()) continue;
    if (header.empty()) {
      if (words[0] == "Step") header = words;
      continue;
    }
    if (words[0] == "Loop") break;
    if (words.size() != header.size()) continue;
    for (std::size_t k = 0; k < words.size(); ++k) out[header[k]].push_back(std::stod(words[k]));
  }
  return out;
}

int run_macromd(const fs::path& scenario, const fs::path& out, const std::string& extra = "") {
  const std::string command = fmt::format("OMP_NUM_THREADS=1 {} run --quiet --force {} --out {} {}",
                                          MACROMD_BINARY, scenario.string(), out.string(), extra);
  return std::system(command.c_str());
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

constexpr const char* kLammpsInput = R"(units lj
dimension 2
boundary p f p
atom_style atomic
lattice sq 0.6
region box block 0 20.6 0 16 -0.5 0.5 units box
create_box 3 box
region fluid block 0 20.6 1 11 -0.5 0.5 units box
create_atoms 1 region fluid
set type 1 type/fraction 2 0.3 4321
region toolbox block 7 13 12.5 14.5 -0.5 0.5 units box
create_atoms 3 region toolbox
mass 1 1.0
mass 2 2.0
mass 3 5.0
group heavy type 2
group tool type 3
group mobile subtract all tool
velocity mobile create 1.0 8765 loop geom
velocity tool set 0 -0.3 0 units box
write_data start.data
pair_style lj/cut 2.75
pair_coeff 1 1 1.0 1.0 2.5
pair_coeff 2 2 0.5 1.1 2.75
pair_coeff 1 2 0.7 1.05 2.6
pair_coeff 3 3 2.0 1.0 2.5
pair_coeff 1 3 1.5 1.0 2.5
pair_coeff 2 3 1.2 1.05 2.6
pair_modify shift yes
neighbor 0.3 bin
neigh_modify delay 0 every 1 check yes
fix 1 mobile nve
fix 2 tool move linear 0 -0.3 0 units box
fix 3 all wall/reflect ylo EDGE yhi EDGE
fix 4 all enforce2d
compute keh heavy ke
compute ket tool ke
compute th heavy temp
compute thc heavy temp/com
variable hcx equal xcm(heavy,x)
variable hcy equal xcm(heavy,y)
variable hvx equal vcm(heavy,x)
variable hvy equal vcm(heavy,y)
variable tcy equal xcm(tool,y)
variable tvy equal vcm(tool,y)
timestep 0.005
thermo 1
thermo_style custom step temp press pe ke c_keh c_ket c_th c_thc v_hcx v_hcy v_hvx v_hvy v_tcy v_tvy
thermo_modify format float %.17g
run 100
)";

constexpr const char* kScenario = R"([simulation]
name = "kept"
dimension = 2
timestep = 0.005
skin = 0.3

[[stage]]
steps = 100

[box]
from = "light"
boundary = ["periodic", "reflecting"]

[[species]]
name = "light"
mass = 1.0

[[species]]
name = "heavy"
mass = 2.0

[[species]]
name = "steel"
mass = 5.0

[[pair]]
species = ["light", "light"]
epsilon = 1.0
sigma = 1.0
cutoff = 2.5

[[pair]]
species = ["heavy", "heavy"]
epsilon = 0.5
sigma = 1.1
cutoff = 2.75

[[pair]]
species = ["light", "heavy"]
epsilon = 0.7
sigma = 1.05
cutoff = 2.6

[[pair]]
species = ["steel", "steel"]
epsilon = 2.0
sigma = 1.0
cutoff = 2.5

[[pair]]
species = ["light", "steel"]
epsilon = 1.5
sigma = 1.0
cutoff = 2.5

[[pair]]
species = ["heavy", "steel"]
epsilon = 1.2
sigma = 1.05
cutoff = 2.6

[[body]]
name = "light"
import = { format = "lammps-data", file = "start.data", types = [1], species_map = { "1" = "light" } }

[[body]]
name = "heavy"
import = { format = "lammps-data", file = "start.data", types = [2], species_map = { "2" = "heavy" } }

[[body]]
name = "tool"
role = "tool"
velocity = [0, -0.3]
import = { format = "lammps-data", file = "start.data", types = [3], species_map = { "3" = "steel" } }

[output]
thermo = 1
thermo_com = "kept"
thermo_bodies = ["heavy", "tool"]
)";

double relative(double a, double b, double floor) {
  return std::abs(a - b) / std::max({std::abs(a), std::abs(b), floor});
}

TEST(ThermoConventions, KeptMatchesLammpsTemperaturePressureAndGroupKineticEnergy) {
  const fs::path dir = fresh_dir("macromd_thermo_kept");
  std::ofstream(dir / "in.lammps") << kLammpsInput;
  ASSERT_EQ(std::system(("cd " + dir.string() +
                         " && lmp -in in.lammps -log log.lammps -screen none > lmp.out 2>&1")
                            .c_str()),
            0)
      << "lmp failed or is missing (install the Debian package lammps); see " << dir;
  std::ofstream(dir / "kept.toml") << kScenario;
  ASSERT_EQ(run_macromd(dir / "kept.toml", dir / "run"), 0);

  const Columns lmp = read_lammps_thermo(dir / "log.lammps");
  const Columns ours = read_csv(dir / "run" / "thermo.csv");
  ASSERT_EQ(lmp.at("Step").size(), 101u);
  ASSERT_EQ(ours.at("step").size(), 101u);
  // Pressure passes near zero in a liquid: its error scale is its largest size over the run.
  double pressure_scale = 0.0;
  for (double p : lmp.at("Press")) pressure_scale = std::max(pressure_scale, std::abs(p));
  const std::vector<std::pair<std::string, std::string>> pairs = {
      {"temperature", "Temp"},
      {"pressure", "Press"},
      {"potential_energy", "PotEng"},
      {"kinetic_energy", "KinEng"},
      {"body.heavy.kinetic_energy", "c_keh"},
      {"body.tool.kinetic_energy", "c_ket"}};
  for (const auto& [ours_name, lmp_name] : pairs) {
    double worst = 0.0;
    for (std::size_t k = 0; k <= 100; ++k) {
      ASSERT_EQ(ours.at("step")[k], lmp.at("Step")[k]);
      const double floor = ours_name == "pressure" ? pressure_scale : 0.0;
      worst = std::max(worst, relative(ours.at(ours_name)[k], lmp.at(lmp_name)[k], floor));
    }
    RecordProperty(ours_name + "_worst_relative", fmt::format("{:.3g}", worst));
    std::cout << fmt::format("{} vs LAMMPS {}: largest relative difference {:.3g}\n", ours_name,
                             lmp_name, worst);
    EXPECT_LE(worst, 1e-12) << ours_name << " vs LAMMPS " << lmp_name;
  }
  // The manifest and the resolved scenario say which convention the columns follow.
  std::ifstream manifest(dir / "run" / "manifest.json");
  const std::string text((std::istreambuf_iterator<char>(manifest)), {});
  EXPECT_NE(text.find("\"com\": \"kept\""), std::string::npos) << text;
  std::ifstream resolved(dir / "run" / "scenario.resolved.toml");
  const std::string toml((std::istreambuf_iterator<char>(resolved)), {});
  EXPECT_NE(toml.find("thermo_com = \"kept\""), std::string::npos) << toml;
  EXPECT_NE(toml.find("thermo_norm = \"per-particle\""), std::string::npos) << toml;

  // The other per-body columns: the heavy body's temperature against `compute temp` of its
  // group ("kept") and `compute temp/com` ("removed", a second run of the same scenario), its
  // centre of mass and velocity against xcm() and vcm(). The box is periodic along x, where
  // LAMMPS's xcm() unwraps and com_x (stored, wrapped positions) does not: com_x is compared
  // at step 0 only, before any atom has crossed; y is bounded by the walls.
  ASSERT_EQ(
      run_macromd(dir / "kept.toml", dir / "removed", "--set 'output.thermo_com=\"removed\"'"), 0);
  const Columns removed = read_csv(dir / "removed" / "thermo.csv");
  ASSERT_EQ(removed.at("step").size(), 101u);
  const std::vector<std::pair<std::pair<const Columns*, std::string>, std::string>> bodies = {
      {{&ours, "body.heavy.temperature"}, "c_th"},
      {{&removed, "body.heavy.temperature"}, "c_thc"},
      {{&ours, "body.heavy.com_y"}, "v_hcy"},
      {{&ours, "body.heavy.vcom_x"}, "v_hvx"},
      {{&ours, "body.heavy.vcom_y"}, "v_hvy"},
      {{&ours, "body.tool.com_y"}, "v_tcy"},
      {{&ours, "body.tool.vcom_y"}, "v_tvy"},
      {{&removed, "body.heavy.kinetic_energy"}, "c_keh"}};
  for (const auto& [column, lmp_name] : bodies) {
    const auto& [table, name] = column;
    // Velocities of the centre of mass can pass near zero: their scale is their largest size.
    double scale = 0.0;
    for (double v : lmp.at(lmp_name)) scale = std::max(scale, std::abs(v));
    double worst = 0.0;
    for (std::size_t k = 0; k <= 100; ++k)
      worst = std::max(worst, relative(table->at(name)[k], lmp.at(lmp_name)[k], scale));
    std::cout << fmt::format("{} ({}) vs LAMMPS {}: largest relative difference {:.3g}\n", name,
                             table == &ours ? "kept" : "removed", lmp_name, worst);
    EXPECT_LE(worst, 1e-12) << name << " vs LAMMPS " << lmp_name;
  }
  EXPECT_LE(relative(ours.at("body.heavy.com_x")[0], lmp.at("v_hcx")[0], 0.0), 1e-12);
  // "removed" changes the temperatures, not the dynamics or the energies.
  EXPECT_EQ(removed.at("potential_energy"), ours.at("potential_energy"));
  EXPECT_NE(removed.at("body.heavy.temperature")[50], ours.at("body.heavy.temperature")[50]);
  fs::remove_all(dir);
}

constexpr const char* kSheet = R"([simulation]
name = "terms"
dimension = 2
timestep = 0.002

[[stage]]
steps = 200

[box]
lo = [0, 0]
hi = [24, 20]
boundary = ["periodic", "reflecting"]

[[species]]
name = "sheet"

[[species]]
name = "gas"
mass = 0.5

[[body]]
name = "sheet"
species = "sheet"
shape = { type = "rectangle", lo = [4, 3], hi = [20, 6] }
lattice = { type = "hex", spacing = 1.12 }
bonds = { factor = 1.2, stiffness = 60 }

[[body]]
name = "gas"
species = "gas"
shape = { type = "rectangle", lo = [1, 10], hi = [23, 18] }
lattice = { type = "square", spacing = 1.6 }
temperature = 0.5

[[gravity]]
g = [0, -1.0]

[[wall]]
name = "floor"
axis = "y"
position = 1.5
side = "lo"
kind = "lj93"
epsilon = 1.0

[output]
thermo = 10
thermo_bodies = ["sheet"]
)";

TEST(ThermoConventions, TermEnergiesSumToPotentialEnergyAndExtensiveIsTimesN) {
  const fs::path dir = fresh_dir("macromd_thermo_terms");
  std::ofstream(dir / "terms.toml") << kSheet;
  ASSERT_EQ(run_macromd(dir / "terms.toml", dir / "per"), 0);
  ASSERT_EQ(
      run_macromd(dir / "terms.toml", dir / "ext", "--set 'output.thermo_norm=\"extensive\"'"), 0);
  const Columns per = read_csv(dir / "per" / "thermo.csv");
  const Columns ext = read_csv(dir / "ext" / "thermo.csv");
  const std::size_t rows = per.at("step").size();
  ASSERT_EQ(rows, 21u);
  double largest_term[4] = {0, 0, 0, 0};
  const char* terms[4] = {"pair_energy", "bond_energy", "wall_energy", "gravity_energy"};
  for (std::size_t k = 0; k < rows; ++k) {
    double sum = 0.0;
    for (int t = 0; t < 4; ++t) {
      sum += per.at(terms[t])[k];
      largest_term[t] = std::max(largest_term[t], std::abs(per.at(terms[t])[k]));
    }
    EXPECT_NEAR(sum, per.at("potential_energy")[k], 1e-12) << "row " << k;
    const double n = per.at("n_particles")[k];
    for (const char* name :
         {"kinetic_energy", "potential_energy", "total_energy", "pair_energy", "bond_energy",
          "wall_energy", "gravity_energy", "body.sheet.kinetic_energy"})
      EXPECT_NEAR(ext.at(name)[k], per.at(name)[k] * n,
                  1e-12 * std::max(1.0, std::abs(ext.at(name)[k])))
          << name << " row " << k;
    // The convention does not touch temperature and pressure.
    EXPECT_EQ(ext.at("temperature")[k], per.at("temperature")[k]);
    EXPECT_EQ(ext.at("pressure")[k], per.at("pressure")[k]);
  }
  // Every term has something to say in this run (the wall once the sheet or gas is near it).
  for (int t = 0; t < 4; ++t) EXPECT_GT(largest_term[t], 1e-6) << terms[t];
  fs::remove_all(dir);
}

}  // namespace
