// The engine's step: operations are called at their hooks in the documented order, at the
// documented points of the clock; stages reach every operation; a reorder of the particles
// is announced by a new sort epoch exactly when the domain step runs, and caches of indices (the
// bond term's) follow it.
#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "macromd/force/bond_force.hpp"
#include "support/test_systems.hpp"

namespace macromd {
namespace {

// Records every call, as "hook@step".
class Recorder final : public StepOperation<2> {
 public:
  explicit Recorder(std::vector<std::string>* log, unsigned hooks) : log_(log), hooks_(hooks) {}
  [[nodiscard]] std::string_view name() const override { return "recorder"; }
  [[nodiscard]] unsigned hooks() const override { return hooks_; }
  void start(System<2>& s, const StepContext<2>&) override { add("start", s); }
  void begin_stage(std::size_t stage, System<2>& s) override {
    add("stage" + std::to_string(stage), s);
  }
  void after_drift(System<2>& s, const StepContext<2>&) override { add("drift", s); }
  void after_integrate(System<2>& s, const StepContext<2>&) override { add("integrated", s); }
  void after_force(System<2>& s, const StepContext<2>&) override { add("force", s); }
  void end_of_step(System<2>& s, const StepContext<2>& c) override {
    add(c.observed ? "end*" : "end", s);
  }
  void write_state(StateWriter&) const override {}
  void read_state(StateReader&) override {}

 private:
  void add(const std::string& what, const System<2>& s) {
    log_->push_back(what + "@" + std::to_string(s.step));
  }
  std::vector<std::string>* log_;
  unsigned hooks_;
};

class Every final : public Observer<2> {
 public:
  using Observer<2>::Observer;
  void observe(const System<2>&, const StepInfo<2>&) override {}
};

System<2> gas(int count = 200) {
  System<2> s;
  s.box = {{{0.0, 0.0}}, {{20.0, 20.0}}, {Boundary::kPeriodic, Boundary::kPeriodic}};
  s.pairs = PairTable({Species{"a"}}, 2.5);
  testing::add_random_particles(s, count, 1.0, 4);
  return s;
}

TEST(Phases, HooksRunInOrderAtTheirPointsOfTheStep) {
  std::vector<std::string> log;
  System<2> s = gas();
  ForceField<2> forces = testing::lj_forces(s);
  Simulation<2> sim(std::move(s), std::move(forces), EngineSettings{});
  sim.add_operation(
      std::make_unique<Recorder>(&log, kAfterDrift | kAfterIntegrate | kAfterForce | kEndOfStep));
  sim.add_operation(std::make_unique<Recorder>(&log, kAfterForce));  // second: after the first
  sim.add_observer(std::make_unique<Every>(2));
  sim.setup();
  sim.begin_stage(0);
  sim.run(2);
  const std::vector<std::string> expected = {
      "start@0",  "start@0",      "end*@0",                         // prepare, setup
      "stage0@0", "stage0@0",                                       // begin_stage
      "drift@0",  "integrated@1", "force@1", "force@1", "end@1",    // step 0 -> 1
      "drift@1",  "integrated@2", "force@2", "force@2", "end*@2"};  // observed
  EXPECT_EQ(log, expected);
}

TEST(Phases, SortEpochChangesExactlyWhenTheListIsRebuilt) {
  System<2> s = gas();
  ForceField<2> forces = testing::lj_forces(s);
  Simulation<2> sim(std::move(s), std::move(forces), EngineSettings{});
  sim.setup();
  std::int64_t rebuilds = sim.neighbors().rebuilds();
  std::uint64_t epoch = sim.system().particles.layout_epoch();
  int changes = 0;
  for (int step = 0; step < 300; ++step) {
    sim.run(1);
    const bool rebuilt = sim.neighbors().rebuilds() != rebuilds;
    const bool new_epoch = sim.system().particles.layout_epoch() != epoch;
    EXPECT_EQ(rebuilt, new_epoch) << "step " << sim.system().step;
    changes += new_epoch;
    rebuilds = sim.neighbors().rebuilds();
    epoch = sim.system().particles.layout_epoch();
  }
  EXPECT_GT(changes, 2);
}

// Bonded pairs along a chain; the bond term caches slots by index. After the particles are
// stored in another order (a new epoch), it must give every particle the same force.
TEST(Phases, BondCacheFollowsAReorderOfTheParticles) {
  System<2> s;
  s.box = {{{0.0, 0.0}}, {{30.0, 30.0}}, {Boundary::kPeriodic, Boundary::kPeriodic}};
  s.pairs = PairTable({Species{"a"}}, 2.5);
  for (int k = 0; k < 40; ++k)
    s.particles.add(Vec<2>{{0.2 + 0.74 * k, 15.0 + 0.1 * (k % 3)}}, Vec<2>{}, 0, k + 1);
  for (int k = 1; k < 40; ++k) {
    Bond b;
    b.a = k;
    b.b = k + 1;
    b.rest_length = 0.7;
    b.stiffness = 50.0;
    s.bonds.push_back(b);
  }
  ForceField<2> forces;
  forces.add(std::make_unique<BondForce<2>>());
  testing::NeighborPhases<2> phases(2.5, 0.3);
  phases.rebuild(s);
  forces.compute(s, phases.list, true);
  std::map<std::int64_t, Vec<2>> first;
  for (std::size_t i = 0; i < s.particles.n_local(); ++i)
    first[s.particles.id[i]] = s.particles.force(i);

  // Reverse the storage order, then make ghosts and list anew without the domain's sort.
  const std::uint64_t before = s.particles.layout_epoch();
  s.particles.clear_ghosts();
  std::vector<std::uint32_t> reverse(s.particles.n_local());
  for (std::size_t k = 0; k < reverse.size(); ++k)
    reverse[k] = static_cast<std::uint32_t>(reverse.size() - 1 - k);
  s.particles.permute(reverse);
  EXPECT_NE(s.particles.layout_epoch(), before);
  phases.halo.build(s.particles, s.box, 2.8);
  phases.list.build(s);
  forces.compute(s, phases.list, true);
  for (std::size_t i = 0; i < s.particles.n_local(); ++i) {
    const Vec<2> f = s.particles.force(i);
    const Vec<2> f0 = first.at(s.particles.id[i]);
    for (int d = 0; d < 2; ++d) EXPECT_EQ(f[d], f0[d]) << "particle " << s.particles.id[i];
  }
}

TEST(Phases, EveryPhaseOfARunIsTimed) {
  System<2> s = gas();
  ForceField<2> forces = testing::lj_forces(s);
  Simulation<2> sim(std::move(s), std::move(forces), EngineSettings{});
  std::vector<std::string> log;
  sim.add_operation(std::make_unique<Recorder>(&log, kAfterForce));
  sim.add_observer(std::make_unique<Every>(10));
  sim.setup();
  sim.run(50);
  // Each phase ran (no claim about how long it took).
  for (const Phase phase : {Phase::kIntegrate, Phase::kOperations, Phase::kDomain, Phase::kHalo,
                            Phase::kNeighbor, Phase::kForce, Phase::kObservers})
    EXPECT_GT(sim.timings().seconds(phase), 0.0) << kPhaseName[static_cast<int>(phase)];
}

}  // namespace
}  // namespace macromd
