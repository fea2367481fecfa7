// Building models from scenarios: what the bodies become, and the bad input that only shows
// once particles exist. Each file in bad_scenarios/ starts with `# expect: TEXT`, and loading,
// building and preparing it must throw an InputError whose `file:line:column: message`
// contains TEXT.
#include "macromd/setup/build_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "macromd/scenario/parse.hpp"

namespace macromd {
namespace {

namespace fs = std::filesystem;

const fs::path kBad = fs::path(MACROMD_TEST_DATA) / "bad_scenarios";

template <int D>
void build_and_prepare(const Scenario& scenario) {
  Model<D> model = build_model<D>(scenario);
  Simulation<D> sim(std::move(model.system), std::move(model.forces), model.settings);
  prepare_from_scenario(sim, scenario);
}

std::string error_of(const fs::path& file) {
  try {
    const Scenario scenario = load_scenario(file.string());
    if (scenario.simulation.dimension == 3)
      build_and_prepare<3>(scenario);
    else
      build_and_prepare<2>(scenario);
  } catch (const InputError& e) {
    return e.formatted();
  }
  return "(no error)";
}

class BadScenario : public ::testing::TestWithParam<std::string> {};

TEST_P(BadScenario, FailsWithPositionedMessage) {
  const fs::path file = kBad / GetParam();
  std::ifstream in(file);
  std::string first;
  std::getline(in, first);
  const std::string prefix = "# expect: ";
  ASSERT_EQ(first.rfind(prefix, 0), 0u) << file << " lacks an expect line";
  const std::string expected = first.substr(prefix.size());
  const std::string message = error_of(file);
  EXPECT_NE(message.find(expected), std::string::npos)
      << "expected: " << expected << "\n     got: " << message;
}

std::vector<std::string> bad_files() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(kBad))
    if (e.path().extension() == ".toml") names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

INSTANTIATE_TEST_SUITE_P(Files, BadScenario, ::testing::ValuesIn(bad_files()),
                         [](const auto& info) {
                           std::string name = info.param.substr(0, info.param.size() - 5);
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

Scenario parse(const std::string& text) {
  return parse_scenario(text, "test.toml", fs::temp_directory_path().string());
}

TEST(BuildModel, BodiesBecomeGroupsWithTheirMotionRules) {
  const Scenario s = parse(R"(
[simulation]
dimension = 2
[[stage]]
steps = 1
[box]
hi = [40.0, 40.0]
boundary = "reflecting"
[[species]]
name = "a"
[[species]]
name = "b"
mass = 3.0
[[body]]
name = "base"
species = "b"
role = "fixed"
shape = { type = "rectangle", lo = [0.0, 0.0], hi = [40.0, 3.0] }
lattice = { type = "square", spacing = 1.0 }
[[body]]
name = "slab"
species = "a"
velocity = [0.5, 0.0]
shape = { type = "rectangle", lo = [0.0, 4.0], hi = [40.0, 10.0] }
lattice = { type = "square", spacing = 1.0 }
[[body]]
name = "tool"
species = "b"
role = "tool"
velocity = [0.0, -1.0]
start = 1.0
stop = 2.0
shape = { type = "rectangle", lo = [10.0, 20.0], hi = [20.0, 22.0] }
lattice = { type = "square", spacing = 1.0 }
)");
  const Model<2> m = build_model<2>(s);
  ASSERT_EQ(m.bodies.size(), 3u);
  EXPECT_EQ(m.bodies[0].particles, 120u);  // 40 x 3
  EXPECT_EQ(m.bodies[1].particles, 240u);  // 40 x 6
  EXPECT_EQ(m.bodies[2].particles, 20u);   // 10 x 2
  ASSERT_EQ(m.system.groups.size(), 3u);
  EXPECT_EQ(m.system.groups[0].motion, Motion::kFixed);
  EXPECT_EQ(m.system.groups[1].motion, Motion::kFree);
  EXPECT_EQ(m.system.groups[2].motion, Motion::kKinematic);
  EXPECT_EQ(m.system.groups[2].velocity[1], -1.0);
  EXPECT_EQ(m.system.groups[2].start_time, 1.0);
  EXPECT_EQ(m.system.groups[2].stop_time, 2.0);
  const auto& p = m.system.particles;
  for (std::size_t i = 0; i < p.n_local(); ++i) {
    const double expected_vx = p.group[i] == 1 ? 0.5 : 0.0;  // the tool waits for t = 1
    EXPECT_EQ(p.v[0][i], expected_vx) << "particle " << p.id[i];
    EXPECT_EQ(p.v[1][i], 0.0) << "particle " << p.id[i];
    EXPECT_EQ(p.species[i], p.group[i] == 1 ? 0 : 1);
  }
  EXPECT_EQ(m.system.pairs.mass(1), 3.0);
}

TEST(BuildModel, AllowedOverlapCarvesTheLaterBody) {
  const Scenario s = parse(R"(
[simulation]
dimension = 2
[[stage]]
steps = 1
[box]
hi = [40.0, 40.0]
[[species]]
name = "a"
[[body]]
name = "plate"
species = "a"
shape = { type = "rectangle", lo = [0.0, 0.0], hi = [20.0, 10.0] }
lattice = { type = "square", spacing = 1.0 }
[[body]]
name = "wide"
species = "a"
allow_overlap = true
shape = { type = "rectangle", lo = [0.0, 0.0], hi = [30.0, 10.0] }
lattice = { type = "square", spacing = 1.0 }
)");
  const Model<2> m = build_model<2>(s);
  EXPECT_EQ(m.bodies[0].particles, 200u);
  EXPECT_EQ(m.bodies[1].particles, 100u);  // only x in [20, 30) is left
}

TEST(BuildModel, PairOverridesKeepMixedDefaultsForWhatTheyDoNotSet) {
  const Scenario s = parse(R"(
[simulation]
dimension = 3
cutoff = 3.0
[[stage]]
steps = 1
[box]
hi = [20.0, 20.0, 20.0]
[[species]]
name = "a"
epsilon = 1.0
sigma = 1.0
[[species]]
name = "b"
epsilon = 4.0
sigma = 2.0
[[pair]]
species = ["a", "b"]
epsilon = 0.5
[[body]]
name = "cube"
species = "a"
shape = { type = "box", lo = [2.0, 2.0, 2.0], hi = [6.0, 6.0, 6.0] }
lattice = { type = "fcc", density = 0.8 }
)");
  const Model<3> m = build_model<3>(s);
  const PairParams& ab = m.system.pairs(0, 1);
  EXPECT_EQ(ab.epsilon, 0.5);
  EXPECT_EQ(ab.sigma, 1.5);   // Lorentz mixing
  EXPECT_EQ(ab.cutoff, 4.5);  // 3 sigma_ab
  EXPECT_EQ(m.system.pairs(1, 1).epsilon, 4.0);
  EXPECT_EQ(m.system.pairs(1, 1).cutoff, 6.0);
}

// Two square-lattice plates 2.1 apart, the lower one with bonds; the lattice closes across the
// periodic x faces (39.6 = 36 x 1.1).
const char* kPlates = R"(
[simulation]
dimension = 2
[[stage]]
steps = 1
[box]
hi = [39.6, 40.0]
boundary = ["periodic", "reflecting"]
[[species]]
name = "a"
[[species]]
name = "b"
mass = 2.0
[[body]]
name = "sheet"
species = "a"
shape = { type = "rectangle", lo = [0.0, 10.0], hi = [39.6, 13.0] }
lattice = { type = "square", spacing = 1.1 }
bonds = { factor = 1.5, stiffness = 30.0, damping = 0.2, break_strain = 0.3, exclude_lj = false }
[[body]]
name = "top"
species = "b"
shape = { type = "rectangle", lo = [0.0, 14.3], hi = [39.6, 16.0] }
lattice = { type = "square", spacing = 1.1 }
)";

TEST(BuildModel, BondsJoinTheLatticeNeighboursOfTheirOwnBodyAcrossPeriodicFaces) {
  const Model<2> m = build_model<2>(parse(kPlates));
  ASSERT_EQ(m.bodies.size(), 2u);
  EXPECT_EQ(m.bodies[0].particles, 36u * 3);
  // Rows (36 x 3, closed through the x faces), columns (36 x 2) and both diagonals of each of
  // the 36 x 2 cells.
  EXPECT_EQ(m.bodies[0].bonds, 36u * 3 + 36u * 2 + 2u * 36 * 2);
  EXPECT_EQ(m.bodies[1].bonds, 0u);
  ASSERT_EQ(m.system.bonds.size(), m.bodies[0].bonds);
  for (const Bond& b : m.system.bonds) {
    EXPECT_LE(b.b, static_cast<std::int64_t>(m.bodies[0].particles));  // ids of the sheet
    EXPECT_LT(b.a, b.b);
    EXPECT_TRUE(std::abs(b.rest_length - 1.1) < 1e-12 ||
                std::abs(b.rest_length - 1.1 * std::sqrt(2.0)) < 1e-12)
        << b.rest_length;
    EXPECT_EQ(b.stiffness, 30.0);
    EXPECT_EQ(b.damping, 0.2);
    EXPECT_EQ(b.break_strain, 0.3);
    EXPECT_FALSE(b.exclude_lj);
    EXPECT_FALSE(b.broken);
  }
  EXPECT_EQ(m.system.particles.n_local(), 36u * 3 + 36u * 2);
  // The pair loop, then the springs; no field was asked for.
  ASSERT_EQ(m.forces.terms().size(), 2u);
  EXPECT_EQ(m.forces.terms()[0]->name(), "pair");
  EXPECT_EQ(m.forces.terms()[1]->name(), "bonds");
}

// bonds.join: the top plate (three rows, 1.1 above the sheet's top row) is bonded within itself
// and to the sheet: straight down (1.1) and both diagonals (1.56 < reach 1.65) per particle.
TEST(BuildModel, JoinedBodiesAreBondedAcrossTheirInterface) {
  std::string text = kPlates;
  text.replace(text.find("lo = [0.0, 14.3]"), 16, "lo = [0.0, 13.3]");
  text += "bonds = { factor = 1.5, stiffness = 10.0, join = [\"sheet\"] }\n";
  const Model<2> m = build_model<2>(parse(text));
  EXPECT_EQ(m.bodies[1].particles, 36u * 3);
  EXPECT_EQ(m.bodies[1].bonds, (36u * 3 + 36u * 2 + 2u * 36 * 2) + 36u * 3);
  std::size_t across = 0;
  for (const Bond& b : m.system.bonds) {
    const bool a_top = b.a > 108, b_top = b.b > 108;
    if (a_top != b_top) {
      ++across;
      EXPECT_EQ(b.stiffness, 10.0);
    }
  }
  EXPECT_EQ(across, 36u * 3);
  // Joining a body that is out of reach is refused.
  std::string far = kPlates;
  far += "bonds = { factor = 1.5, stiffness = 10.0, join = [\"sheet\"] }\n";
  try {
    (void)build_model<2>(parse(far));
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("body 'top' joins body 'sheet', but no particle"),
              std::string::npos)
        << e.what();
  }
}

TEST(BuildModel, BondsStopAtANonPeriodicFace) {
  std::string text = kPlates;
  text.replace(text.find("[\"periodic\", \"reflecting\"]"), 26, "\"reflecting\"");
  const Model<2> m = build_model<2>(parse(text));
  EXPECT_EQ(m.bodies[0].bonds, 35u * 3 + 36u * 2 + 2u * 35 * 2);
}

TEST(BuildModel, WithoutBondsOrFieldsOnlyThePairTermIsMade) {
  std::string text = kPlates;
  const std::size_t from = text.find("bonds = {");
  text.erase(from, text.find('\n', from) + 1 - from);
  const Model<2> m = build_model<2>(parse(text));
  EXPECT_TRUE(m.system.bonds.empty());
  EXPECT_EQ(m.bodies[0].bonds, 0u);
  ASSERT_EQ(m.forces.terms().size(), 1u);
  EXPECT_EQ(m.forces.terms()[0]->name(), "pair");
}

// Forces at step 0 by particle id.
std::map<std::int64_t, Vec<2>> start_forces(const Scenario& scenario) {
  Model<2> model = build_model<2>(scenario);
  Simulation<2> sim(std::move(model.system), std::move(model.forces), model.settings);
  prepare_from_scenario(sim, scenario);
  std::map<std::int64_t, Vec<2>> f;
  const auto& p = sim.system().particles;
  for (std::size_t i = 0; i < p.n_local(); ++i) f[p.id[i]] = p.force(i);
  return f;
}

TEST(BuildModel, GravityAndDragActOnTheirSelection) {
  const std::string fields = R"(
[[gravity]]
g = [0.0, -1.5]
bodies = ["top"]
[[gravity]]
g = [0.5, 0.0]
species = ["a"]
[[drag]]
gamma = 0.7
)";
  const Model<2> m = build_model<2>(parse(std::string(kPlates) + fields));
  ASSERT_EQ(m.forces.terms().size(), 5u);
  EXPECT_EQ(m.forces.terms()[2]->name(), "gravity");
  EXPECT_EQ(m.forces.terms()[3]->name(), "gravity");
  EXPECT_EQ(m.forces.terms()[4]->name(), "drag");

