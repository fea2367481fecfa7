// The [units] section: both styles read, defaults and the body chosen, and the resolved
// scenario keeps them (reads back to the same values, resolves to the same text).
#include <gtest/gtest.h>

#include "macromd/scenario/parse.hpp"

namespace macromd {
namespace {

const std::string kBase = R"([simulation]
dimension = 2
[[stage]]
steps = 10
[box]
hi = [40.0, 40.0]
[[species]]
name = "metal"
[[body]]
name = "tool"
species = "metal"
role = "tool"
velocity = [0.0, -1.0]
shape = { type = "rectangle", lo = [0.0, 30.0], hi = [10.0, 32.0] }
lattice = { type = "hex", spacing = 1.12 }
[[body]]
name = "slab"
species = "metal"
shape = { type = "rectangle", lo = [0.0, 0.0], hi = [20.0, 10.0] }
lattice = { type = "hex", density = 0.9 }
)";

Scenario parse(const std::string& units) { return parse_scenario(kBase + units, "s.toml", "."); }

TEST(UnitsSection, MacroscopicStyleDefaultsToTheFirstFreeShapeBody) {
  const Scenario s = parse("[units]\nsize = [0.2, 0.1]\ndensity = 2700\nyoungs_modulus = 70e9\n");
  ASSERT_TRUE(s.units);
  EXPECT_FALSE(s.units->direct());
  EXPECT_EQ(s.units->body, "slab");  // the tool is not free
  EXPECT_EQ(s.units->size, (std::vector<double>{0.2, 0.1}));
  EXPECT_DOUBLE_EQ(*s.units->youngs_modulus, 70e9);
  EXPECT_FALSE(s.units->sound_speed);
  EXPECT_FALSE(s.units->thickness);
}

TEST(UnitsSection, ResolvedScenarioKeepsTheUnits) {
  for (const std::string units :
       {"[units]\nsigma = 1e-3\nepsilon = 2\nmass = 0.5\nthickness = 0.01\n",
        "[units]\nbody = \"slab\"\nspacing = 2.5e-4\ndensity = 2700.0\nsound_speed = 6420\n",
        "[units]\nsize = 0.1\ndensity = 2700.0\nsound_speed = 6420\n"}) {
    const Scenario first = parse(units);
    const std::string text = to_resolved_toml(first);
    const Scenario again = parse_scenario(text, "resolved.toml", ".");
    ASSERT_TRUE(again.units) << text;
    EXPECT_EQ(again.units->sigma, first.units->sigma);
    EXPECT_EQ(again.units->epsilon, first.units->epsilon);
    EXPECT_EQ(again.units->mass, first.units->mass);
    EXPECT_EQ(again.units->thickness, first.units->thickness);
    EXPECT_EQ(again.units->body, first.units->body);
    EXPECT_EQ(again.units->size, first.units->size);
    EXPECT_EQ(again.units->spacing, first.units->spacing);
    EXPECT_EQ(again.units->density, first.units->density);
    EXPECT_EQ(again.units->sound_speed, first.units->sound_speed);
    EXPECT_EQ(to_resolved_toml(again), text);
  }
  EXPECT_EQ(to_resolved_toml(parse("")).find("[units]"), std::string::npos);
}

TEST(UnitsSection, OverridesReachIt) {
  const Scenario s =
      parse_scenario(kBase + "[units]\nsize = 0.1\ndensity = 2700\nsound_speed = 6420\n", "s.toml",
                     ".", {{"units.sound_speed", "3000.0"}});
  EXPECT_DOUBLE_EQ(*s.units->sound_speed, 3000.0);
}

}  // namespace
}  // namespace macromd
