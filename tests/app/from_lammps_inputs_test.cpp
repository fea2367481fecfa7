// `macromd from-lammps` on inputs that build their atoms with lattice/region/create_box/
// create_atoms (or read a bonded data file), each run by `lmp` and, translated, by macromd:
//   - a three-species mixture between two LJ 9-3 walls with a hybrid pair style (lj/cut,
//     mie/cut, morse), types set by region and by id, velocities set in lattice units, variables
//     and an included file, thermo_modify norm no;
//   - a tool moved by fix move in lattice units (LAMMPS's default) pressing a fluid on a base
//     held by setforce, between reflecting walls, with gravity and drag;
//   - a bonded sheet (atom_style bond, bond_style harmonic, special_bonds lj 0 1 1) with gravity
//     and drag and its top row pinned.
// Temperature, pressure, potential and kinetic energy agree at every step to 1e-9 (relative;
// pressure against its largest value), final positions matched by id to 1e-7. fix langevin is
// translated as a statistically equivalent thermostat only, which is checked by its text.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "support/lammps_compare.hpp"
#include "support/lammps_sheet.hpp"

namespace macromd {
namespace {

using namespace testing_lammps;

constexpr const char* kMixture =
    R"(# a three-species mixture between LJ 9-3 walls, with a hybrid pair style (lj/cut, mie/cut, morse)
variable steps index 100
variable rho equal 0.7
units lj
dimension 2
boundary p f p
atom_style atomic
lattice hex ${rho}
region box block 0 16 0 9 -0.5 0.5
create_box 3 box
region fluid block INF INF 1 8 INF INF
create_atoms 1 region fluid
region right block 8 INF INF INF INF INF
set region right type 2
group low id 1:40
set group low type 3
set atom 200*210 type 3
mass 1 1.0
mass 2 2.0
mass 3 0.5
include pairs.in
neighbor 0.3 bin
neigh_modify delay 0 every 1 check yes
group fluid type 1 2 3
velocity fluid set 0.4 -0.2 0 sum yes
fix 1 all nve
fix 2 all wall/lj93 ylo EDGE 1.0 1.0 2.5
fix 3 all wall/lj93 yhi EDGE 1.5 1.0 2.5
fix_modify 2 energy yes virial yes
fix_modify 3 energy yes virial yes
fix 4 all enforce2d
timestep 0.004
thermo 1
thermo_style custom step temp press pe ke
thermo_modify norm no format float %.17g
run ${steps}
write_dump all custom final.dump id x y z modify sort id format float %.17g
)";

constexpr const char* kMixturePairs = R"(pair_style hybrid lj/cut 2.5 mie/cut 2.5 morse 2.5
pair_coeff 1 1 lj/cut 1.0 1.0
pair_coeff 2 2 mie/cut 0.8 1.05 14.0 7.0
pair_coeff 3 3 morse 1.2 3.0 1.1 2.2
pair_coeff 1 2 lj/cut 0.9 1.02 2.6
pair_coeff 1 3 morse 0.7 2.5 1.05
pair_coeff 2 3 lj/cut 0.6 1.0
pair_modify shift yes
)";

constexpr const char* kToolOnBase =
    R"(# a tool moved by fix move (units lattice, LAMMPS's default) pressing a fluid on a fixed base
units lj
dimension 2
boundary p f p
atom_style atomic
lattice hex 0.8
region box block 0 14 0 10 -0.5 0.5
create_box 3 box
region base block INF INF 0 1.2 INF INF
create_atoms 3 region base
region fluid block INF INF 1.6 6.2 INF INF
create_atoms 1 region fluid
region tool block 5 9 7 8.2 INF INF
create_atoms 2 region tool
mass 1 1.0
mass 2 4.0
mass 3 4.0
pair_style lj/cut 2.5
pair_coeff * * 1.0 1.0
pair_coeff 2 3 0.5 1.0
pair_coeff 3 3 2.0 1.0 1.5
pair_modify shift yes
neighbor 0.4 bin
group fluid type 1
group tool type 2
group base type 3
velocity fluid set 0.1 0.0 0
velocity tool set 0 -0.3 0
fix 1 fluid nve
fix 2 tool move linear 0 -0.3 0
fix 3 base setforce 0 0 0
fix 4 all wall/reflect ylo EDGE yhi EDGE
fix 5 fluid gravity 1.0 vector 0 -1 0
fix_modify 5 energy yes
fix 6 fluid viscous 0.5
fix 7 all enforce2d
timestep 0.005
thermo 1
thermo_style custom step temp press pe ke
thermo_modify norm yes format float %.17g
run 120
write_dump all custom final.dump id x y z modify sort id format float %.17g
)";

