// Data files with Bonds, against LAMMPS: LAMMPS makes a hexagonal sheet, periodic along x, bonded
// to its neighbours (create_bonds), with its top row of another type, and writes it in atom style
// bond. macromd imports the file as two bodies (the sheet, free; the top row, fixed) with the
// springs of the file's Bond Coeffs (k = 2 K) and the file's ids; LAMMPS runs the same file with
// gravity, drag and the top row held by setforce. Temperature, pressure, pair, bond and potential
// energy agree at every one of 200 steps (1e-9 relative) and the final positions, matched by id,
// to 1e-7. The box starts at y = 0: LAMMPS's fix gravity energy is -m g . x, macromd's is
// measured from the box's lower corner (force/gravity.hpp), so they agree when that is 0.
//
// The round trip: macromd's lammps-data export of the imported sheet at step 0 has the file's
// ids, types, masses, box, positions, image flags and bonds bit for bit, and an export after a
// run, imported again and exported again, comes back bit for bit (ids, types, masses, bonds, box,
// wrapped positions and image flags); `unwrap = true` starts from x + image * L.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <set>
#include <string>
#include <utility>

#include "macromd/io/lammps_data.hpp"
#include "support/lammps_compare.hpp"
#include "support/lammps_sheet.hpp"

namespace macromd {
namespace {

using namespace testing_lammps;

// The same run as a scenario; `extra` goes into both imports, `out` lists trajectories.
constexpr const char* kBoxFromFile = "from = \"sheet\"\nboundary = [\"periodic\", \"open\"]";

std::string sheet_scenario(const std::string& file, const std::string& extra,
                           const std::string& outputs, int steps,
                           const std::string& box = kBoxFromFile) {
  return fmt::format(R"([simulation]
name = "sheet"
dimension = 2
timestep = 0.002
skin = 0.3
cutoff = 2.5

[[stage]]
name = "run"
steps = {3}

[box]
{4}

[[species]]
name = "type1"

[[species]]
name = "type2"

[[body]]
name = "sheet"
import = {{ format = "lammps-data", file = "{0}", types = [1], keep_ids = true{1} }}

[[body]]
name = "top"
role = "fixed"
import = {{ format = "lammps-data", file = "{0}", types = [2], keep_ids = true{1} }}

[[gravity]]
g = [0.0, -0.5]
bodies = ["sheet"]

[[drag]]
gamma = 0.1
bodies = ["sheet"]

[output]
thermo = 1
thermo_com = "kept"
{2}
)",
                     file, extra, outputs, steps, box);
}

int run_macromd(const fs::path& dir, const std::string& scenario, const std::string& out) {
  return shell(fmt::format("cd {} && OMP_NUM_THREADS=1 {} run --quiet {} --out {} > {}.log 2>&1",
                           dir.string(), MACROMD_BINARY, scenario, out, out));
}

fs::path lammps_sheet(const std::string& name) {
  const fs::path dir = fresh_dir(name);
  std::ofstream(dir / "setup.in") << kBondedSheetSetup;
  EXPECT_TRUE(run_lmp(dir, "setup.in", "setup.log"))
      << "lmp failed or is missing (install the Debian package lammps); see " << dir;
  return dir;
}

TEST(LammpsBonds, ImportedBondedSheetWithGravityDragAndPinnedRowMatchesLammpsEveryStep) {
  const fs::path dir = lammps_sheet("macromd_lammps_bonds");
  std::ofstream(dir / "run.in") << kBondedSheetRun;
  ASSERT_TRUE(run_lmp(dir, "run.in", "run.log")) << read_text(dir / "run.log.out");
  const std::string dump = R"(
[[output.trajectory]]
format = "lammps-dump"
every = 200
file = "final.dump"
)";
  std::ofstream(dir / "sheet.toml") << sheet_scenario("sheet.data", "", dump, 200);
  ASSERT_EQ(run_macromd(dir, "sheet.toml", "out"), 0) << read_text(dir / "out.log");

  const Columns lmp = read_lammps_thermo(dir / "run.log");
  const Columns ours = read_csv(dir / "out" / "thermo.csv");
  ASSERT_EQ(lmp.at("Step").size(), 201u);
  ASSERT_EQ(ours.at("step").size(), 201u);
  const std::vector<std::pair<std::string, std::string>> pairs = {
      {"temperature", "Temp"},      {"pressure", "Press"},     {"potential_energy", "PotEng"},
      {"kinetic_energy", "KinEng"}, {"pair_energy", "E_vdwl"}, {"bond_energy", "E_bond"}};
  for (const auto& [name, lmp_name] : pairs) {
    const double floor = name == "pressure" ? largest_abs(lmp.at(lmp_name)) : 0.0;
    const double worst = worst_relative(ours.at(name), lmp.at(lmp_name), floor);
    std::cout << fmt::format("{} vs LAMMPS {}: largest relative difference {:.3g}\n", name,
                             lmp_name, worst);
    EXPECT_LE(worst, 1e-9) << name;
  }
  const auto theirs = dump_by_id(dir / "final.dump");
  const auto mine = dump_by_id(dir / "out" / "final.dump");
  ASSERT_EQ(theirs.size(), 132u);
  const double worst = worst_distance(theirs, mine);
  std::cout << fmt::format("final positions by id: largest distance {:.3g}\n", worst);
  EXPECT_LE(worst, 1e-7);
  fs::remove_all(dir);
}

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

