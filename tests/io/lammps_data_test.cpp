// Tests of the LAMMPS data file reader and writer: bitwise round trips, a hand-written file, files
// produced and read by the real LAMMPS binary, and one malformed file per error the reader reports.
#include "macromd/io/lammps_data.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <bit>
#include <cfloat>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "macromd/core/error.hpp"
#include "support/read_text.hpp"
#include "support/temp_dir.hpp"

namespace macromd {
namespace {

namespace fs = std::filesystem;

// Each test's files live in their own temporary directory.
class TempDir : public testing::TempDir {
 public:
  TempDir() : testing::TempDir("macromd_lammps_data") {}
};

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  ASSERT_TRUE(out.good()) << "cannot write " << path;
}

using testing::read_text;

[[nodiscard]] std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

// The LAMMPS executable on PATH, or empty.
[[nodiscard]] std::string find_lmp() {
  const char* path = std::getenv("PATH");
  if (!path) return {};
  std::stringstream dirs(path);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    const fs::path candidate = fs::path(dir) / "lmp";
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec) &&
        (fs::status(candidate, ec).permissions() & fs::perms::others_exec) != fs::perms::none)
      return candidate.string();
  }
  return {};
}

constexpr const char* kInstallLammps =
    "the LAMMPS binary 'lmp' is not on PATH; install it (Debian: apt-get install lammps) - this "
    "test compares against real LAMMPS output and must not be skipped";

// Runs `lmp` on `script` inside `dir`; returns the exit status.
[[nodiscard]] int run_lammps(const std::string& lmp, const TempDir& dir,
                             const std::string& script) {
  write_text(dir.file("in.lmp"), script);
  const std::string command =
      fmt::format("cd '{}' && '{}' -in in.lmp -log none -screen none", dir.path().string(), lmp);
  return std::system(command.c_str());
}

// ---------------------------------------------------------------------------------------------
// Round trips through write_lammps_data and read_lammps_data.

// Finite doubles drawn uniformly over bit patterns, so that subnormals, huge and tiny exponents
// and negative zero all occur; "{:.17g}" must carry each one back exactly.
[[nodiscard]] double random_finite(std::mt19937_64& rng) {
  for (;;) {
    const double x = std::bit_cast<double>(rng());
    if (std::isfinite(x)) return x;
  }
}

[[nodiscard]] LammpsData awkward_data() {
  std::mt19937_64 rng(20240611);
  LammpsData d;
  d.title = "round trip # with a hash, and trailing spaces   ";
  d.lo = {-0.0, 1.0 / 3.0, -1e300};
  d.hi = {5e-324, std::nextafter(1.0 / 3.0, 1.0), DBL_MAX};
  d.n_types = 4;
  d.masses = {1.0 / 3.0, 39.948, 0.0, DBL_MIN};  // type 3 has none, so it is not written
  const std::vector<double> special = {-0.0, 5e-324, -DBL_MAX, 0.1, 1.0 / 3.0, 2.0 / 3.0 * 1e-300};
  for (int i = 0; i < 200; ++i) {
    LammpsAtom a{};
    a.id = (i == 0) ? (std::int64_t{1} << 62) : 3 * i + 1;  // beyond 32 bits, not contiguous
    a.type = 1 + i % d.n_types;
    for (int k = 0; k < 3; ++k)
      a.x[k] = i < 2 ? special[static_cast<std::size_t>(3 * i + k)] : random_finite(rng);
    a.image = {i == 1 ? INT_MIN : static_cast<int>(rng() % 7) - 3, i == 1 ? INT_MAX : 0, -i};
    d.atoms.push_back(a);
    d.velocities.push_back({random_finite(rng), random_finite(rng), random_finite(rng)});
  }
  return d;
}