// 3D: an fcc crystal made by create_atoms box, its types changed in order (set type, then set
// region with a region in box units, then set atom), masses by `mass *` then one type, two
// halves driven into each other, a pinned set of atoms taken out of the mobile group by
// subtract, pair_style hybrid with zero between the two kinds and pair_coeff ranges (1*2 3, then
// 2 3 over it), two run commands, a dump, and variables of every translated kind (index
// overridden by -var, string as $s, equal). The atoms pinned by set atom 1*30 are LAMMPS's
// creation order's first 30.
constexpr const char* kCrystal3d = R"(variable steps index 30
variable s string fcc
variable rho equal 0.9
variable n index 50
units lj
dimension 3
boundary p p p
atom_style atomic
lattice $s ${rho}
region box block 0 4 0 4 0 4
create_box 3 box
create_atoms 1 box
set type 1 type 2
region left block INF 3.1 INF INF INF INF units box
set region left type 1
set atom 1*30 type 3
mass * 1.0
mass 2 1.5
pair_style hybrid lj/cut 2.5 zero 2.5
pair_coeff 1 1 lj/cut 1.0 1.0
pair_coeff 2 2 lj/cut 0.8 1.05 2.2
pair_coeff 1 2 zero
pair_coeff 3 3 lj/cut 1.0 1.0
pair_coeff 1*2 3 lj/cut 1.2 1.0
pair_coeff 2 3 lj/cut 0.9 1.02
pair_modify shift yes
neighbor 0.3 bin
neigh_modify delay 0 every 1 check yes
group left region left
group pinned type 3
group lmob subtract left pinned
group rmob subtract all left pinned
group mobile subtract all pinned
velocity lmob set 0.6 0.1 0 units box
velocity rmob set -0.6 0 0.2 units box
fix 1 mobile nve
fix 2 pinned setforce 0 0 0
timestep 0.004
thermo 1
thermo_style custom step temp press pe ke
thermo_modify norm yes format float %.17g
dump d1 all custom 25 traj.dump id type x y z
dump_modify d1 sort id format float %.17g
run ${steps}
run $n
write_dump all custom final.dump id x y z modify sort id format float %.17g
)";

// Runs `run.in` in `dir` with lmp and, translated, with macromd; compares every step and the
// final positions by id. `variables` (NAME=VALUE) go to lmp as -var and to from-lammps as --var.
void expect_agreement(const fs::path& dir, std::size_t steps, std::size_t atoms,
                      const std::vector<std::string>& variables = {}) {
  std::string lmp_vars, our_vars;
  for (const std::string& v : variables) {
    const std::size_t eq = v.find('=');
    lmp_vars += fmt::format(" -var {} {}", v.substr(0, eq), v.substr(eq + 1));
    our_vars += " --var " + v;
  }
  ASSERT_EQ(shell(fmt::format("cd {} && lmp -in run.in{} -log run.log -screen none > run.log.out "
                              "2>&1",
                              dir.string(), lmp_vars)),
            0)
      << "lmp failed or is missing (install the Debian package lammps): "
      << read_text(dir / "run.log.out");
  ASSERT_EQ(shell(fmt::format("cd {} && {} from-lammps run.in{} --out run.toml 2> translate.err",
                              dir.string(), MACROMD_BINARY, our_vars)),
            0)
      << read_text(dir / "translate.err");
  ASSERT_EQ(shell(fmt::format("cd {} && OMP_NUM_THREADS=1 {} run --quiet run.toml --out out > "
                              "run.err 2>&1",
                              dir.string(), MACROMD_BINARY)),
            0)
      << read_text(dir / "run.err") << read_text(dir / "run.toml");
  const Columns lmp = read_lammps_thermo(dir / "run.log");
  const Columns ours = read_csv(dir / "out" / "thermo.csv");
  ASSERT_EQ(lmp.at("Step").size(), steps + 1);
  ASSERT_EQ(ours.at("step").size(), steps + 1);
  const std::vector<std::pair<std::string, std::string>> pairs = {{"temperature", "Temp"},
                                                                  {"pressure", "Press"},
                                                                  {"potential_energy", "PotEng"},
                                                                  {"kinetic_energy", "KinEng"}};
  for (const auto& [name, lmp_name] : pairs) {
    const double floor = name == "pressure" ? largest_abs(lmp.at(lmp_name)) : 0.0;
    const double worst = worst_relative(ours.at(name), lmp.at(lmp_name), floor);
    std::cout << fmt::format("{} vs LAMMPS {}: largest relative difference {:.3g}\n", name,
                             lmp_name, worst);
    EXPECT_LE(worst, 1e-9) << name;
  }
  const auto theirs = dump_by_id(dir / "final.dump");
  const auto mine = dump_by_id(dir / "out" / "final.dump");
  EXPECT_EQ(theirs.size(), atoms);
  const double worst = worst_distance(theirs, mine, periodic_lengths(dir / "final.dump"));
  std::cout << fmt::format("final positions by id: largest distance {:.3g}\n", worst);
  EXPECT_LE(worst, 1e-7);
}

