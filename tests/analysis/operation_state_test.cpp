// The step operations of analysis/ (the tools' books, damage tracking) write their state and
// read it back: the restored books equal the originals, and a restored tracker measures damage
// against the contacts the original first saw, not against the ones it finds when it resumes.
#include <gtest/gtest.h>

#include <memory>

#include "macromd/analysis/damage_tracking.hpp"
#include "macromd/analysis/tool_books.hpp"
#include "macromd/observe/observer.hpp"
#include "support/test_systems.hpp"

namespace macromd {
namespace {

template <int D>
std::string state_of(const StepOperation<D>& op) {
  StateWriter out;
  op.write_state(out);
  return out.bytes();
}

// A gas with a kinematic plate of particles pushed through it: the books gather work.
System<2> press() {
  System<2> s;
  s.box = {{{0.0, 0.0}}, {{30.0, 30.0}}, {Boundary::kPeriodic, Boundary::kPeriodic}};
  s.pairs = PairTable({Species{"a"}}, 2.5);
  testing::add_random_particles(s, 250, 1.0, 21);
  Group<2> plate{"plate", Motion::kKinematic};
  plate.velocity = Vec<2>{{0.0, 0.5}};
  s.groups.push_back(plate);
  for (std::size_t i = 0; i < s.particles.n_local(); ++i)
    if (s.particles.x[1][i] < 4.0) {
      s.particles.group[i] = 1;
      for (int d = 0; d < 2; ++d) s.particles.v[d][i] = 0.0;
    }
  return s;
}

TEST(OperationState, ToolBooksComeBackExactly) {
  System<2> s = press();
  ForceField<2> forces = testing::lj_forces(s);
  Simulation<2> sim(std::move(s), std::move(forces), EngineSettings{});
  auto books = std::make_unique<ToolBooks<2>>(std::vector<char>{1});
  const ToolBooks<2>* original = books.get();
  sim.add_operation(std::move(books));
  sim.setup();
  sim.run(200);
  ASSERT_EQ(original->ledger().accounts().size(), 1u);
  const ToolAccount<2>& before = original->ledger().accounts()[0];
  ASSERT_NE(before.work, 0.0);
  ASSERT_GT(before.travel, 0.0);

  ToolBooks<2> restored;
  restored.start(sim.mutable_system(), StepContext<2>{});  // opens the same accounts
  const std::string state = state_of<2>(*original);
  StateReader in(state);
  restored.read_state(in);
  EXPECT_TRUE(in.at_end());
  EXPECT_EQ(state_of<2>(restored), state);
  const ToolAccount<2>& after = restored.ledger().accounts()[0];
  EXPECT_EQ(after.work, before.work);
  EXPECT_EQ(after.travel, before.travel);
  EXPECT_EQ(after.penetration, before.penetration);
  EXPECT_EQ(after.in_contact, before.in_contact);
  for (int d = 0; d < 2; ++d) EXPECT_EQ(after.force[d], before.force[d]);
  StepInfo<2> info;
  restored.publish(info);
  EXPECT_EQ(info.tools, &restored.ledger());
}

// A hex crystal, 12 x 12.
System<2> crystal() {
  System<2> s;
  s.box = {{{0.0, 0.0}}, {{40.0, 40.0}}, {Boundary::kOpen, Boundary::kOpen}};
  s.pairs = PairTable({Species{"a"}}, 2.5);
  std::int64_t id = 1;
  for (int row = 0; row < 12; ++row)
    for (int col = 0; col < 12; ++col)
      s.particles.add(Vec<2>{{5.0 + 1.12 * col + 0.56 * (row % 2), 5.0 + 0.97 * row}}, Vec<2>{}, 0,
                      id++);
  return s;
}

TEST(OperationState, RestoredDamageTrackerKeepsTheInitialContacts) {
  System<2> s = crystal();
  StepContext<2> observed;
  observed.observed = true;
  DamageTracking<2> original(1.5, true);
  original.end_of_step(s, observed);  // the initial contacts
  // Split the crystal: the upper half moves away.
  for (std::size_t i = 0; i < s.particles.n_local(); ++i)
    if (s.particles.x[1][i] > 10.5) s.particles.x[1][i] += 5.0;
  ++s.step;

  DamageTracking<2> restored(1.5, true), fresh(1.5, true);
  const std::string state = state_of<2>(original);
  StateReader in(state);
  restored.read_state(in);
  EXPECT_TRUE(in.at_end());
  EXPECT_EQ(state_of<2>(restored), state);
  original.end_of_step(s, observed);
  restored.end_of_step(s, observed);
  fresh.end_of_step(s, observed);
  EXPECT_EQ(restored.tracker().damage(), original.tracker().damage());
  EXPECT_EQ(restored.tracker().fragments().fragments, 2);
  double damaged = 0.0;
  for (const double d : restored.tracker().damage()) damaged += d;
  EXPECT_GT(damaged, 5.0);
  for (const double d : fresh.tracker().damage()) EXPECT_EQ(d, 0.0);  // it starts now
}

}  // namespace
}  // namespace macromd