TEST(LammpsData, RoundTripKeepsEveryBit) {
  const TempDir dir;
  const LammpsData written = awkward_data();
  const std::string path = dir.file("round_trip.data");
  write_lammps_data(path, written);
  const LammpsData read = read_lammps_data(path);

  EXPECT_EQ(read.title, written.title);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(bits(read.lo[k]), bits(written.lo[k])) << "lo " << k;
    EXPECT_EQ(bits(read.hi[k]), bits(written.hi[k])) << "hi " << k;
  }
  EXPECT_EQ(read.n_types, written.n_types);
  ASSERT_EQ(read.masses.size(), written.masses.size());
  for (std::size_t t = 0; t < read.masses.size(); ++t)
    EXPECT_EQ(bits(read.masses[t]), bits(written.masses[t])) << "type " << t + 1;
  ASSERT_EQ(read.atoms.size(), written.atoms.size());
  ASSERT_EQ(read.velocities.size(), written.velocities.size());
  for (std::size_t i = 0; i < read.atoms.size(); ++i) {
    SCOPED_TRACE(fmt::format("atom index {}", i));
    EXPECT_EQ(read.atoms[i].id, written.atoms[i].id);
    EXPECT_EQ(read.atoms[i].type, written.atoms[i].type);
    EXPECT_EQ(read.atoms[i].image, written.atoms[i].image);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(bits(read.atoms[i].x[k]), bits(written.atoms[i].x[k]));
      EXPECT_EQ(bits(read.velocities[i][k]), bits(written.velocities[i][k]));
    }
  }
}

TEST(LammpsData, RoundTripWithoutVelocitiesHasNoVelocitiesSection) {
  const TempDir dir;
  LammpsData written = awkward_data();
  written.velocities.clear();
  const std::string path = dir.file("no_velocities.data");
  write_lammps_data(path, written);
  EXPECT_EQ(read_text(path).find("Velocities"), std::string::npos);
  const LammpsData read = read_lammps_data(path);
  EXPECT_TRUE(read.velocities.empty());
  EXPECT_EQ(read.atoms.size(), written.atoms.size());
}

TEST(LammpsData, WriterListsOnlySetMassesAndAtomicStyle) {
  const TempDir dir;
  const std::string path = dir.file("masses.data");
  write_lammps_data(path, awkward_data());
  const std::string text = read_text(path);
  EXPECT_NE(text.find("\nAtoms # atomic\n"), std::string::npos) << text.substr(0, 400);
  const std::size_t begin = text.find("\nMasses\n\n");
  ASSERT_NE(begin, std::string::npos) << text.substr(0, 400);
  std::stringstream masses(text.substr(begin + 9, text.find("\n\n", begin + 9) - begin - 9));
  std::vector<std::string> types;
  for (std::string line; std::getline(masses, line);) types.push_back(line.substr(0, 2));
  // Type 3 has mass 0, which means "not set", so it gets no line.
  EXPECT_EQ(types, (std::vector<std::string>{"1 ", "2 ", "4 "})) << text.substr(0, 400);
}

TEST(LammpsData, WriteReplacesFileAndLeavesNoTemporary) {
  const TempDir dir;
  const std::string path = dir.file("replace.data");
  write_text(path, "old content that is not a data file\n");
  write_lammps_data(path, awkward_data());
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  EXPECT_EQ(read_lammps_data(path).atoms.size(), 200u);
}

TEST(LammpsData, WriteIntoMissingDirectoryThrowsRunError) {
  const TempDir dir;
  const std::string path = dir.file("no/such/dir/out.data");
  EXPECT_THROW(write_lammps_data(path, awkward_data()), RunError);
  EXPECT_FALSE(fs::exists(path));
}

// ---------------------------------------------------------------------------------------------
// Reading files written by hand.

TEST(LammpsData, ReadsHandWrittenFileWithCommentsBlankLinesAndImageFlags) {
  const LammpsData d = read_lammps_data(MACROMD_TEST_DATA "/data/hand_written.data");
  EXPECT_EQ(d.title, "Hand-written atomic data # a hash in the title is part of the title");
  EXPECT_EQ(d.lo, (std::array<double, 3>{-1.5, 0.0, -0.3}));
  EXPECT_EQ(d.hi, (std::array<double, 3>{2.5, 10.0, 4.25}));
  EXPECT_EQ(d.n_types, 3);
  EXPECT_EQ(d.masses, (std::vector<double>{1.0, 2.5, 39.948}));

  ASSERT_EQ(d.atoms.size(), 5u);
  const std::vector<std::int64_t> ids = {10, 7, 3, 42, 5};
  const std::vector<int> types = {1, 2, 3, 1, 2};
  const std::vector<std::array<double, 3>> x = {
      {0.0, 0.0, 0.0}, {1.25, -0.5, 3.0}, {2.0, 9.5, 4.0}, {-1.5, 0.0, -0.3}, {0.1, 0.2, 0.3}};
  const std::vector<std::array<int, 3>> images = {
      {0, 0, 0}, {1, -1, 0}, {0, 0, -2}, {0, 0, 0}, {0, 0, 0}};
  // The Velocities section lists ids 42, 3, 10, 5, 7; the result follows the Atoms order.
  const std::vector<std::array<double, 3>> v = {
      {1e-3, 2e-3, 3e-3}, {4.5, -4.5, 100.0}, {-1.0, -2.0, -3.0}, {0.5, 0.25, -0.125}, {0, 0, 0}};
  ASSERT_EQ(d.velocities.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    SCOPED_TRACE(fmt::format("atom id {}", ids[i]));
    EXPECT_EQ(d.atoms[i].id, ids[i]);
    EXPECT_EQ(d.atoms[i].type, types[i]);
    EXPECT_EQ(d.atoms[i].x, x[i]);
    EXPECT_EQ(d.atoms[i].image, images[i]);
    EXPECT_EQ(d.velocities[i], v[i]);
  }
}