TEST(FromLammpsInputs, MixtureBetweenLjWallsWithHybridPairStyleMatchesLammps) {
  const fs::path dir = fresh_dir("macromd_from_lammps_mixture");
  std::ofstream(dir / "run.in") << kMixture;
  std::ofstream(dir / "pairs.in") << kMixturePairs;
  expect_agreement(dir, 100, 240);
  const std::string scenario = read_text(dir / "run.toml");
  for (const char* potential : {"potential = \"mie\"", "potential = \"morse\"", "kind = \"lj93\""})
    EXPECT_NE(scenario.find(potential), std::string::npos) << potential;
  fs::remove_all(dir);
}

// The same mixture between the other walls that have a LAMMPS fix (force/wall_kinds.hpp): a
// 12/6 floor and a harmonic ceiling, whose cutoff 3.0 reaches the top rows (2.2 below it).
TEST(FromLammpsInputs, MixtureBetweenLj126AndHarmonicWallsMatchesLammps) {
  const fs::path dir = fresh_dir("macromd_from_lammps_other_walls");
  std::string input = kMixture;
  for (const auto& [from, to] :
       {std::pair<std::string, std::string>{"fix 2 all wall/lj93 ylo EDGE 1.0 1.0 2.5",
                                            "fix 2 all wall/lj126 ylo EDGE 1.0 1.0 2.5"},
        {"fix 3 all wall/lj93 yhi EDGE 1.5 1.0 2.5",
         "fix 3 all wall/harmonic yhi EDGE 3.0 1.0 3.0"}}) {
    const std::size_t at = input.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    input.replace(at, from.size(), to);
  }
  std::ofstream(dir / "run.in") << input;
  std::ofstream(dir / "pairs.in") << kMixturePairs;
  expect_agreement(dir, 100, 240);
  const std::string scenario = read_text(dir / "run.toml");
  for (const char* kind : {"kind = \"lj126\"", "kind = \"harmonic\""})
    EXPECT_NE(scenario.find(kind), std::string::npos) << kind;
  // Both walls pushed on the fluid, so the agreement above covers their laws.
  const Columns ours = read_csv(dir / "out" / "thermo.csv");
  for (const char* column : {"wall.2_ylo.force_y", "wall.3_yhi.force_y"}) {
    ASSERT_TRUE(ours.contains(column)) << column;
    const auto& force = ours.at(column);
    EXPECT_TRUE(std::any_of(force.begin(), force.end(), [](double f) { return f != 0.0; }))
        << column << " is zero at every step";
  }
  fs::remove_all(dir);
}

TEST(FromLammpsInputs, ToolMovedInLatticeUnitsOnFixedBaseMatchesLammps) {
  const fs::path dir = fresh_dir("macromd_from_lammps_tool");
  std::ofstream(dir / "run.in") << kToolOnBase;
  expect_agreement(dir, 120, 182);
  fs::remove_all(dir);
}

TEST(FromLammpsInputs, BondedSheetWithGravityDragAndPinnedRowMatchesLammps) {
  const fs::path dir = fresh_dir("macromd_from_lammps_sheet");
  std::ofstream(dir / "setup.in") << kBondedSheetSetup;
  ASSERT_TRUE(run_lmp(dir, "setup.in", "setup.log")) << read_text(dir / "setup.log.out");
  std::ofstream(dir / "run.in") << kBondedSheetRun;
  expect_agreement(dir, 200, 132);
  EXPECT_NE(read_text(dir / "run.toml").find("bond_types = { \"1\" = { stiffness = 100.0"),
            std::string::npos)
      << "bond_coeff 1 50.0 1.0 is k = 2 K = 100";
  fs::remove_all(dir);
}

