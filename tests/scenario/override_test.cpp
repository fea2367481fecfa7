// `--set key.path=value` overrides: applied to the document before validation, addressing
// [[array]] elements by name or index, with errors pointing at the --set argument.
#include <gtest/gtest.h>

#include <string>

#include "macromd/scenario/parse.hpp"

namespace macromd {
namespace {

const std::string kData = MACROMD_TEST_DATA;

using Vec = std::vector<double>;

constexpr const char* kBase = R"(
[simulation]
dimension = 2

[[stage]]
name = "load"
steps = 100

[box]
hi = [100, 60]
boundary = "periodic"

[[species]]
name = "metal"

[[species]]
name = "steel"

[[body]]
name = "slab"
species = "metal"
shape = { type = "rectangle", lo = [10, 0], hi = [90, 30] }
lattice = { type = "hex", spacing = 1.12 }

[[body]]
name = "tool"
species = "steel"
shape = { type = "disc", center = [50, 45], radius = 5 }
lattice = { type = "hex", spacing = 1.0 }
role = "tool"
velocity = [0, -0.2]
)";

Scenario with(std::vector<std::string> arguments) {
  std::vector<Override> overrides;
  for (const auto& a : arguments) overrides.push_back(parse_override(a));
  return parse_scenario(kBase, "base.toml", kData, overrides);
}

InputError error_with(std::vector<std::string> arguments) {
  try {
    (void)with(std::move(arguments));
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError";
  return InputError("none");
}

TEST(ParseOverride, SplitsAtTheFirstEqualsSign) {
  const Override o = parse_override("simulation.name=a=b");
  EXPECT_EQ(o.path, "simulation.name");
  EXPECT_EQ(o.value, "a=b");
  const Override spaced = parse_override(" stage.load.steps = 5 ");
  EXPECT_EQ(spaced.path, "stage.load.steps");
  EXPECT_EQ(spaced.value, "5");
}

TEST(ParseOverride, RejectsMalformedArguments) {
  EXPECT_THROW((void)parse_override("novalue"), InputError);
  EXPECT_THROW((void)parse_override("=5"), InputError);
  EXPECT_THROW((void)parse_override("a..b=5"), InputError);
  EXPECT_THROW((void)parse_override("a.b="), InputError);
  try {
    (void)parse_override("novalue");
  } catch (const InputError& e) {
    EXPECT_EQ(e.formatted(),
              "--set novalue: expected key.path=value (for example "
              "--set body.tool.velocity=[0,-0.5])");
  }
}

TEST(Override, SetsAKeyOfAnElementNamedInThePath) {
  const Scenario s = with({"stage.load.steps=5000", "species.steel.mass=7.8"});
  EXPECT_EQ(s.stages[0].steps, 5000);
  EXPECT_EQ(s.species[1].mass, 7.8);
  EXPECT_EQ(s.species[0].mass, 1.0);
}

TEST(Override, SetsAnArrayValue) {
  const Scenario s = with({"body.tool.velocity=[0, -0.5]"});
  EXPECT_EQ(s.bodies[1].velocity, (Vec{0, -0.5}));
  EXPECT_EQ(s.bodies[1].origin.of("velocity").file, "--set body.tool.velocity");
}

TEST(Override, SetsANestedShapeKey) {
  const Scenario s = with({"body.tool.shape.radius=7.5", "body.slab.lattice.spacing=1.2"});
  EXPECT_EQ(s.bodies[1].shape->radius, 7.5);
  EXPECT_EQ(s.bodies[0].lattice->spacing, 1.2);
}

TEST(Override, BareWordIsTakenAsAString) {
  const Scenario s = with({"box.boundary=open", "simulation.name=run-2"});
  EXPECT_EQ(s.box.boundary, (std::vector<std::string>{"open", "open"}));
  EXPECT_EQ(s.simulation.name, "run-2");
}

TEST(Override, AddressesElementsByIndex) {
  const Scenario s = with({"body.0.temperature=0.1", "box.hi.1=70"});
  EXPECT_EQ(s.bodies[0].temperature, 0.1);
  EXPECT_EQ(s.box.hi, (Vec{100, 70}));
}

TEST(Override, AddsKeysAndTablesThatWereNotWritten) {
  const Scenario s = with({"simulation.seed=7", "output.thermo=10",
                           "body.slab.shape={ type = \"disc\", center = [20, 20], radius = 4 }"});
  EXPECT_EQ(s.simulation.seed, 7u);
  EXPECT_EQ(s.output.thermo, 10);
  EXPECT_EQ(s.bodies[0].shape->type, "disc");
}

TEST(Override, LaterOverridesWin) {
  const Scenario s = with({"stage.load.steps=5", "stage.load.steps=6"});
  EXPECT_EQ(s.stages[0].steps, 6);
}

TEST(Override, UnknownElementListsTheKnownOnes) {
  const InputError e = error_with({"body.nosuch.velocity=[0, 1]"});
  EXPECT_EQ(e.formatted(),
            "--set body.nosuch.velocity: no body named 'nosuch' (bodies: slab, tool)");
  const InputError close = error_with({"body.tol.velocity=[0, 1]"});
  EXPECT_EQ(close.hint(), "did you mean 'tool'? bodies: slab, tool");
  const InputError none = error_with({"pair.x.epsilon=2"});
  EXPECT_EQ(none.formatted(), "--set pair.x.epsilon: no pair named 'x' (there are no pairs)");
  const InputError nested = error_with({"output.trajectory.0.every=5"});
  EXPECT_EQ(nested.formatted(),
            "--set output.trajectory.0.every: no trajectory named '0' (there are no trajectories)");
}

TEST(Override, BadValueErrorPointsAtTheSetArgument) {
  const InputError e = error_with({"body.tool.velocity=[0, \"fast\"]"});
  EXPECT_EQ(e.where().file, "--set body.tool.velocity");
  EXPECT_EQ(e.where().line, 0);
  EXPECT_EQ(e.formatted(),
            "--set body.tool.velocity: body 'tool'.velocity[1]: expected a number, got a string");
  const InputError length = error_with({"body.tool.velocity=[0, 1, 2]"});  // as in the docs
  EXPECT_EQ(length.formatted(),
            "--set body.tool.velocity: body 'tool'.velocity: expected an array of 2 numbers, got "
            "3 values");
  const InputError negative = error_with({"species.metal.mass=-1"});
  EXPECT_EQ(negative.formatted(),
            "--set species.metal.mass: species 'metal'.mass: must be > 0, got -1");
  const InputError syntax = error_with({"body.tool.velocity=[0, 1"});
  EXPECT_EQ(syntax.where().file, "--set body.tool.velocity");
  EXPECT_NE(std::string(syntax.what()).find("not a TOML value"), std::string::npos);
}

TEST(Override, MisspeltKeyIsAnUnknownKey) {
  const InputError e = error_with({"body.tool.velocty=[0, 1]"});
  EXPECT_EQ(e.formatted(),
            "--set body.tool.velocty: unknown key 'velocty' in body 'tool' "
            "(did you mean 'velocity'?)");
}

TEST(Override, PathThroughAValueIsAnError) {
  const InputError e = error_with({"simulation.dimension.x=1"});
  EXPECT_EQ(e.where().file, "--set simulation.dimension.x");
  const InputError whole = error_with({"body.tool=1"});
  EXPECT_EQ(whole.where().file, "--set body.tool");
}

TEST(Override, LoadScenarioAppliesOverrides) {
  const Scenario s = load_scenario(kData + "/minimal.toml", {parse_override("stage.0.steps=7")});
  EXPECT_EQ(s.stages[0].steps, 7);
  const Scenario by_default_name =
      load_scenario(kData + "/minimal.toml", {parse_override("stage.stage1.steps=8")});
  EXPECT_EQ(by_default_name.stages[0].steps, 8);
}

}  // namespace
}  // namespace macromd
