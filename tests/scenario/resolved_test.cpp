// to_resolved_toml: parse -> resolved text -> parse gives the same scenario, and resolving that
// again gives the same text byte for byte.
#include <gtest/gtest.h>

#include <string>

#include "macromd/scenario/parse.hpp"
#include "scenario/scenario_equal.hpp"

namespace macromd {
namespace {

const std::string kData = MACROMD_TEST_DATA;

class ResolvedToml : public ::testing::TestWithParam<std::string> {};

TEST_P(ResolvedToml, ReadsBackToTheSameScenario) {
  const Scenario original = load_scenario(kData + "/" + GetParam());
  const std::string text = to_resolved_toml(original);
  // Relative paths in the resolved text would be relative to a different folder: there are none.
  const Scenario again = parse_scenario(text, "scenario.resolved.toml", "/nonexistent");
  expect_same_scenario(original, again);
}

TEST_P(ResolvedToml, IsIdempotent) {
  const std::string first = to_resolved_toml(load_scenario(kData + "/" + GetParam()));
  const std::string second = to_resolved_toml(parse_scenario(first, "resolved.toml", kData));
  EXPECT_EQ(first, second);
}

INSTANTIATE_TEST_SUITE_P(Examples, ResolvedToml,
                         ::testing::Values("complete.toml", "minimal.toml", "complete3d.toml",
                                           "physics_keys.toml"),
                         [](const auto& info) {
                           std::string name = info.param.substr(0, info.param.find('.'));
                           return name;
                         });

TEST(ResolvedTomlText, WritesEveryDefaultAndStagesAsSteps) {
  const std::string text = to_resolved_toml(load_scenario(kData + "/minimal.toml"));
  for (const char* line :
       {"name = \"macromd\"", "seed = 1", "timestep = 0.005", "skin = 0.3", "cutoff = 2.5",
        "min_start_distance = 0.5", "allow_close_start = false", "lo = [0.0, 0.0]",
        "boundary = [\"periodic\", \"periodic\"]", "mass = 1.0", "name = \"stage1\"",
        "steps = 100  # time 0.5", "tools_move = true", "name = \"body1\"", "velocity = [0.0, 0.0]",
        "role = \"free\"", "thermo = 100", "lattice = { type = \"hex\", spacing = 1.0 }"}) {
    EXPECT_NE(text.find(std::string(line) + "\n"), std::string::npos) << line << "\n" << text;
  }
  const std::string timed = to_resolved_toml(load_scenario(kData + "/complete.toml"));
  EXPECT_NE(timed.find("steps = 25000  # time 50\n"), std::string::npos) << timed;
  EXPECT_EQ(timed.find("\ntime ="), std::string::npos);
}

TEST(ResolvedTomlText, FloatsKeepTheirExactValue) {
  const double awkward[] = {0.1, 1.0 / 3.0, 1e-7, 123456789.123456789, 5e-324, 1e300, 2.0};
  for (const double x : awkward) {
    Scenario s = load_scenario(kData + "/minimal.toml");
    s.simulation.timestep = x;
    s.bodies[0].velocity = {x, -x};
    const Scenario back = parse_scenario(to_resolved_toml(s), "r.toml", kData);
    EXPECT_EQ(back.simulation.timestep, x);
    EXPECT_EQ(back.bodies[0].velocity, (std::vector<double>{x, -x}));
  }
}

TEST(ResolvedTomlText, ImportsByAbsolutePath) {
  const Scenario s = load_scenario(kData + "/complete.toml");
  const std::string text = to_resolved_toml(s);
  EXPECT_NE(text.find("file = \"" + s.bodies[2].import->resolved_file + "\""), std::string::npos);
  EXPECT_EQ(s.bodies[2].import->resolved_file.front(), '/');
}

}  // namespace
}  // namespace macromd
