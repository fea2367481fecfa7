// `macromd from-lammps` against LAMMPS: LAMMPS builds a start (a fixed base, a two-species fluid
// and a tool, in one data file); a run script reads it with read_data and runs 100 steps with
// reflecting walls, gravity, drag and a `fix move` tool; the same script is translated and run by
// macromd. Temperature, pressure and the energies agree at every step to 1e-9, the final positions
// to 1e-7. And commands outside the subset are refused at their file:line:column.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "support/lammps_compare.hpp"
#include "support/read_text.hpp"

namespace {

namespace fs = std::filesystem;

using Columns = macromd::testing_lammps::Columns;

using macromd::testing::read_text;

using macromd::testing_lammps::read_csv;  // thermo.csv as columns

Columns read_lammps_thermo(const fs::path& log) {
  std::ifstream in(log);
  std::string line;
  std::vector<std::string> header;
  Columns out;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::vector<std::string> w;
    for (std::string x; row >> x;) w.push_back(x);
    if (w.empty()) continue;
    if (header.empty()) {
      if (w[0] == "Step") header = w;
      continue;
    }
    if (w[0] == "Loop") break;
    if (w.size() != header.size()) continue;
    for (std::size_t k = 0; k < w.size(); ++k) out[header[k]].push_back(std::stod(w[k]));
  }
  return out;
}

// Positions of a LAMMPS text dump's last frame (columns id x y z, or id type x y z ...).
std::vector<std::array<double, 2>> dump_positions(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  std::vector<std::array<double, 2>> out;
  std::vector<std::string> columns;
  while (std::getline(in, line)) {
    if (line.rfind("ITEM: ATOMS", 0) == 0) {
      out.clear();
      columns.clear();
      std::istringstream s(line.substr(11));
      for (std::string c; s >> c;) columns.push_back(c);
      continue;
    }
    if (columns.empty() || line.rfind("ITEM", 0) == 0) {
      if (line.rfind("ITEM", 0) == 0) columns.clear();
      continue;
    }
    std::istringstream s(line);
    std::map<std::string, double> v;
    for (const std::string& c : columns) s >> v[c];
    out.push_back({v["x"], v["y"]});
  }
  return out;
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

int shell(const std::string& command) { return std::system(command.c_str()); }

constexpr const char* kSetup = R"(units lj
dimension 2
boundary p f p
atom_style atomic
lattice hex 0.8
region box block 0 20 0 10 -0.5 0.5
create_box 4 box
region base block 0 20 0 1.1 -0.5 0.5
create_atoms 4 region base
region fluid block 0 20 1.4 5.5 -0.5 0.5
create_atoms 1 region fluid
set region fluid type/fraction 2 0.3 999
region tool block 8 12 6.5 7.6 -0.5 0.5
create_atoms 3 region tool
mass 1 1.0
mass 2 2.0
mass 3 5.0
mass 4 5.0
group fluid type 1 2
velocity fluid create 0.5 4321 loop geom
write_data setup.data
)";

// The script both programs run: everything in it is in from-lammps's subset.
constexpr const char* kRun = R"(# a tool pressing a wall-bounded mixture on a fixed base
variable steps index 100
units lj
dimension 2
boundary p f p
atom_style atomic
read_data setup.data
include pairs.in
neighbor 0.3 bin
neigh_modify delay 0 every 1 check yes
group fluid type 1 2
group tool type 3
group base type 4
velocity tool set 0 -0.5 0 units box
fix 1 fluid nve
fix 2 tool move linear 0 -0.5 0 units box
fix 3 base setforce 0 0 0
fix 4 all wall/reflect ylo EDGE yhi EDGE
fix 5 fluid gravity 0.5 vector 0 -1 0
fix_modify 5 energy yes
fix 6 fluid viscous 0.2
fix 7 all enforce2d
timestep 0.005
thermo 1
thermo_style custom step temp press pe ke
thermo_modify norm yes format float %.17g
run ${steps}
write_dump all custom final.dump id x y z modify sort id format float %.17g
)";

constexpr const char* kPairs = R"(pair_style lj/cut 3.0
pair_coeff 1 1 1.0 1.0 2.5
pair_coeff 2 2 0.5 1.1 2.75
pair_coeff 1 2 0.7 1.05 2.6
pair_coeff 3 3 2.0 1.0 2.5
pair_coeff 1 3 1.5 1.0 2.5
pair_coeff 2 3 1.2 1.05 2.6
pair_coeff 4 4 5.0 1.0 2.5
pair_coeff 1 4 2.0 1.0 2.5
pair_coeff 2 4 1.5 1.05 2.6
pair_coeff 3 4 1.0 1.0 2.5
pair_modify shift yes
)";