// A small valid file; the malformed cases below each change one of its lines.
constexpr const char* kValid =
    "valid base file\n"  // 1
    "\n"                 // 2
    "2 atoms\n"          // 3
    "2 atom types\n"     // 4
    "0 1 xlo xhi\n"      // 5
    "0 1 ylo yhi\n"      // 6
    "0 1 zlo zhi\n"      // 7
    "\n"                 // 8
    "Masses\n"           // 9
    "\n"                 // 10
    "1 1.0\n"            // 11
    "2 2.0\n"            // 12
    "\n"                 // 13
    "Atoms # atomic\n"   // 14
    "\n"                 // 15
    "1 1 0.1 0.2 0.3\n"  // 16
    "2 2 0.4 0.5 0.6\n"  // 17
    "\n"                 // 18
    "Velocities\n"       // 19
    "\n"                 // 20
    "1 0.0 0.0 0.0\n"    // 21
    "2 1.0 1.0 1.0\n";   // 22

// kValid with the given lines (1-based numbers) replaced.
[[nodiscard]] std::string with_lines(const std::map<int, std::string>& replace) {
  std::stringstream in(kValid);
  std::string out, line;
  for (int n = 1; std::getline(in, line); ++n) {
    const auto it = replace.find(n);
    out += (it == replace.end() ? line : it->second) + "\n";
  }
  return out;
}

[[nodiscard]] std::string with_line(int number, const std::string& text) {
  return with_lines({{number, text}});
}

// A small valid file in atom style molecular with two bonds.
constexpr const char* kBonded =
    "bonded base file\n"        // 1
    "\n"                        // 2
    "3 atoms\n"                 // 3
    "2 bonds\n"                 // 4
    "1 atom types\n"            // 5
    "1 bond types\n"            // 6
    "0 4 xlo xhi\n"             // 7
    "0 4 ylo yhi\n"             // 8
    "-0.5 0.5 zlo zhi\n"        // 9
    "\n"                        // 10
    "Masses\n"                  // 11
    "\n"                        // 12
    "1 1.0\n"                   // 13
    "\n"                        // 14
    "Bond Coeffs # harmonic\n"  // 15
    "\n"                        // 16
    "1 50 1.1\n"                // 17
    "\n"                        // 18
    "Atoms # molecular\n"       // 19
    "\n"                        // 20
    "1 7 1 0.5 0.5 0 0 0 0\n"   // 21
    "2 7 1 1.5 0.5 0 1 0 0\n"   // 22
    "3 8 1 2.5 0.5 0 0 -1 0\n"  // 23
    "\n"                        // 24
    "Bonds\n"                   // 25
    "\n"                        // 26
    "1 1 1 2\n"                 // 27
    "2 1 2 3\n";                // 28

[[nodiscard]] std::string bonded_text() { return kBonded; }

[[nodiscard]] std::string bonded_with_line(int number, const std::string& text) {
  std::stringstream in(bonded_text());
  std::string out, line;
  for (int n = 1; std::getline(in, line); ++n) out += (n == number ? text : line) + "\n";
  return out;
}

