// What a scenario takes from its imported files when it is loaded (io/import_resolution, registered
// with scenario/parse): the box from a LAMMPS data file or an extended XYZ Lattice, masses from the
// file or a warning at the Masses line that differs, and which atoms import.types / import.ids
// select.
#include "macromd/io/import_resolution.hpp"

#include <gtest/gtest.h>

#include <string>

#include "macromd/scenario/parse.hpp"

namespace macromd {
namespace {

const std::string kData = MACROMD_TEST_DATA;

Scenario parse(const std::string& body, const std::string& box = "[box]\nfrom = \"imported\"\n") {
  const std::string text = "[simulation]\ndimension = 2\n\n[[stage]]\nsteps = 10\n\n" + box +
                           "\n[[species]]\nname = \"a\"\nmass = 2.0\n\n[[species]]\nname = "
                           "\"b\"\n\n[[body]]\nname = \"imported\"\n" +
                           body;
  return parse_scenario(text, "test.toml", kData);
}

TEST(ImportResolution, BoxFromALammpsDataFile) {
  const Scenario s = parse("import = { format = \"lammps-data\", file = \"data/start.data\" }\n");
  EXPECT_EQ(s.box.lo, (std::vector<double>{0.0, 0.0}));
  EXPECT_EQ(s.box.hi, (std::vector<double>{10.0, 10.0}));
  // The resolved scenario writes the bounds taken and reads back to the same box.
  const Scenario again = parse_scenario(to_resolved_toml(s), "resolved.toml", kData);
  EXPECT_EQ(again.box.hi, s.box.hi);
}

TEST(ImportResolution, BoxFromAnExtxyzLatticeStartsAtItsOrigin) {
  const Scenario s = parse(
      "import = { format = \"extxyz\", file = \"data/lattice.extxyz\", species_map = { \"a\" = "
      "\"a\" } }\n");
  EXPECT_EQ(s.box.lo, (std::vector<double>{-2.0, 1.0}));
  EXPECT_EQ(s.box.hi, (std::vector<double>{10.0, 9.0}));
}

TEST(ImportResolution, WrittenBoundsAlongOpenAxesMayHoldTheFile) {
  const Scenario s = parse("import = { format = \"lammps-data\", file = \"data/start.data\" }\n",
                           "[box]\nfrom = \"imported\"\nlo = [0, -5]\nhi = [10, 15]\n"
                           "boundary = [\"periodic\", \"open\"]\n");
  EXPECT_EQ(s.box.lo, (std::vector<double>{0.0, -5.0}));
  EXPECT_THROW(parse("import = { format = \"lammps-data\", file = \"data/start.data\" }\n",
                     "[box]\nfrom = \"imported\"\nlo = [0, 1]\nhi = [10, 15]\n"
                     "boundary = [\"periodic\", \"open\"]\n"),
               InputError);
}

TEST(ImportResolution, SpeciesMassesWarnAtTheMassesLineThatDiffers) {
  const Scenario s = parse("import = { format = \"lammps-data\", file = \"data/start.data\" }\n",
                           "[box]\nhi = [10, 10]\n");
  ASSERT_EQ(s.warnings.size(), 1u);  // type 1 -> a (2.0 vs the file's 1.0); type 2 -> b agrees
  EXPECT_NE(s.warnings[0].find("data/start.data:12: warning: type 1 has mass 1 in the file, but "
                               "species 'a' (body 'imported') weighs 2"),
            std::string::npos)
      << s.warnings[0];
  EXPECT_EQ(s.species[0].mass, 2.0);
}

TEST(ImportResolution, FileMassesBecomeTheSpeciesMasses) {
  const Scenario s = parse(
      "import = { format = \"lammps-data\", file = \"data/start.data\", masses = \"file\" }\n",
      "[box]\nhi = [10, 10]\n");
  EXPECT_TRUE(s.warnings.empty());
  EXPECT_EQ(s.species[0].mass, 1.0);
}

TEST(ImportResolution, TypesAndIdRangesSelectAtoms) {
  ImportSpec spec;
  spec.types = {2, 3};
  spec.ids = {{1, 10}, {20, 20}};
  EXPECT_TRUE(import_selects(spec, LammpsAtom{5, 2, {}, {}}));
  EXPECT_TRUE(import_selects(spec, LammpsAtom{20, 3, {}, {}}));
  EXPECT_FALSE(import_selects(spec, LammpsAtom{5, 1, {}, {}}));   // type not listed
  EXPECT_FALSE(import_selects(spec, LammpsAtom{11, 2, {}, {}}));  // id outside the ranges
  EXPECT_TRUE(import_selects(ImportSpec{}, LammpsAtom{99, 7, {}, {}}));
}

}  // namespace
}  // namespace macromd