TEST(FromLammps, TranslatedToolOnBaseWithWallsGravityAndDragMatchesLammpsEveryStep) {
  const fs::path dir = fresh_dir("macromd_from_lammps");
  std::ofstream(dir / "setup.in") << kSetup;
  std::ofstream(dir / "run.in") << kRun;
  std::ofstream(dir / "pairs.in") << kPairs;
  ASSERT_EQ(shell(fmt::format("cd {} && lmp -in setup.in -log setup.log -screen none > /dev/null "
                              "2>&1 && lmp -in run.in -log run.log -screen none > lmp.out 2>&1",
                              dir.string())),
            0)
      << "lmp failed or is missing (install the Debian package lammps); see " << dir;
  ASSERT_EQ(shell(fmt::format("{} from-lammps {} --out {} 2> {}", MACROMD_BINARY,
                              (dir / "run.in").string(), (dir / "run.toml").string(),
                              (dir / "translate.err").string())),
            0)
      << read_text(dir / "translate.err");
  ASSERT_EQ(shell(fmt::format("OMP_NUM_THREADS=1 {} run --quiet {} --out {}", MACROMD_BINARY,
                              (dir / "run.toml").string(), (dir / "out").string())),
            0)
      << read_text(dir / "run.toml");

  const Columns lmp = read_lammps_thermo(dir / "run.log");
  const Columns ours = read_csv(dir / "out" / "thermo.csv");
  ASSERT_EQ(lmp.at("Step").size(), 101u);
  ASSERT_EQ(ours.at("step").size(), 101u);
  double pressure_scale = 0.0;
  for (double p : lmp.at("Press")) pressure_scale = std::max(pressure_scale, std::abs(p));
  const std::vector<std::pair<std::string, std::string>> pairs = {{"temperature", "Temp"},
                                                                  {"pressure", "Press"},
                                                                  {"potential_energy", "PotEng"},
                                                                  {"kinetic_energy", "KinEng"}};
  for (const auto& [name, lmp_name] : pairs) {
    double worst = 0.0;
    for (std::size_t k = 0; k <= 100; ++k) {
      const double a = ours.at(name)[k], b = lmp.at(lmp_name)[k];
      const double floor = name == "pressure" ? pressure_scale : 0.0;
      worst = std::max(worst, std::abs(a - b) / std::max({std::abs(a), std::abs(b), floor}));
    }
    std::cout << fmt::format("{} vs LAMMPS {}: largest relative difference {:.3g}\n", name,
                             lmp_name, worst);
    EXPECT_LE(worst, 1e-9) << name;
  }
  // Final positions: macromd numbers particles by body, so each LAMMPS atom is matched to the
  // nearest macromd particle.
  const auto theirs = dump_positions(dir / "final.dump");
  const auto mine = dump_positions(dir / "out" / "final.dump");
  ASSERT_EQ(theirs.size(), mine.size());
  ASSERT_GT(theirs.size(), 200u);  // 253 atoms: 60 base, 180 fluid, 13 tool
  double worst = 0.0;
  for (const auto& r : theirs) {
    double nearest = 1e300;
    for (const auto& q : mine) nearest = std::min(nearest, std::hypot(r[0] - q[0], r[1] - q[1]));
    worst = std::max(worst, nearest);
  }
  std::cout << fmt::format("final positions: largest distance {:.3g}\n", worst);
  EXPECT_LE(worst, 1e-7);
  fs::remove_all(dir);
}

// Each bad input: the script, then what the error must contain.
struct BadInput {
  std::string script;
  std::string expected;
};

TEST(FromLammps, FixEnergyThatLammpsLeavesOutIsWarnedAboutAtTheFix) {
  // kRun without its `fix_modify 5 energy yes`: LAMMPS's pe would then leave gravity out.
  const fs::path dir = fresh_dir("macromd_from_lammps_fix_modify");
  std::string run = kRun;
  const std::string modify = "fix_modify 5 energy yes\n";
  run.erase(run.find(modify), modify.size());
  std::ofstream(dir / "run.in") << run;
  std::ofstream(dir / "pairs.in") << kPairs;
  std::ofstream(dir / "setup.in") << kSetup;
  ASSERT_EQ(shell(fmt::format("cd {} && lmp -in setup.in -log setup.log -screen none > /dev/null "
                              "2>&1",
                              dir.string())),
            0);
  ASSERT_EQ(shell(fmt::format("cd {} && {} from-lammps run.in --out run.toml 2> err.txt",
                              dir.string(), MACROMD_BINARY)),
            0)
      << read_text(dir / "err.txt");
  const std::string err = read_text(dir / "err.txt");
  EXPECT_NE(err.find("run.in:19: warning: fix 5 (gravity): without 'fix_modify 5 energy yes' "
                     "LAMMPS leaves its energy from pe"),
            std::string::npos)
      << err;
  fs::remove_all(dir);
}

