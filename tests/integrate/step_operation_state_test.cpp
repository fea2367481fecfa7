// Every step operation of integrate/ writes its state and reads it back: a fresh operation that
// reads what another wrote writes the same bytes and acts as the other would (the settings of
// the stage it was in, the explosions still to come).
#include <gtest/gtest.h>

#include <memory>

#include "macromd/integrate/explosion.hpp"
#include "macromd/integrate/langevin.hpp"
#include "macromd/integrate/velocity_rescale.hpp"
#include "macromd/integrate/wall_motion.hpp"
#include "macromd/scene/shape.hpp"
#include "support/test_systems.hpp"

namespace macromd {
namespace {

// Writes `from`'s state, reads it into `into`, and returns both states' bytes.
template <int D>
std::pair<std::string, std::string> round_trip(const StepOperation<D>& from,
                                               StepOperation<D>& into) {
  StateWriter out;
  from.write_state(out);
  StateReader in(out.bytes());
  into.read_state(in);
  EXPECT_TRUE(in.at_end());
  StateWriter again;
  into.write_state(again);
  return {out.bytes(), again.bytes()};
}

System<2> gas() {
  System<2> s;
  s.box = {{{0.0, 0.0}}, {{20.0, 20.0}}, {Boundary::kPeriodic, Boundary::kPeriodic}};
  s.pairs = PairTable({Species{"a"}}, 2.5);
  testing::add_random_particles(s, 100, 1.0, 9);
  s.groups.push_back(Group<2>{"other"});
  return s;
}

TEST(StepOperationState, VelocityRescaleKeepsTheSettingsOfItsStage) {
  const std::vector<RescaleSettings> stages = {{0.5, 10, {}}, {1.25, 3, {0, 1}}};
  VelocityRescale<2> original(stages), restored(stages);
  System<2> s = gas();
  original.begin_stage(1, s);
  const auto [written, rewritten] = round_trip<2>(original, restored);
  EXPECT_EQ(written, rewritten);
  EXPECT_EQ(restored.active().temperature, 1.25);
  EXPECT_EQ(restored.active().every, 3);
  EXPECT_EQ(restored.active().groups, (std::vector<char>{0, 1}));
}

TEST(StepOperationState, LangevinKeepsTheSettingsOfItsStage) {
  const std::vector<LangevinSettings> stages = {{0.7, 0.5}, {0.0, 0.0}};
  LangevinThermostat<2> original(stages), restored({{9.0, 9.0}});
  const auto [written, rewritten] = round_trip<2>(original, restored);
  EXPECT_EQ(written, rewritten);
  EXPECT_EQ(restored.active().temperature, 0.7);
  EXPECT_EQ(restored.active().damping, 0.5);
}

TEST(StepOperationState, WallMotionKeepsItsStageFlag) {
  System<2> s = gas();
  s.walls.push_back(Wall{});
  WallMotion<2> original({1, 0}), restored({1, 0});
  original.begin_stage(1, s);
  EXPECT_FALSE(s.walls[0].moving);
  const auto [written, rewritten] = round_trip<2>(original, restored);
  EXPECT_EQ(written, rewritten);
  StateWriter fresh;
  WallMotion<2>({1, 0}).write_state(fresh);
  EXPECT_NE(written, fresh.bytes()) << "the held stage must be saved";
}

TEST(StepOperationState, ExplosionsRememberWhichHaveFired) {
  Simulation<2> sim(gas(), ForceField<2>{}, EngineSettings{});
  sim.setup();
  std::vector<Explosion<2>> blasts(2);
  for (int k = 0; k < 2; ++k) {
    blasts[k].name = k ? "late" : "early";
    blasts[k].time = k ? 100.0 : 0.0;
    blasts[k].region = std::make_shared<Ball<2>>(Vec<2>{{10.0, 10.0}}, 30.0);
    blasts[k].center = Vec<2>{{10.0, 10.0}};
    blasts[k].energy = 5.0;
    blasts[k].index = k;
  }
  Explosions<2> original(blasts), restored(blasts);
  StepContext<2> context;
  context.dt = sim.settings().dt;
  LeapFrog<2> integrator(context.dt);
  context.integrator = &integrator;
  original.end_of_step(sim.mutable_system(), context);  // t = 0: the early one fires
  ASSERT_EQ(original.pending().size(), 1u);
  const auto [written, rewritten] = round_trip<2>(original, restored);
  EXPECT_EQ(written, rewritten);
  ASSERT_EQ(restored.pending().size(), 1u);
  EXPECT_EQ(restored.pending()[0].name, "late");
}

TEST(StepOperationState, ReadingAnotherOperationsStateIsARunError) {
  LangevinThermostat<2> langevin({{0.7, 0.5}});
  VelocityRescale<2> rescale({{0.5, 10, {}}});
  StateWriter out;
  langevin.write_state(out);
  StateReader in(out.bytes());
  EXPECT_THROW(rescale.read_state(in), RunError);
}

}  // namespace
}  // namespace macromd
