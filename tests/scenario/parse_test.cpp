// Valid scenarios read to the values written, with defaults where nothing was written; a few
// errors checked for their exact wording and position (the rest: bad_scenario_test.cpp).
#include "macromd/scenario/parse.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace macromd {
namespace {

const std::string kData = MACROMD_TEST_DATA;

using Vec = std::vector<double>;
using Names = std::vector<std::string>;

// A scenario around `body_and_more`, with the sections every scenario needs before it.
std::string with_basics(const std::string& rest, int dimension = 2) {
  return fmt::format(
      "[simulation]\ndimension = {}\n[[stage]]\nsteps = 10\n[box]\nhi = {}\n"
      "[[species]]\nname = \"metal\"\n{}",
      dimension, dimension == 2 ? "[50, 50]" : "[50, 50, 50]", rest);
}

InputError error_of(const std::string& text) {
  try {
    (void)parse_scenario(text, "s.toml", kData);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return InputError("none");
}

TEST(ParseScenario, CompleteScenarioHasEveryValueAsWritten) {
  const Scenario s = load_scenario(kData + "/complete.toml");
  EXPECT_EQ(s.file, kData + "/complete.toml");

  EXPECT_EQ(s.simulation.name, "squeeze-1.a");
  EXPECT_EQ(s.simulation.dimension, 2);
  EXPECT_EQ(s.simulation.seed, 42u);
  EXPECT_EQ(s.simulation.timestep, 0.002);
  EXPECT_EQ(s.simulation.skin, 0.25);
  EXPECT_EQ(s.simulation.cutoff, 2.0);
  EXPECT_EQ(s.simulation.min_start_distance, 0.6);
  EXPECT_TRUE(s.simulation.allow_close_start);

  ASSERT_EQ(s.stages.size(), 2u);
  EXPECT_EQ(s.stages[0].name, "relax");
  EXPECT_EQ(s.stages[0].steps, 2000);
  EXPECT_FALSE(s.stages[0].time.has_value());
  EXPECT_FALSE(s.stages[0].tools_move);
  EXPECT_EQ(s.stages[0].thermostat_temperature, 0.5);
  EXPECT_EQ(s.stages[0].thermostat_every, 20);
  EXPECT_EQ(s.stages[1].name, "load");
  EXPECT_EQ(s.stages[1].steps, 25000);  // 50 / 0.002
  EXPECT_EQ(s.stages[1].time, 50.0);
  EXPECT_TRUE(s.stages[1].tools_move);
  EXPECT_EQ(s.stages[1].thermostat_every, 0);
  EXPECT_EQ(s.total_steps(), 27000);

  EXPECT_EQ(s.box.lo, (Vec{-10, 0}));
  EXPECT_EQ(s.box.hi, (Vec{100, 60.5}));
  EXPECT_EQ(s.box.boundary, (Names{"periodic", "reflecting"}));

  ASSERT_EQ(s.species.size(), 2u);
  EXPECT_EQ(s.species[0].name, "metal");
  EXPECT_EQ(s.species[0].mass, 2.0);
  EXPECT_EQ(s.species[0].epsilon, 1.5);
  EXPECT_EQ(s.species[0].sigma, 1.1);
  EXPECT_EQ(s.species[1].name, "tool");
  EXPECT_EQ(s.species[1].mass, 1.0);

  ASSERT_EQ(s.pairs.size(), 2u);
  EXPECT_EQ(s.pairs[0].a, "metal");
  EXPECT_EQ(s.pairs[0].b, "tool");
  EXPECT_EQ(s.pairs[0].potential, "lj");
  EXPECT_EQ(s.pairs[0].value("epsilon"), 2.0);
  EXPECT_EQ(s.pairs[0].value("sigma"), 1.05);
  EXPECT_EQ(s.pairs[0].value("cutoff"), 3.0);
  EXPECT_EQ(s.pairs[1].a, "tool");
  EXPECT_EQ(s.pairs[1].b, "tool");
  EXPECT_FALSE(s.pairs[1].value("epsilon").has_value());
  EXPECT_FALSE(s.pairs[1].value("sigma").has_value());
  EXPECT_EQ(s.pairs[1].value("cutoff"), 1.2);

  ASSERT_EQ(s.bodies.size(), 4u);
  const BodySection& slab = s.bodies[0];
  EXPECT_EQ(slab.name, "slab");
  EXPECT_EQ(slab.species, "metal");
  ASSERT_TRUE(slab.shape.has_value());
  EXPECT_EQ(slab.shape->type, "rectangle");
  EXPECT_EQ(slab.shape->lo, (Vec{10, 0}));
  EXPECT_EQ(slab.shape->hi, (Vec{90, 30}));
  ASSERT_TRUE(slab.lattice.has_value());
  EXPECT_EQ(slab.lattice->type, "hex");
  EXPECT_EQ(slab.lattice->spacing, 1.12);
  EXPECT_FALSE(slab.lattice->density.has_value());
  EXPECT_FALSE(slab.lattice->count.has_value());
  EXPECT_EQ(slab.lattice->origin_point, (Vec{10.5, 0.5}));
  EXPECT_EQ(slab.velocity, (Vec{0.1, 0}));
  EXPECT_EQ(slab.temperature, 0.05);
  EXPECT_EQ(slab.role, "free");
  EXPECT_FALSE(slab.allow_overlap);
  EXPECT_FALSE(slab.import.has_value());

  const BodySection& tool = s.bodies[1];
  EXPECT_EQ(tool.name, "tool");
  EXPECT_EQ(tool.role, "tool");
  EXPECT_EQ(tool.velocity, (Vec{0, -0.5}));
  EXPECT_EQ(tool.start, 1.5);
  EXPECT_EQ(tool.stop, 10.0);
  EXPECT_TRUE(tool.allow_overlap);
  ASSERT_TRUE(tool.shape.has_value());
  const ShapeSpec& cut = *tool.shape;
  EXPECT_EQ(cut.type, "difference");
  ASSERT_EQ(cut.parts.size(), 3u);
  EXPECT_EQ(cut.parts[0].type, "union");
  ASSERT_EQ(cut.parts[0].parts.size(), 2u);
  EXPECT_EQ(cut.parts[0].parts[0].type, "disc");
  EXPECT_EQ(cut.parts[0].parts[0].center, (Vec{50, 45}));
  EXPECT_EQ(cut.parts[0].parts[0].radius, 8.0);
  EXPECT_EQ(cut.parts[0].parts[1].type, "polygon");
  EXPECT_EQ(cut.parts[0].parts[1].vertices, (std::vector<Vec>{{40, 50}, {60, 50}, {50, 58}}));
  EXPECT_EQ(cut.parts[1].type, "ring");
  EXPECT_EQ(cut.parts[1].radius, 3.0);
  EXPECT_EQ(cut.parts[1].inner_radius, 1.0);
  EXPECT_EQ(cut.parts[2].type, "half-space");
  EXPECT_EQ(cut.parts[2].point, (Vec{0, 55}));
  EXPECT_EQ(cut.parts[2].normal, (Vec{0, -1}));
  EXPECT_EQ(tool.lattice->type, "random");
  EXPECT_EQ(tool.lattice->count, 500);
  EXPECT_EQ(tool.lattice->min_distance, 0.9);

  const BodySection& imported = s.bodies[2];
  EXPECT_EQ(imported.name, "body3");
  EXPECT_EQ(imported.role, "fixed");
  EXPECT_FALSE(imported.shape.has_value());
  ASSERT_TRUE(imported.import.has_value());
  EXPECT_EQ(imported.import->format, "lammps-data");
  EXPECT_EQ(imported.import->file, "data/start.data");
  EXPECT_EQ(imported.import->resolved_file,
            std::filesystem::absolute(kData + "/data/start.data").lexically_normal().string());
  EXPECT_EQ(imported.import->species_map,
            (std::map<std::string, std::string>{{"1", "metal"}, {"2", "tool"}}));
  EXPECT_FALSE(imported.import->velocities);
  EXPECT_EQ(imported.import->types, (std::vector<int>{1, 2}));
  EXPECT_EQ(imported.import->ids,
            (std::vector<std::pair<std::int64_t, std::int64_t>>{{1, 1}, {2, 2}}));
  EXPECT_EQ(imported.import->masses, "species");

  EXPECT_EQ(s.bodies[3].name, "body4");
  EXPECT_EQ(s.bodies[3].lattice->type, "square");
  EXPECT_EQ(s.bodies[3].lattice->density, 0.9);

  ASSERT_TRUE(s.bodies[3].bonds.has_value());
  const BondSpec& bonds = *s.bodies[3].bonds;
  EXPECT_EQ(bonds.factor, 1.3);
  EXPECT_EQ(bonds.stiffness, 50.0);
  EXPECT_EQ(bonds.damping, 0.5);
  EXPECT_EQ(bonds.break_strain, 0.2);
  EXPECT_FALSE(bonds.exclude_lj);
  EXPECT_FALSE(s.bodies[0].bonds.has_value());
  ASSERT_EQ(s.gravity.size(), 2u);
  EXPECT_EQ(s.gravity[0].g, (Vec{0, -0.5}));
  EXPECT_EQ(s.gravity[0].select.species, (Names{"metal"}));
  EXPECT_EQ(s.gravity[0].select.bodies, (Names{"slab", "body4"}));
  EXPECT_EQ(s.gravity[1].g, (Vec{0.1, 0}));
  EXPECT_TRUE(s.gravity[1].select.species.empty());
  EXPECT_TRUE(s.gravity[1].select.bodies.empty());
  ASSERT_EQ(s.drag.size(), 1u);
  EXPECT_EQ(s.drag[0].gamma, 0.25);
  EXPECT_EQ(s.drag[0].select.bodies, (Names{"slab"}));

  EXPECT_EQ(s.output.thermo, 50);
  EXPECT_EQ(s.output.thermo_norm, "extensive");
  EXPECT_EQ(s.output.thermo_com, "kept");
  EXPECT_EQ(s.output.thermo_bodies, (std::vector<std::string>{"slab", "tool"}));
  EXPECT_EQ(s.output.contact_distance, 1.4);
  EXPECT_TRUE(s.output.fragments);
  ASSERT_EQ(s.output.trajectories.size(), 2u);
  EXPECT_EQ(s.output.trajectories[0].format, "lammps-dump");
  EXPECT_EQ(s.output.trajectories[0].every, 500);
  EXPECT_EQ(s.output.trajectories[0].columns.size(), 11u);
  EXPECT_EQ(s.output.trajectories[1].format, "extxyz");
  EXPECT_EQ(s.output.trajectories[1].columns, (Names{"id", "species", "position", "velocity"}));
  ASSERT_EQ(s.output.images.size(), 2u);
  EXPECT_EQ(s.output.images[0].format, "png");
  EXPECT_EQ(s.output.images[0].every, 1000);
  EXPECT_EQ(s.output.images[0].columns, (Names{"speed"}));
  EXPECT_EQ(s.output.images[0].options, (std::map<std::string, std::string>{
                                            {"colormap", "\"magma\""}, {"size", "[1024, 768]"}}));
  EXPECT_EQ(s.output.images[1].columns, (Names{"species"}));
  EXPECT_EQ(s.output.images[1].options, (std::map<std::string, std::string>{
                                            {"colormap", "\"viridis\""}, {"size", "[800, 600]"}}));
  ASSERT_EQ(s.output.fields.size(), 2u);
  EXPECT_EQ(s.output.fields[0].every, 100);
  EXPECT_EQ(s.output.fields[0].options,
            (std::map<std::string, std::string>{{"name", "'maps'"},
                                                {"cell_size", "2.5"},
                                                {"samples", "10"},
                                                {"min_samples", "20"},
                                                {"fields", "[ 'number_density', 'temperature' ]"},
                                                {"images", "[ 'temperature' ]"}}));
  EXPECT_EQ(s.output.fields[1].every, 200);
  EXPECT_EQ(s.output.fields[1].options,
            (std::map<std::string, std::string>{{"name", "'fields'"},
                                                {"cell_size", "2.0"},
                                                {"samples", "1"},
                                                {"min_samples", "1"},
                                                {"fields", "[ 'all' ]"}}));
  ASSERT_EQ(s.output.profiles.size(), 1u);
  EXPECT_EQ(s.output.profiles[0].options.at("bins"), "25");
  ASSERT_EQ(s.output.probes.size(), 1u);
  EXPECT_EQ(s.output.probes[0].options.at("name"), "'probe'");
}

TEST(ParseScenario, PairsChooseTheirPotentialAndReadBackResolved) {
  const std::string text = with_basics(
      "[[species]]\nname = \"b\"\n[[species]]\nname = \"c\"\n"
      "[[pair]]\nspecies = [\"metal\", \"b\"]\npotential = \"morse\"\n"
      "d0 = 0.9\nalpha = 3.0\nr0 = 1.15\ncutoff = 2.4\n"
      "[[pair]]\nspecies = [\"b\", \"b\"]\npotential = \"mie\"\nn = 10\nm = 5\n"
      "[[pair]]\nspecies = [\"b\", \"c\"]\npotential = \"none\"\n"
      "[[pair]]\nspecies = [\"c\", \"c\"]\npotential = \"wca\"\nepsilon = 0.5\n"
      "[[pair]]\nspecies = [\"metal\", \"metal\"]\ncutoff = 0.9\nallow_short_cutoff = true\n"
      "[[body]]\nspecies = \"metal\"\nshape = { type = \"rectangle\", lo = [0, 0], hi = [5, 5] "
      "}\nlattice = { spacing = 1.0 }\n");
  const Scenario s = parse_scenario(text, "s.toml", kData);
  ASSERT_EQ(s.pairs.size(), 5u);
  EXPECT_EQ(s.pairs[0].potential, "morse");
  EXPECT_EQ(s.pairs[0].parameters,
            (std::vector<std::pair<std::string, double>>{
                {"d0", 0.9}, {"alpha", 3.0}, {"r0", 1.15}, {"cutoff", 2.4}}));
  EXPECT_EQ(s.pairs[1].potential, "mie");
  EXPECT_EQ(s.pairs[1].value("n"), 10.0);
  EXPECT_FALSE(s.pairs[1].value("cutoff").has_value());  // defaults to 2.5 sigma
  EXPECT_EQ(s.pairs[2].potential, "none");
  EXPECT_TRUE(s.pairs[2].parameters.empty());
  EXPECT_EQ(s.pairs[3].potential, "wca");
  EXPECT_TRUE(s.pairs[4].allow_short_cutoff);
  const Scenario again = parse_scenario(to_resolved_toml(s), "resolved.toml", kData);
  ASSERT_EQ(again.pairs.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(again.pairs[i].potential, s.pairs[i].potential);
    EXPECT_EQ(again.pairs[i].parameters, s.pairs[i].parameters);
    EXPECT_EQ(again.pairs[i].allow_short_cutoff, s.pairs[i].allow_short_cutoff);
  }
}

TEST(ParseScenario, OmittedKeysTakeTheirDefaults) {
  const Scenario s = load_scenario(kData + "/minimal.toml");
  EXPECT_EQ(s.simulation.name, "macromd");
  EXPECT_EQ(s.simulation.seed, 1u);
  EXPECT_EQ(s.simulation.timestep, 0.005);
  EXPECT_EQ(s.simulation.skin, 0.3);
  EXPECT_EQ(s.simulation.cutoff, 2.5);
  EXPECT_EQ(s.simulation.min_start_distance, 0.5);
  EXPECT_FALSE(s.simulation.allow_close_start);
  ASSERT_EQ(s.stages.size(), 1u);
  EXPECT_EQ(s.stages[0].name, "stage1");
  EXPECT_TRUE(s.stages[0].tools_move);
  EXPECT_EQ(s.stages[0].thermostat_every, 0);
  EXPECT_EQ(s.box.lo, (Vec{0, 0}));
  EXPECT_EQ(s.box.boundary, (Names{"periodic", "periodic"}));
  EXPECT_EQ(s.species[0].mass, 1.0);
  EXPECT_EQ(s.species[0].epsilon, 1.0);
  EXPECT_EQ(s.species[0].sigma, 1.0);
  EXPECT_TRUE(s.pairs.empty());
  ASSERT_EQ(s.bodies.size(), 1u);
  const BodySection& b = s.bodies[0];
  EXPECT_EQ(b.name, "body1");
  EXPECT_EQ(b.lattice->type, "hex");
  EXPECT_EQ(b.lattice->min_distance, 0.8);
  EXPECT_TRUE(b.lattice->origin_point.empty());
  EXPECT_EQ(b.velocity, (Vec{0, 0}));
  EXPECT_EQ(b.temperature, 0.0);
  EXPECT_EQ(b.role, "free");
  EXPECT_EQ(b.start, 0.0);
  EXPECT_FALSE(b.stop.has_value());
  EXPECT_FALSE(b.allow_overlap);
  EXPECT_FALSE(b.bonds.has_value());
  EXPECT_TRUE(s.gravity.empty());
  EXPECT_TRUE(s.drag.empty());
  EXPECT_EQ(s.output.thermo, 100);
  EXPECT_EQ(s.output.thermo_norm, "per-particle");
  EXPECT_EQ(s.output.thermo_com, "removed");
  EXPECT_EQ(s.output.contact_distance, 1.5);
  EXPECT_FALSE(s.output.fragments);
  EXPECT_TRUE(s.output.trajectories.empty());
  EXPECT_TRUE(s.output.images.empty());
  EXPECT_TRUE(s.output.fields.empty());
}

TEST(ParseScenario, BondsTakeTheirDefaults) {
  const Scenario s = parse_scenario(with_basics(R"(
[[body]]
species = "metal"
shape = { type = "rectangle", lo = [0, 0], hi = [10, 10] }
lattice = { type = "square", spacing = 1.0 }
bonds = { stiffness = 20 }
[[gravity]]
g = [0, -1]
)"),
                                    "s.toml", kData);
  ASSERT_TRUE(s.bodies[0].bonds.has_value());
  EXPECT_EQ(s.bodies[0].bonds->factor, 1.2);
  EXPECT_EQ(s.bodies[0].bonds->stiffness, 20.0);
  EXPECT_EQ(s.bodies[0].bonds->damping, 0.0);
  EXPECT_FALSE(s.bodies[0].bonds->break_strain.has_value());
  EXPECT_TRUE(s.bodies[0].bonds->exclude_lj);
  ASSERT_EQ(s.gravity.size(), 1u);
  EXPECT_EQ(s.gravity[0].g, (Vec{0, -1}));
}

TEST(ParseScenario, ThreeDimensionalShapesAndLattices) {
  const Scenario s = load_scenario(kData + "/complete3d.toml");
  EXPECT_EQ(s.simulation.dimension, 3);
  EXPECT_EQ(s.box.lo, (Vec{0, 0, 0}));
  EXPECT_EQ(s.box.boundary, (Names{"open", "open", "open"}));
  ASSERT_EQ(s.bodies.size(), 4u);
  EXPECT_EQ(s.bodies[0].shape->type, "box");
  EXPECT_EQ(s.bodies[0].shape->hi, (Vec{10, 11, 12}));
  EXPECT_EQ(s.bodies[0].lattice->density, 0.8442);
  EXPECT_EQ(s.bodies[1].shape->type, "sphere");
  EXPECT_EQ(s.bodies[1].lattice->type, "fcc");  // the 3D default
  EXPECT_EQ(s.bodies[2].lattice->type, "bcc");
  EXPECT_EQ(s.bodies[2].shape->normal, (Vec{0, 0, 1}));
  EXPECT_EQ(s.bodies[3].lattice->type, "sc");
  EXPECT_EQ(s.bodies[3].lattice->count, 8);
  EXPECT_EQ(s.bodies[0].velocity, (Vec{0, 0, 0}));
}

TEST(ParseScenario, StageTimeIsRoundedToWholeSteps) {
  const Scenario s = parse_scenario(
      "[simulation]\ndimension = 2\ntimestep = 0.003\n[[stage]]\ntime = 1.0\n[box]\nhi = [9, "
      "9]\n[[species]]\nname = \"a\"\n[[body]]\nspecies = \"a\"\n"
      "shape = { type = \"disc\", center = [4, 4], radius = 2 }\nlattice = { spacing = 1 }\n",
      "s.toml", kData);
  EXPECT_EQ(s.stages[0].steps, 333);  // 1.0 / 0.003 = 333.33
  EXPECT_EQ(s.stages[0].time, 1.0);
}

TEST(ParseScenario, OriginsRememberWhereEachKeyWasWritten) {
  const Scenario s = load_scenario(kData + "/complete.toml");
  const SourcePosition hi = s.box.origin.of("hi");
  EXPECT_EQ(hi.file, kData + "/complete.toml");
  EXPECT_EQ(hi.line, 25);
  EXPECT_EQ(hi.column, 1);
  EXPECT_EQ(s.box.origin.table.line, 23);
  EXPECT_EQ(s.bodies[0].origin.of("shape").line, 50);
  EXPECT_EQ(s.bodies[0].origin.of("role").line, 47);  // not written: the [[body]] header
  EXPECT_EQ(s.bodies[1].shape->parts[1].origin.table.line, 69);
}

TEST(ParseScenario, ErrorsNameTheKeyByItsFullPath) {
  const InputError hi =
      error_of("[simulation]\ndimension = 2\n[[stage]]\nsteps = 1\n[box]\nhi = \"big\"\n");
  EXPECT_EQ(hi.formatted(), "s.toml:6:6: box.hi: expected an array of 2 numbers, got a string");

  const InputError spacing =
      error_of(with_basics("[[body]]\nname = \"slab\"\nspecies = \"metal\"\n"
                           "shape = { type = \"rectangle\", lo = [0, 0], hi = [9, 9] }\n"
                           "lattice = { type = \"hex\", spacing = -1 }\n"));
  EXPECT_EQ(spacing.formatted(), "s.toml:13:37: body 'slab'.lattice.spacing: must be > 0, got -1");

  const InputError typo = error_of("[simulation]\ndimension = 2\ntimestpe = 0.01\n");
  EXPECT_EQ(typo.what(), std::string("unknown key 'timestpe' in [simulation]"));
  EXPECT_EQ(typo.hint(), "did you mean 'timestep'?");
  EXPECT_EQ(typo.where().line, 3);
  EXPECT_EQ(typo.where().column, 1);

  const InputError species = error_of(with_basics(
      "[[body]]\nname = \"slab\"\nspecies = \"metl\"\n"
      "shape = { type = \"rectangle\", lo = [0, 0], hi = [9, 9] }\nlattice = { spacing = 1 }\n"));
  EXPECT_EQ(species.formatted(),
            "s.toml:11:11: body 'slab'.species: unknown species 'metl' (did you mean 'metal'?)");

  const InputError far = error_of(with_basics(
      "[[body]]\nspecies = \"copper\"\n"
      "shape = { type = \"rectangle\", lo = [0, 0], hi = [9, 9] }\nlattice = { spacing = 1 }\n"));
  EXPECT_EQ(far.hint(), "known species: metal");

  const InputError dimension = error_of("[simulation]\ndimension = 4\n");
  EXPECT_EQ(dimension.formatted(), "s.toml:2:13: simulation.dimension: must be 2 or 3, got 4");
}

TEST(ParseScenario, IntegersAreNumbersButNumbersAreNotIntegers) {
  const Scenario s = parse_scenario(with_basics("[[body]]\nspecies = \"metal\"\n"
                                                "shape = { type = \"disc\", center = [5, 5], "
                                                "radius = 3 }\nlattice = { count = 20 }\n"),
                                    "s.toml", kData);
  EXPECT_EQ(s.bodies[0].shape->radius, 3.0);
  const InputError e =
      error_of(with_basics("[[body]]\nspecies = \"metal\"\n"
                           "shape = { type = \"disc\", center = [5, 5], "
                           "radius = 3 }\nlattice = { count = 20.0 }\n"));
  EXPECT_EQ(e.what(), std::string("body 'body1'.lattice.count: expected an integer, got 20"));
  EXPECT_EQ(e.hint(), "write 20");
}

TEST(ParseScenario, CompleteExampleOfTheDocumentationReads) {
  std::ifstream in(std::string(MACROMD_SOURCE_DIR) + "/docs/scenario.md");
  ASSERT_TRUE(in) << "docs/scenario.md not found";
  std::stringstream doc;
  doc << in.rdbuf();
  const std::string text = doc.str();
  const auto section = text.find("## A complete example");
  ASSERT_NE(section, std::string::npos);
  const auto begin = text.find("```toml\n", section);
  ASSERT_NE(begin, std::string::npos);
  const auto end = text.find("```", begin + 8);
  ASSERT_NE(end, std::string::npos);
  const Scenario s = parse_scenario(text.substr(begin + 8, end - begin - 8), "docs", kData);
  EXPECT_EQ(s.simulation.name, "squeeze");
  EXPECT_EQ(s.bodies.size(), 3u);
  EXPECT_EQ(s.stages[1].steps, 20000);
}

TEST(ParseScenario, MissingFileIsAnInputError) {
  try {
    (void)load_scenario("no/such/x.toml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.formatted(), "cannot read scenario 'no/such/x.toml': No such file or directory");
  }
}

}  // namespace
}  // namespace macromd