TEST(FromLammpsInputs, Crystal3dWithSetOrderSubtractZeroPairsTwoRunsAndVariablesMatchesLammps) {
  const fs::path dir = fresh_dir("macromd_from_lammps_3d");
  std::ofstream(dir / "run.in") << kCrystal3d;
  // -var steps 50 wins over the script's index 30: two runs of 50.
  expect_agreement(dir, 100, 256, {"steps=50"});
  const std::string scenario = read_text(dir / "run.toml");
  EXPECT_NE(scenario.find("dimension = 3"), std::string::npos);
  EXPECT_NE(scenario.find("potential = \"none\""), std::string::npos) << "pair_coeff 1 2 zero";
  EXPECT_NE(scenario.find("steps = 50\n"), std::string::npos);
  // The dump every 25 steps: its last frame (step 100) against LAMMPS's, by id.
  const double worst =
      worst_distance(dump_by_id(dir / "traj.dump"), dump_by_id(dir / "out/traj.dump"),
                     periodic_lengths(dir / "traj.dump"));
  std::cout << fmt::format("dump every 25, last frame by id: largest distance {:.3g}\n", worst);
  EXPECT_LE(worst, 1e-7);
  // The pinned atoms are ids 1-30 (set atom 1*30).
  EXPECT_NE(scenario.find("ids = [[1, 30]]"), std::string::npos) << scenario;
  fs::remove_all(dir);
}

TEST(FromLammpsInputs, BondCoeffOfTheScriptWinsOverTheDataFilesBondCoeffs) {
  const fs::path dir = fresh_dir("macromd_from_lammps_bond_coeff");
  std::ofstream(dir / "setup.in") << kBondedSheetSetup;
  ASSERT_TRUE(run_lmp(dir, "setup.in", "setup.log")) << read_text(dir / "setup.log.out");
  // The data file says K = 50, r0 = 1.0; the run script changes them after read_data.
  std::string script = kBondedSheetRun;
  const std::string read = "read_data sheet.data\n";
  script.replace(script.find(read), read.size(), read + "bond_coeff 1 40.0 0.98\n");
  std::ofstream(dir / "run.in") << script;
  expect_agreement(dir, 200, 132);
  EXPECT_NE(read_text(dir / "run.toml")
                .find("bond_types = { \"1\" = { stiffness = 80.0, rest_length = 0.98 }"),
            std::string::npos)
      << "bond_coeff 1 40.0 0.98 is k = 2 K = 80, r0 = 0.98: " << read_text(dir / "run.toml");
  fs::remove_all(dir);
}

TEST(FromLammpsInputs, LangevinAndVelocityCreateAreStatisticallyEquivalentAndSaySo) {
  const fs::path dir = fresh_dir("macromd_from_lammps_langevin");
  std::string script = kToolOnBase;
  const std::string fix = "fix 6 fluid viscous 0.5\n";
  script.replace(script.find(fix), fix.size(), "fix 6 fluid langevin 0.8 0.8 2.0 48279\n");
  std::ofstream(dir / "run.in") << script;
  ASSERT_EQ(shell(fmt::format("cd {} && {} from-lammps run.in --out run.toml 2> translate.err",
                              dir.string(), MACROMD_BINARY)),
            0)
      << read_text(dir / "translate.err");
  EXPECT_NE(read_text(dir / "translate.err")
                .find("fix langevin becomes a stage thermostat: statistically equivalent only"),
            std::string::npos)
      << read_text(dir / "translate.err");
  EXPECT_NE(read_text(dir / "run.toml")
                .find("thermostat = { type = \"langevin\", temperature = 0.8, damping = 2.0 }"),
            std::string::npos)
      << read_text(dir / "run.toml");
  ASSERT_EQ(shell(fmt::format("cd {} && OMP_NUM_THREADS=1 {} run --quiet run.toml --out out > "
                              "run.err 2>&1",
                              dir.string(), MACROMD_BINARY)),
            0)
      << read_text(dir / "run.err");
  // velocity create: refused, or with --statistical the free body's temperature.
  const std::string set = "velocity fluid set 0.1 0.0 0\n";
  script.replace(script.find(set), set.size(), "velocity fluid create 0.5 4321\n");
  std::ofstream(dir / "create.in") << script;
  EXPECT_NE(shell(fmt::format("cd {} && {} from-lammps create.in --out create.toml 2> create.err",
                              dir.string(), MACROMD_BINARY)),
            0);
  EXPECT_NE(read_text(dir / "create.err").find("velocity create is not translated"),
            std::string::npos);
  ASSERT_EQ(shell(fmt::format("cd {} && {} from-lammps create.in --statistical --out create.toml "
                              "2> create.err",
                              dir.string(), MACROMD_BINARY)),
            0)
      << read_text(dir / "create.err");
  EXPECT_NE(read_text(dir / "create.err").find("statistically equivalent only"), std::string::npos);
  EXPECT_NE(read_text(dir / "create.toml").find("temperature = 0.5\n"), std::string::npos)
      << read_text(dir / "create.toml");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace macromd