TEST(LammpsData, ValidBaseOfMalformedCasesReads) {
  const TempDir dir;
  const std::string path = dir.file("valid.data");
  write_text(path, kValid);
  const LammpsData d = read_lammps_data(path);
  ASSERT_EQ(d.atoms.size(), 2u);
  EXPECT_EQ(d.masses, (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(d.velocities[1], (std::array<double, 3>{1.0, 1.0, 1.0}));
}

TEST(LammpsData, ReadsMolecularStyleWithBondsBondCoeffsAndImageFlags) {
  const TempDir dir;
  const std::string path = dir.file("bonded.data");
  write_text(path, kBonded);
  const LammpsData d = read_lammps_data(path);
  EXPECT_EQ(d.atom_style, "molecular");
  ASSERT_EQ(d.atoms.size(), 3u);
  EXPECT_EQ(d.atoms[2].molecule, 8);
  EXPECT_EQ(d.atoms[1].x, (std::array<double, 3>{1.5, 0.5, 0.0}));
  EXPECT_EQ(d.atoms[1].image, (std::array<int, 3>{1, 0, 0}));
  EXPECT_EQ(d.atoms[2].image, (std::array<int, 3>{0, -1, 0}));
  EXPECT_EQ(d.n_bond_types, 1);
  ASSERT_EQ(d.bonds.size(), 2u);
  EXPECT_EQ(d.bonds[1].a, 2);
  EXPECT_EQ(d.bonds[1].b, 3);
  EXPECT_EQ(d.bonds[1].line, 28);
  ASSERT_EQ(d.bond_coeffs.size(), 1u);
  EXPECT_EQ(d.bond_coeffs[0].k_lammps, 50.0);
  EXPECT_EQ(d.bond_coeffs[0].r0, 1.1);
  // Without the style comment the columns tell it: 9 = molecular with image flags.
  write_text(path, bonded_with_line(19, "Atoms"));
  EXPECT_EQ(read_lammps_data(path).atom_style, "molecular");
}

TEST(LammpsData, FullStyleWithChargesAndBondsRoundTripsEveryBit) {
  const TempDir dir;
  LammpsData d = awkward_data();
  d.atom_style = "full";
  for (std::size_t i = 0; i < d.atoms.size(); ++i) {
    d.atoms[i].molecule = static_cast<std::int64_t>(i % 5);
    d.atoms[i].charge = 1.0 / (static_cast<double>(i) + 3.0);
  }
  d.n_bond_types = 2;
  d.bond_coeffs = {{25.0, 1.0 / 3.0, 0}, {0.1, 1.1, 0}};
  for (std::size_t i = 0; i + 1 < d.atoms.size(); i += 2)
    d.bonds.push_back({static_cast<std::int64_t>(i / 2 + 1), 1 + static_cast<int>(i % 4 / 2),
                       d.atoms[i].id, d.atoms[i + 1].id});
  const std::string path = dir.file("full.data");
  write_lammps_data(path, d);
  const LammpsData r = read_lammps_data(path);
  EXPECT_EQ(r.atom_style, "full");
  ASSERT_EQ(r.atoms.size(), d.atoms.size());
  for (std::size_t i = 0; i < d.atoms.size(); ++i) {
    EXPECT_EQ(r.atoms[i].molecule, d.atoms[i].molecule);
    EXPECT_EQ(bits(r.atoms[i].charge), bits(d.atoms[i].charge));
    EXPECT_EQ(r.atoms[i].image, d.atoms[i].image);
  }
  ASSERT_EQ(r.bonds.size(), d.bonds.size());
  for (std::size_t b = 0; b < d.bonds.size(); ++b) {
    EXPECT_EQ(r.bonds[b].id, d.bonds[b].id);
    EXPECT_EQ(r.bonds[b].type, d.bonds[b].type);
    EXPECT_EQ(r.bonds[b].a, d.bonds[b].a);
    EXPECT_EQ(r.bonds[b].b, d.bonds[b].b);
  }
  ASSERT_EQ(r.bond_coeffs.size(), 2u);
  EXPECT_EQ(bits(r.bond_coeffs[0].r0), bits(1.0 / 3.0));
  EXPECT_EQ(r.bond_coeffs[1].k_lammps, 0.1);
}

TEST(LammpsData, AcceptsWindowsLineEndings) {
  const TempDir dir;
  std::string text;
  for (const char c : std::string(kValid))
    text += (c == '\n') ? std::string("\r\n") : std::string(1, c);
  const std::string path = dir.file("crlf.data");
  write_text(path, text);
  const LammpsData d = read_lammps_data(path);
  EXPECT_EQ(d.title, "valid base file");
  ASSERT_EQ(d.atoms.size(), 2u);
  EXPECT_EQ(d.atoms[1].x[2], 0.6);
}

TEST(LammpsData, MassesAreZeroForTypesTheMassesSectionOmits) {
  const TempDir dir;
  const std::string path = dir.file("short_masses.data");
  write_text(path, with_line(11, ""));
  EXPECT_EQ(read_lammps_data(path).masses, (std::vector<double>{0.0, 2.0}));
}

TEST(LammpsData, MassesAreZeroWithoutMassesSection) {
  const TempDir dir;
  const std::string path = dir.file("no_masses.data");
  std::string text = kValid;
  text.erase(text.find("Masses\n"), std::string("Masses\n\n1 1.0\n2 2.0\n\n").size());
  write_text(path, text);
  EXPECT_EQ(read_lammps_data(path).masses, (std::vector<double>{0.0, 0.0}));
}

TEST(LammpsData, MissingFileThrowsInputErrorNamingIt) {
  const TempDir dir;
  const std::string path = dir.file("does_not_exist.data");
  try {
    (void)read_lammps_data(path);
    FAIL() << "no InputError for a missing file";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, path);
    EXPECT_NE(e.formatted().find(path + ": cannot open"), std::string::npos) << e.formatted();
  }
}

// ---------------------------------------------------------------------------------------------
// Malformed files: each must throw InputError at the offending line, with a message that says
// what is wrong.

struct MalformedCase {
  std::string name;  // the property, as the test name suffix
  std::string text;
  int line;
  int column;  // -1: not checked
  std::string phrase;
};

void PrintTo(const MalformedCase& c, std::ostream* os) { *os << c.name; }

class LammpsDataMalformed : public ::testing::TestWithParam<MalformedCase> {};

TEST_P(LammpsDataMalformed, ThrowsInputErrorAtOffendingLine) {
  const MalformedCase& c = GetParam();
  const TempDir dir;
  const std::string path = dir.file("malformed.data");
  write_text(path, c.text);
  try {
    (void)read_lammps_data(path);
    FAIL() << "no InputError for:\n" << c.text;
  } catch (const InputError& e) {
    const std::string f = e.formatted();
    EXPECT_EQ(e.where().file, path) << f;
    EXPECT_EQ(e.where().line, c.line) << f;
    if (c.column >= 0) {
      EXPECT_EQ(e.where().column, c.column) << f;
    }
    EXPECT_NE(f.find(fmt::format("{}:{}:", path, c.line)), std::string::npos) << f;
    EXPECT_NE(f.find(c.phrase), std::string::npos) << "expected '" << c.phrase << "' in: " << f;
  }
}

INSTANTIATE_TEST_SUITE_P(
    LammpsData, LammpsDataMalformed,
    ::testing::Values(
        MalformedCase{"EmptyFile", "", 1, -1, "empty"},
        MalformedCase{"MissingAtomCount", with_line(3, ""), 9, -1, "no 'N atoms' line"},
        MalformedCase{"MissingAtomTypeCount", with_line(4, ""), 9, -1, "no 'N atom types' line"},
        MalformedCase{"NonNumericAtomCount", with_line(3, "two atoms"), 3, 1,
                      "expected an integer 'atoms' count, got 'two'"},
        MalformedCase{"FractionalAtomCount", with_line(3, "2.5 atoms"), 3, 1, "got '2.5'"},
        MalformedCase{"NegativeAtomTypeCount", with_line(4, "-2 atom types"), 4, 1,
                      "must not be negative"},
        MalformedCase{"HeaderLineWithExtraValue", with_line(3, "2 3 atoms"), 3, -1,
                      "malformed header line '2 3 atoms'"},
        MalformedCase{"RepeatedHeaderLine", with_line(2, "2 atoms"), 3, -1,
                      "appears twice (first on line 2)"},
        MalformedCase{"UnknownHeaderKeyword", with_line(2, "5 widgets"), 2, 1,
                      "unknown header line '5 widgets'"},
        MalformedCase{"BoxLoEqualToHi", with_line(6, "1 1 ylo yhi"), 6, -1,
                      "lo must be less than hi"},
        MalformedCase{"BoxLoAboveHi", with_line(7, "2 -1 zlo zhi"), 7, -1, "zlo = 2 and zhi = -1"},
        MalformedCase{"NonNumericBoxBound", with_line(5, "0 one xlo xhi"), 5, 3,
                      "expected a number for xhi, got 'one'"},
        MalformedCase{"TriclinicTilt", with_line(8, "0.1 0 0 xy xz yz"), 8, -1,
                      "triclinic boxes ('xy xz yz' tilt factors) are not supported"},
        MalformedCase{"BondCountWithoutBondsSection", with_line(2, "1 bonds"), 2, -1,
                      "the header says 1 bonds but the file has no Bonds section"},
        MalformedCase{"NonzeroAngleCount", with_line(2, "1 angles"), 2, 1,
                      "'1 angles' is not supported: macromd reads atoms and bonds"},
        MalformedCase{"AtomTypeAboveCount", with_line(17, "2 3 0.4 0.5 0.6"), 17, 3,
                      "atom type 3 is outside 1..2"},
        MalformedCase{"AtomTypeZero", with_line(16, "1 0 0.1 0.2 0.3"), 16, 3,
                      "atom type 0 is outside 1..2"},
        MalformedCase{"MassTypeAboveCount", with_line(12, "3 2.0"), 12, 1,
                      "atom type 3 is outside 1..2"},
        MalformedCase{"DuplicateAtomId", with_line(17, "1 2 0.4 0.5 0.6"), 17, 1,
                      "atom id 1 appears twice in the Atoms section (first on line 16)"},
        MalformedCase{"NonPositiveAtomId", with_line(17, "0 2 0.4 0.5 0.6"), 17, 1,
                      "atom id 0 must be positive"},
        MalformedCase{"TooFewAtomLines", with_line(17, ""), 19, -1,
                      "has 1 of the 2 data lines expected for 2 atoms before 'Velocities'"},
        MalformedCase{"TooManyAtomLines", with_line(18, "3 1 0.7 0.8 0.9"), 18, -1,
                      "the Atoms section has more than the 2 lines expected for 2 atoms"},
        MalformedCase{"TooFewVelocityLinesAtEndOfFile", with_line(22, ""), 22, -1,
                      "the file ends after 1 of the 2 data lines expected in the Velocities"},
        MalformedCase{"TooManyVelocityLines", kValid + std::string("3 1.0 1.0 1.0\n"), 23, -1,
                      "the Velocities section has more than the 2 lines"},
        MalformedCase{"TooManyMassLines", with_line(13, "2 3.0"), 13, -1,
                      "the Masses section has more than the 2 lines expected for 2 atom types"},
        MalformedCase{"EmptyMassesSection", with_lines({{11, ""}, {12, ""}}), 14, -1,
                      "the Masses section (line 9) has 0 of the 2 data lines"},
        MalformedCase{"DuplicateMassType", with_line(12, "1 2.0"), 12, 1,
                      "mass of atom type 1 is given twice (first on line 11)"},
        MalformedCase{"ZeroMass", with_line(12, "2 0"), 12, 3, "must be positive"},
        MalformedCase{"VelocityForUnknownAtom", with_line(22, "9 1.0 1.0 1.0"), 22, 1,
                      "Velocities line for atom id 9, which is not in the Atoms section"},
        MalformedCase{"DuplicateVelocityId", with_line(22, "1 1.0 1.0 1.0"), 22, 1,
                      "Velocities give atom id 1 twice (first on line 21)"},
        MalformedCase{"AtomLineWithSixColumns", with_line(16, "1 1 0.1 0.2 0.3 0"), 16, -1,
                      "Atoms line has 6 columns"},
        MalformedCase{"VelocityLineWithThreeColumns", with_line(21, "1 0.0 0.0"), 21, -1,
                      "Velocities line has 3 columns, expected 4"},
        MalformedCase{"MassLineWithThreeColumns", with_line(11, "1 1.0 7"), 11, -1,
                      "Masses line has 3 columns, expected 2"},
        MalformedCase{"NonNumericCoordinate", with_line(16, "1 1 0.1 abc 0.3"), 16, 9,
                      "expected a number for y, got 'abc'"},
        MalformedCase{"NonNumericVelocity", with_line(22, "2 1.0 1.0 fast"), 22, 11,
                      "expected a number for vz, got 'fast'"},
        MalformedCase{"NonIntegerImageFlag", with_line(16, "1 1 0.1 0.2 0.3 0 0.5 0"), 16, 19,
                      "expected an integer image flag iy, got '0.5'"},
        MalformedCase{"NonFiniteCoordinate", with_line(16, "1 1 0.1 0.2 nan"), 16, 13,
                      "z must be finite"},
        MalformedCase{"KeywordBeforeCountInHeader", with_line(2, "atoms 2"), 2, 1,
                      "unknown section or header line 'atoms 2'"},
        MalformedCase{"UnknownSection", with_line(19, "Velocitys"), 19, 1,
                      "unknown section 'Velocitys'"},
        MalformedCase{"BondsSectionWithoutBondCount", with_line(19, "Bonds"), 19, 1,
                      "a Bonds section, but the header declares no bonds"},
        MalformedCase{"UnsupportedAnglesSection", with_line(19, "Angles"), 19, 1,
                      "section 'Angles' is not supported"},
        MalformedCase{"SecondAtomsSection", with_line(19, "Atoms"), 19, -1,
                      "second Atoms section (the first starts on line 14)"},
        MalformedCase{"UnsupportedAtomsStyle", with_line(14, "Atoms # sphere"), 14, 9,
                      "Atoms section style 'sphere' is not supported"},
        MalformedCase{"FullStyleLineWithAtomicColumns", with_line(14, "Atoms # full"), 16, -1,
                      "Atoms line has 5 columns, expected 7 (id molecule type charge x y z)"},
        MalformedCase{"BondToMissingAtom", bonded_with_line(28, "2 1 2 9"), 28, 7,
                      "bond 2 joins atom 9, which is not in the Atoms section"},
        MalformedCase{"MoreBondsThanHeaderSays", bonded_with_line(28, "2 1 2 3\n3 1 1 3"), 29, -1,
                      "the Bonds section has more than the 2 lines expected for 2 bonds"},
        MalformedCase{"FewerBondsThanHeaderSays", bonded_with_line(4, "3 bonds"), 28, -1,
                      "the file ends after 2 of the 3 data lines expected in the Bonds section"},
        MalformedCase{"BondTypeOutsideHeader", bonded_with_line(27, "1 2 1 2"), 27, 3,
                      "bond type 2 is outside 1..1"},
        MalformedCase{"BondToItself", bonded_with_line(27, "1 1 2 2"), 27, 7,
                      "bond 1 joins atom 2 to itself"},
        MalformedCase{"BondCoeffsOfAnotherStyle", bonded_with_line(15, "Bond Coeffs # fene"), 15,
                      15, "Bond Coeffs of bond style 'fene' are not supported"},
        MalformedCase{"BondsInAtomicStyle", bonded_with_line(19, "Atoms # atomic"), 21, -1,
                      "Atoms line has 9 columns, expected 5"},
        MalformedCase{"AtomCountWithoutAtomsSection",
                      std::string(kValid).substr(0, std::string(kValid).find("Atoms # atomic")), 3,
                      -1, "the header says 2 atoms but the file has no Atoms section"}),
    [](const ::testing::TestParamInfo<MalformedCase>& info) { return info.param.name; });

// ---------------------------------------------------------------------------------------------
// Files exchanged with the real LAMMPS binary.

TEST(LammpsData, ReadsFileWrittenByLammps) {
  const std::string lmp = find_lmp();
  if (lmp.empty()) FAIL() << kInstallLammps;
  const TempDir dir;
  // 2x2x2 fcc cells at reduced density 0.8442: 32 atoms in a cube of side 2 (4/0.8442)^(1/3).
  const int status = run_lammps(lmp, dir,
                                "units lj\n"
                                "atom_style atomic\n"
                                "lattice fcc 0.8442\n"
                                "region box block 0 2 0 2 0 2\n"
                                "create_box 2 box\n"
                                "create_atoms 1 box\n"
                                "mass 1 1.0\n"
                                "mass 2 2.0\n"
                                "set type 1 type/fraction 2 0.5 12345\n"
                                "velocity all create 1.0 4928459 loop geom\n"
                                "write_data file.data\n");
  ASSERT_EQ(status, 0) << "lmp failed in " << dir.path();
  const LammpsData d = read_lammps_data(dir.file("file.data"));

  EXPECT_NE(d.title.find("LAMMPS data file"), std::string::npos) << d.title;
  ASSERT_EQ(d.atoms.size(), 32u);
  const double side = 2.0 * std::cbrt(4.0 / 0.8442);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(d.lo[k], 0.0);
    EXPECT_NEAR(d.hi[k], side, 1e-12);
  }
  EXPECT_EQ(d.n_types, 2);
  EXPECT_EQ(d.masses, (std::vector<double>{1.0, 2.0}));
  ASSERT_EQ(d.velocities.size(), 32u);

  std::map<std::int64_t, int> ids;
  int n_type2 = 0;
  for (const LammpsAtom& a : d.atoms) {
    ++ids[a.id];
    n_type2 += a.type == 2;
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(a.x[k], d.lo[k]);
      EXPECT_LT(a.x[k], d.hi[k]);
    }
  }
  EXPECT_EQ(ids.size(), 32u);
  EXPECT_EQ(ids.begin()->first, 1);
  EXPECT_EQ(ids.rbegin()->first, 32);
  EXPECT_GT(n_type2, 0);
  EXPECT_LT(n_type2, 32);

  // `velocity create` removes the net momentum and scales to T = 1 with 3N - 3 degrees of
  // freedom (k_B = 1): sum m v = 0 and sum m v^2 = 3N - 3. Both hold only if each velocity is
  // paired with the right atom, since the masses differ.
  std::array<double, 3> momentum{};
  double twice_kinetic = 0.0;
  for (std::size_t i = 0; i < d.atoms.size(); ++i) {
    const double m = d.masses[static_cast<std::size_t>(d.atoms[i].type - 1)];
    for (int k = 0; k < 3; ++k) {
      momentum[k] += m * d.velocities[i][k];
      twice_kinetic += m * d.velocities[i][k] * d.velocities[i][k];
    }
  }
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(momentum[k], 0.0, 1e-12);
  EXPECT_NEAR(twice_kinetic, 3.0 * 32 - 3.0, 1e-10);
}

