// Building models from scenarios: what the bodies become, and the bad input that only shows
// once particles exist. Each file in bad_scenarios/ starts with `# expect: TEXT`, and loading,
// building and preparing it must throw an InputError whose `file:line:column: message`
// contains TEXT.
#include "macromd/engine/build_model.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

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

}  // namespace
}  // namespace macromd