TEST(FromLammps, CommandsOutsideTheSubsetAreRefusedAtTheirLine) {
  const fs::path dir = fresh_dir("macromd_from_lammps_bad");
  std::ofstream(dir / "setup.in") << kSetup;
  ASSERT_EQ(shell(fmt::format("cd {} && lmp -in setup.in -log setup.log -screen none > /dev/null "
                              "2>&1",
                              dir.string())),
            0);
  const std::string head = "units lj\ndimension 2\nboundary p f p\nread_data setup.data\n";
  const std::vector<BadInput> cases = {
      {head + "compute t all temp\n",
       "bad.in:5:1: LAMMPS command 'compute' is not translated by macromd from-lammps"},
      {head + "fix 1 all npt temp 1.0 1.0 1.0 iso 1.0 1.0 1.0\n",
       "bad.in:5:11: fix npt is not translated by macromd from-lammps"},
      {head + "pair_style lj/cut/coul/long 2.5\n",
       "bad.in:5:12: pair_style lj/cut/coul/long is not translated"},
      {head + "pair_style hybrid/overlay lj/cut 2.5 morse 2.5\n",
       "bad.in:5:12: pair_style hybrid/overlay is not translated"},
      {head + "set group all type/fraction 2 0.5 12345\n",
       "bad.in:5:15: set type/fraction is not translated"},
      {head + "region ball sphere 0 0 0 3 units box\n",
       "bad.in:5:13: region style sphere is not translated"},
      {head + "create_bonds many all all 1 0.9 1.2\n",
       "bad.in:5:1: LAMMPS command 'create_bonds' is not translated"},
      {head + "special_bonds lj 0 0 0\n", "bad.in:5:15: only 'special_bonds lj 0 1 1'"},
      {head + "bond_style fene\n", "bad.in:5:12: bond_style fene is not translated"},
      {"units lj\nlattice hex 0.8\nregion box block 0 5 0 5 -0.5 0.5\ncreate_box 1 box\n"
       "create_atoms 1 box basis 1 1\n",
       "bad.in:5:20: create_atoms keywords are not translated"},
      {"units lj\nregion box block 0 5 0 5 -0.5 0.5\n",
       "bad.in:2:12: a region in lattice units (LAMMPS's default) needs a lattice command first"},
      {head + "velocity all create 1.0 87287\n", "bad.in:5:14: velocity create is not translated"},
      {head + "fix_modify 9 energy yes\n", "bad.in:5:12: no fix '9' before this fix_modify"},
      // set takes LAMMPS's '*' ranges; group's ':' is refused there, as LAMMPS does.
      {head + "set atom 1:30 type 2\n", "bad.in:5:10: expected N, *, *N, N* or M*N, got '1:30'"},
      {head + "mass 5 1.0\n", "bad.in:5:6: type 5 is outside 1..4"},
      {head + "fix 1 all nve\nfix_modify 1 temp t2\n",
       "bad.in:6:14: fix_modify temp is not translated"},
      {head + "dump d all atom 10 x.dump\ndump_modify d every 5\n",
       "bad.in:6:15: dump_modify every is not translated"},
      {"units real\n", "bad.in:1:7: units real is not translated"},
      {head + "run ${n}\n", "bad.in:5:5: variable 'n' is not defined"},
      {head + "pair_style lj/cut 2.5\npair_coeff * * 1.0 1.0\nrun 10\n",
       "bad.in:5:1: the input has no 'pair_modify shift yes'"},
      // Found once the whole input is read: at the line that declared the types or the style.
      {head + "pair_style lj/cut 2.5\npair_coeff 1 1 1.0 1.0\npair_modify shift yes\nrun 10\n",
       "bad.in:5:1: atom type 2 has no pair_coeff 2 2"},
      {"units lj\ndimension 2\nlattice sq 0.8\nregion box block 0 3 0 3 -0.5 0.5\n"
       "create_box 1 box\ncreate_atoms 1 box\npair_style lj/cut 2.5\npair_coeff * * 1 1\n"
       "pair_modify shift yes\nrun 1\n",
       "bad.in:5:1: atom type 1 has no mass"},
      {"units lj\ndimension 2\nlattice sq 0.8\nregion box block 0 3 0 3 -0.5 0.5\n"
       "create_box 2 box\ncreate_atoms 1 box\nmass * 1.0\npair_style lj/cut 2.5\n"
       "pair_coeff 1 1 1 1\npair_coeff 2 2 1 1\npair_modify shift yes\nrun 1\n",
       "bad.in:8:1: types 1 and 2 have no pair_coeff (LAMMPS would mix them"},
  };
  for (const auto& [script, expected] : cases) {
    std::ofstream(dir / "bad.in") << script;
    const int status = shell(fmt::format("cd {} && {} from-lammps bad.in > out.toml 2> err.txt",
                                         dir.string(), MACROMD_BINARY));
    const std::string err = read_text(dir / "err.txt");
    EXPECT_EQ(WEXITSTATUS(status), 2) << script;
    EXPECT_NE(err.find(expected), std::string::npos)
        << "expected: " << expected << "\n     got: " << err;
  }
  fs::remove_all(dir);
}

}  // namespace