  const auto without = start_forces(parse(kPlates));
  const auto with = start_forces(parse(std::string(kPlates) + fields));
  ASSERT_EQ(with.size(), without.size());
  const auto sheet = static_cast<std::int64_t>(m.bodies[0].particles);
  for (const auto& [id, f] : with) {
    // At rest: no drag. The sheet (species a, m = 1) gets only the second gravity, the top
    // (species b, m = 2) only the first.
    const Vec<2> expected = id <= sheet ? Vec<2>{{0.5, 0.0}} : Vec<2>{{0.0, -3.0}};
    EXPECT_NEAR(f[0] - without.at(id)[0], expected[0], 1e-12) << id;
    EXPECT_NEAR(f[1] - without.at(id)[1], expected[1], 1e-12) << id;
  }
}

std::string build_error(const std::string& text) {
  try {
    (void)build_model<2>(parse(text));
  } catch (const InputError& e) {
    return e.formatted();
  }
  return "(no error)";
}

TEST(BuildModel, BondsReachingHalfAPeriodicBoxAreRefusedAtTheirFactor) {
  std::string text = kPlates;
  for (const char* hi : {"hi = [39.6, 40.0]", "hi = [39.6, 13.0]", "hi = [39.6, 16.0]"})
    text.replace(text.find(hi), 11, "hi = [6.6,");
  text.replace(text.find("factor = 1.5"), 12, "factor = 3.1");
  const std::string message = build_error(text);
  EXPECT_EQ(message.rfind("test.toml:19:", 0), 0u) << message;  // at bonds.factor
  EXPECT_NE(message.find("bonds of body 'sheet' reach 3.41"), std::string::npos) << message;
  EXPECT_NE(message.find("half the periodic box along x (3.3)"), std::string::npos) << message;
}

TEST(BuildModel, BondsOfABodyOfOneParticleAreRefused) {
  std::string text = kPlates;
  text.replace(text.find("lo = [0.0, 10.0], hi = [39.6, 13.0]"), 35,
               "lo = [0.0, 10.0], hi = [1.0, 11.0]");
  EXPECT_NE(build_error(text).find("body 'sheet' has bonds but a single particle"),
            std::string::npos)
      << build_error(text);
}

}  // namespace
}  // namespace macromd