// Every bit of what a data file says of atoms, masses, box and bonds (velocities aside: an export
// holds whole-step velocities, an import half-step ones).
void expect_same_configuration(const LammpsData& a, const LammpsData& b, const std::string& what) {
  SCOPED_TRACE(what);
  EXPECT_EQ(a.n_types, b.n_types);
  ASSERT_EQ(a.masses.size(), b.masses.size());
  for (std::size_t t = 0; t < a.masses.size(); ++t) EXPECT_EQ(bits(a.masses[t]), bits(b.masses[t]));
  // x and y: a 2D run has no z, and its exports write LAMMPS's thin z range [-0.5, 0.5].
  for (int d = 0; d < 2; ++d) {
    EXPECT_EQ(bits(a.lo[d]), bits(b.lo[d])) << d;
    EXPECT_EQ(bits(a.hi[d]), bits(b.hi[d])) << d;
  }
  std::map<std::int64_t, const LammpsAtom*> by_id;
  for (const LammpsAtom& atom : b.atoms) by_id[atom.id] = &atom;
  ASSERT_EQ(a.atoms.size(), b.atoms.size());
  int differ = 0;
  for (const LammpsAtom& atom : a.atoms) {
    const auto it = by_id.find(atom.id);
    ASSERT_NE(it, by_id.end()) << "atom " << atom.id;
    const LammpsAtom& other = *it->second;
    bool same = atom.type == other.type && atom.image == other.image;
    for (int d = 0; d < 3; ++d) same = same && bits(atom.x[d]) == bits(other.x[d]);
    if (!same && ++differ < 5)
      ADD_FAILURE() << fmt::format(
          "atom {}: type {} image {} {} x {:.17g} {:.17g} vs type {} "
          "image {} {} x {:.17g} {:.17g}",
          atom.id, atom.type, atom.image[0], atom.image[1], atom.x[0], atom.x[1], other.type,
          other.image[0], other.image[1], other.x[0], other.x[1]);
  }
  EXPECT_EQ(differ, 0);
  // Bonds as unordered pairs of atom ids with their K and r0.
  const auto bond_set = [](const LammpsData& d) {
    std::set<std::tuple<std::int64_t, std::int64_t, std::uint64_t, std::uint64_t>> out;
    for (const LammpsBond& bond : d.bonds) {
      const LammpsBondCoeff& c = d.bond_coeffs.at(static_cast<std::size_t>(bond.type - 1));
      out.emplace(std::min(bond.a, bond.b), std::max(bond.a, bond.b), bits(c.k_lammps), bits(c.r0));
    }
    return out;
  };
  EXPECT_EQ(a.bonds.size(), b.bonds.size());
  EXPECT_TRUE(bond_set(a) == bond_set(b)) << "the bonds differ";
}

TEST(LammpsBonds, ExportImportRoundTripKeepsIdsTypesMassesBondsBoxAndImagesBitForBit) {
  const fs::path dir = lammps_sheet("macromd_lammps_round_trip");
  const LammpsData original = read_lammps_data((dir / "sheet.data").string());
  ASSERT_EQ(original.bonds.size(), 372u);
  ASSERT_EQ(original.atom_style, "bond");
  const std::string every = R"(
[[output.trajectory]]
format = "lammps-data"
every = 100
)";
  // Export at step 0 of the imported file: the file's configuration, bit for bit.
  std::ofstream(dir / "first.toml") << sheet_scenario("sheet.data", "", every, 300);
  ASSERT_EQ(run_macromd(dir, "first.toml", "first"), 0) << read_text(dir / "first.log");
  const LammpsData start = read_lammps_data((dir / "first/lammps/frame_000000.data").string());
  expect_same_configuration(original, start, "export at step 0 against LAMMPS's file");

  // After 300 steps particles have crossed the periodic x faces: the wrap counted images.
  const LammpsData moved = read_lammps_data((dir / "first/lammps/frame_000300.data").string());
  int crossed = 0;
  for (const LammpsAtom& a : moved.atoms) crossed += a.image[0] != 0;
  std::cout << fmt::format("{} atoms have crossed a periodic face\n", crossed);
  EXPECT_GT(crossed, 0) << "no image flag was counted: the run is too short to test them";
  fs::copy_file(dir / "first/lammps/frame_000300.data", dir / "moved.data");
  std::ofstream(dir / "second.toml") << sheet_scenario("moved.data", "", every, 100);
  ASSERT_EQ(run_macromd(dir, "second.toml", "second"), 0) << read_text(dir / "second.log");
  const LammpsData again = read_lammps_data((dir / "second/lammps/frame_000000.data").string());
  expect_same_configuration(moved, again, "export of an imported export");

  // unwrap = true: x + ix * Lx (the file's Lx), image 0, in a box open along x that holds the
  // whole sheet.
  const std::string open_box =
      fmt::format("lo = [-20.0, {:.17g}]\nhi = [40.0, {:.17g}]\nboundary = [\"open\", \"open\"]",
                  moved.lo[1], moved.hi[1]);
  std::ofstream(dir / "unwrap.toml")
      << sheet_scenario("moved.data", ", unwrap = true", every, 1, open_box);
  ASSERT_EQ(run_macromd(dir, "unwrap.toml", "unwrap"), 0) << read_text(dir / "unwrap.log");
  const LammpsData u = read_lammps_data((dir / "unwrap/lammps/frame_000000.data").string());
  std::map<std::int64_t, LammpsAtom> by_id;
  for (const LammpsAtom& a : u.atoms) by_id[a.id] = a;
  const double length = moved.hi[0] - moved.lo[0];
  for (const LammpsAtom& a : moved.atoms) {
    const LammpsAtom& b = by_id.at(a.id);
    EXPECT_EQ(bits(b.x[0]), bits(a.x[0] + a.image[0] * length)) << a.id;
    EXPECT_EQ(b.image[0], 0) << a.id;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace macromd