TEST(LammpsData, LammpsReadsBackExactlyWhatWeWrite) {
  const std::string lmp = find_lmp();
  if (lmp.empty()) FAIL() << kInstallLammps;
  const TempDir dir;

  // Positions strictly inside the box, so that LAMMPS does not wrap them into it.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.01, 0.99);
  LammpsData ours;
  ours.title = "written by macromd";
  ours.lo = {-1.5, 0.0, 0.25};
  ours.hi = {2.5, 3.0, 4.0};
  ours.n_types = 3;
  ours.masses = {1.5, 3.25, 1.0 / 3.0};
  for (int i = 0; i < 20; ++i) {
    LammpsAtom a{};
    a.id = 3 * i + 7;
    a.type = 1 + i % 3;
    for (int k = 0; k < 3; ++k) a.x[k] = ours.lo[k] + unit(rng) * (ours.hi[k] - ours.lo[k]);
    a.image = {i % 3 - 1, -(i % 2), 2 * (i % 4)};
    ours.atoms.push_back(a);
    ours.velocities.push_back({unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5});
  }
  write_lammps_data(dir.file("ours.data"), ours);

  // A pair style makes LAMMPS write a "Pair Coeffs" section, which the reader must skip.
  const int status = run_lammps(lmp, dir,
                                "units lj\n"
                                "atom_style atomic\n"
                                "read_data ours.data\n"
                                "pair_style lj/cut 1.0\n"
                                "pair_coeff * * 1.0 1.0\n"
                                "write_data theirs.data\n");
  ASSERT_EQ(status, 0) << "lmp could not read our file in " << dir.path();
  ASSERT_NE(read_text(dir.file("theirs.data")).find("Pair Coeffs"), std::string::npos);
  const LammpsData theirs = read_lammps_data(dir.file("theirs.data"));

  EXPECT_EQ(theirs.n_types, ours.n_types);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(bits(theirs.lo[k]), bits(ours.lo[k]));
    EXPECT_EQ(bits(theirs.hi[k]), bits(ours.hi[k]));
  }
  ASSERT_EQ(theirs.masses.size(), ours.masses.size());
  for (std::size_t t = 0; t < ours.masses.size(); ++t)
    EXPECT_EQ(bits(theirs.masses[t]), bits(ours.masses[t]));
  ASSERT_EQ(theirs.atoms.size(), ours.atoms.size());
  ASSERT_EQ(theirs.velocities.size(), ours.velocities.size());
  std::map<std::int64_t, std::size_t> where;  // LAMMPS may reorder atoms
  for (std::size_t i = 0; i < theirs.atoms.size(); ++i) where[theirs.atoms[i].id] = i;
  for (std::size_t i = 0; i < ours.atoms.size(); ++i) {
    SCOPED_TRACE(fmt::format("atom id {}", ours.atoms[i].id));
    ASSERT_TRUE(where.contains(ours.atoms[i].id));
    const std::size_t j = where[ours.atoms[i].id];
    EXPECT_EQ(theirs.atoms[j].type, ours.atoms[i].type);
    EXPECT_EQ(theirs.atoms[j].image, ours.atoms[i].image);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(bits(theirs.atoms[j].x[k]), bits(ours.atoms[i].x[k]));
      EXPECT_EQ(bits(theirs.velocities[j][k]), bits(ours.velocities[i][k]));
    }
  }
}

}  // namespace
}  // namespace macromd
