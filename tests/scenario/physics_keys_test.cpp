// The keys of walls, explosions and the Langevin thermostat read into the Scenario as
// docs/scenario.md says, defaults included; and `--set` reaches walls, explosions and the
// unnamed gravity and drag tables.
#include <gtest/gtest.h>

#include <string>

#include "macromd/scenario/parse.hpp"

namespace macromd {
namespace {

const std::string kFile = std::string(MACROMD_TEST_DATA) + "/physics_keys.toml";

Scenario load(const std::vector<std::string>& sets = {}) {
  std::vector<Override> overrides;
  for (const auto& a : sets) overrides.push_back(parse_override(a));
  return load_scenario(kFile, overrides);
}

TEST(PhysicsKeys, WallsReadWithTheirDefaults) {
  const Scenario s = load();
  ASSERT_EQ(s.walls.size(), 3u);
  const WallSection& floor = s.walls[0];
  EXPECT_EQ(floor.name, "floor");
  EXPECT_EQ(floor.axis, 1);
  EXPECT_EQ(floor.position, 1.0);
  EXPECT_EQ(floor.side, "lo");
  EXPECT_EQ(floor.kind, "lj104");
  EXPECT_EQ(floor.epsilon, 2.0);
  EXPECT_EQ(floor.sigma, 0.9);
  EXPECT_EQ(floor.cutoff, 2.0);
  EXPECT_EQ(floor.species, std::vector<std::string>{"metal"});
  const WallSection& piston = s.walls[1];
  EXPECT_EQ(piston.kind, "reflecting");
  EXPECT_EQ(piston.velocity, -0.5);
  EXPECT_EQ(piston.start, 1.0);
  EXPECT_EQ(piston.stop, 20.0);
  const WallSection& third = s.walls[2];
  EXPECT_EQ(third.name, "wall3");
  EXPECT_EQ(third.side, "both");
  EXPECT_EQ(third.epsilon, 1.0);
  EXPECT_FALSE(third.cutoff.has_value());
  EXPECT_EQ(third.velocity, 0.0);
  EXPECT_FALSE(third.stop.has_value());
}

TEST(PhysicsKeys, ExplosionsAndLangevinStageRead) {
  const Scenario s = load();
  ASSERT_EQ(s.explosions.size(), 2u);
  EXPECT_EQ(s.explosions[0].name, "charge");
  EXPECT_EQ(s.explosions[0].mode, "radial");
  EXPECT_EQ(s.explosions[0].center, (std::vector<double>{30, 7})) << "the disc's centre";
  EXPECT_EQ(s.explosions[0].energy, 200.0);
  EXPECT_EQ(s.explosions[1].name, "explosion2");
  EXPECT_EQ(s.explosions[1].mode, "thermal");
  EXPECT_TRUE(s.explosions[1].center.empty());
  EXPECT_EQ(s.stages[0].thermostat_type, "langevin");
  EXPECT_EQ(s.stages[0].thermostat_temperature, 0.3);
  EXPECT_EQ(s.stages[0].thermostat_damping, 0.5);
  EXPECT_EQ(s.stages[0].thermostat_every, 0);
  EXPECT_EQ(s.stages[1].thermostat_type, "");
}

TEST(PhysicsKeys, OverridesReachWallsExplosionsGravityAndDrag) {
  const Scenario s =
      load({"wall.floor.epsilon=2.5", "wall.2.position=38", "wall.wall3.kind=lj104",
            "explosion.charge.energy=10", "explosion.1.time=2", "stage.warm.thermostat.damping=2"});
  EXPECT_EQ(s.walls[0].epsilon, 2.5);
  EXPECT_EQ(s.walls[2].position, 38.0);
  EXPECT_EQ(s.walls[2].kind, "lj104");
  EXPECT_EQ(s.explosions[0].energy, 10.0);
  EXPECT_EQ(s.explosions[1].time, 2.0);
  EXPECT_EQ(s.stages[0].thermostat_damping, 2.0);
}

TEST(PhysicsKeys, OverridesAddressUnnamedGravityAndDragByIndex) {
  const std::string text = R"(
[simulation]
dimension = 2
[[stage]]
steps = 1
[box]
hi = [10, 10]
[[species]]
name = "a"
[[body]]
species = "a"
shape = { type = "rectangle", lo = [0, 0], hi = [10, 10] }
lattice = { spacing = 1.0 }
[[gravity]]
g = [0, -1]
[[drag]]
gamma = 0.1
)";
  const Scenario s =
      parse_scenario(text, "g.toml", ".",
                     {parse_override("gravity.0.g=[0,-2]"), parse_override("drag.0.gamma=3")});
  EXPECT_EQ(s.gravity[0].g, (std::vector<double>{0, -2}));
  EXPECT_EQ(s.drag[0].gamma, 3.0);
  try {
    (void)parse_scenario(text, "g.toml", ".", {parse_override("gravity.1.g=[0,-2]")});
    FAIL() << "a second gravity table that does not exist was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("out of range: there is 1 gravity"), std::string::npos)
        << e.what();
  }
  try {
    (void)parse_scenario(text, "g.toml", ".", {parse_override("wall.floor.epsilon=2")});
    FAIL() << "a wall that does not exist was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no wall named 'floor'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace macromd
