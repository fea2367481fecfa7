// Explosions add exactly their energy to the kinetic energy seen at the whole step, existing
// velocities included; a radial blast about the centre of mass of the particles it pushes and a
// thermal blast leave the momentum unchanged; only free particles inside the region move; the
// engine applies a blast once, at the first whole step at or after its time.
#include "macromd/integrate/explosion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "macromd/engine/simulation.hpp"
#include "macromd/scene/shape.hpp"
#include "support/test_systems.hpp"

namespace macromd {
namespace {

struct Books {
  double kinetic = 0.0;
  Vec<2> momentum{};
};

Books books(const Simulation<2>& sim) {
  const auto v = sim.whole_step_velocities();
  const auto& s = sim.system();
  Books b;
  for (std::size_t i = 0; i < s.particles.n_local(); ++i) {
    const double m = s.pairs.mass(s.particles.species[i]);
    for (int d = 0; d < 2; ++d) {
      b.kinetic += 0.5 * m * v[d][i] * v[d][i];
      b.momentum[d] += m * v[d][i];
    }
  }
  return b;
}

// A warm 2D liquid of two species (masses 1 and 3) with forces computed: whole-step and
// half-step velocities differ.
Simulation<2> liquid() {
  System<2> s;
  s.box = {{{0.0, 0.0}}, {{30.0, 30.0}}, {Boundary::kPeriodic, Boundary::kPeriodic}};
  s.pairs = PairTable({Species{"a", 1.0, 1.0, 1.0}, Species{"b", 3.0, 1.0, 1.0}}, 2.5);
  testing::add_random_particles(s, 500, 1.0, 17, 2);
  ForceField<2> forces = testing::lj_forces(s);
  Simulation<2> sim(std::move(s), std::move(forces), EngineSettings{});
  sim.setup();
  sim.run(20);
  return sim;
}

Explosion<2> blast(ExplosionMode mode, Vec<2> center, double energy) {
  Explosion<2> e;
  e.name = "bang";
  e.region = std::make_shared<Ball<2>>(Vec<2>{{15.0, 15.0}}, 6.0);
  e.center = center;
  e.energy = energy;
  e.mode = mode;
  return e;
}

TEST(Explosion, RadialBlastAddsExactlyItsEnergy) {
  Simulation<2> sim = liquid();
  const Books before = books(sim);
  const auto whole = sim.whole_step_velocities();
  const std::size_t moved = explode(
      sim.mutable_system(), blast(ExplosionMode::kRadial, Vec<2>{{14.0, 16.5}}, 250.0), whole, 1);
  EXPECT_GT(moved, 50u);
  const Books after = books(sim);
  EXPECT_NEAR(after.kinetic - before.kinetic, 250.0, 1e-11 * 250.0);
}

TEST(Explosion, RadialBlastAboutTheCentreOfMassKeepsTheMomentum) {
  Simulation<2> sim = liquid();
  Explosion<2> e = blast(ExplosionMode::kRadial, Vec<2>{}, 400.0);
  // Centre of mass of the particles the blast will push.
  const auto& p = sim.system().particles;
  double mass = 0.0;
  for (const std::size_t i : explosion_members(sim.system(), e)) {
    const double m = sim.system().pairs.mass(p.species[i]);
    e.center += m * p.position(i);
    mass += m;
  }
  e.center *= 1.0 / mass;
  const Books before = books(sim);
  explode(sim.mutable_system(), e, sim.whole_step_velocities(), 1);
  const Books after = books(sim);
  EXPECT_NEAR(after.kinetic - before.kinetic, 400.0, 1e-11 * 400.0);
  // Round-off of sums of ~300 terms of size m alpha |r - c| ~ 10.
  for (int d = 0; d < 2; ++d) EXPECT_NEAR(after.momentum[d], before.momentum[d], 1e-11);
}

TEST(Explosion, ThermalBlastAddsExactlyItsEnergyWithZeroNetMomentum) {
  Simulation<2> sim = liquid();
  const Books before = books(sim);
  const std::size_t moved =
      explode(sim.mutable_system(), blast(ExplosionMode::kThermal, Vec<2>{}, 120.0),
              sim.whole_step_velocities(), 7);
  EXPECT_GT(moved, 50u);
  const Books after = books(sim);
  EXPECT_NEAR(after.kinetic - before.kinetic, 120.0, 1e-11 * 120.0);
  for (int d = 0; d < 2; ++d) EXPECT_NEAR(after.momentum[d], before.momentum[d], 1e-12);
}

TEST(Explosion, MovesOnlyFreeParticlesInsideTheRegion) {
  Simulation<2> sim = liquid();
  System<2>& s = sim.mutable_system();
  s.groups.push_back(Group<2>{"base", Motion::kFixed});
  const Explosion<2> e = blast(ExplosionMode::kRadial, Vec<2>{{15.0, 15.0}}, 50.0);
  std::size_t fixed_inside = 0;
  for (std::size_t i = 0; i < s.particles.n_local(); i += 7)
    if (e.region->contains(s.particles.position(i))) {
      s.particles.group[i] = 1;
      for (int d = 0; d < 2; ++d) s.particles.v[d][i] = 0.0;
      ++fixed_inside;
    }
  ASSERT_GT(fixed_inside, 3u);
  const auto v_before = s.particles.v;
  explode(s, e, sim.whole_step_velocities(), 1);
  for (std::size_t i = 0; i < s.particles.n_local(); ++i) {
    const bool pushed = s.particles.group[i] == 0 && e.region->contains(s.particles.position(i));
    for (int d = 0; d < 2; ++d)
      if (!pushed) EXPECT_EQ(s.particles.v[d][i], v_before[d][i]) << "particle " << i;
  }
}

TEST(Explosion, RegionWithoutFreeParticlesIsARunError) {
  Simulation<2> sim = liquid();
  Explosion<2> e = blast(ExplosionMode::kRadial, Vec<2>{}, 10.0);
  e.region = std::make_shared<Ball<2>>(Vec<2>{{15.0, 15.0}}, 0.01);
  EXPECT_THROW(explode(sim.mutable_system(), e, sim.whole_step_velocities(), 1), RunError);
}

TEST(Explosion, EngineAppliesItOnceAtTheFirstStepAtOrAfterItsTime) {
  System<2> s;
  s.box = {{{0.0, 0.0}}, {{30.0, 30.0}}, {Boundary::kPeriodic, Boundary::kPeriodic}};
  s.pairs = PairTable({Species{"a"}}, 2.5);
  testing::add_random_particles(s, 400, 1.0, 5);
  ForceField<2> forces = testing::lj_forces(s);
  Simulation<2> sim(std::move(s), std::move(forces), EngineSettings{});  // dt = 0.005
  Explosion<2> e = blast(ExplosionMode::kThermal, Vec<2>{}, 80.0);
  e.time = 0.0123;  // between steps 2 and 3: applied at step 3
  sim.add_operation(std::make_unique<Explosions<2>>(std::vector<Explosion<2>>{e}));
  auto log = std::make_unique<ThermoLog<2>>(1, "", nullptr);
  const ThermoLog<2>* thermo = log.get();
  sim.add_observer(std::move(log));
  sim.setup();
  sim.run(6);
  const auto& rows = thermo->history();
  const double n = static_cast<double>(rows[0].n);
  std::vector<double> jump;
  for (std::size_t k = 1; k < rows.size(); ++k)
    jump.push_back((rows[k].total_energy - rows[k - 1].total_energy) * n);
  for (std::size_t k = 0; k < jump.size(); ++k) {
    if (k + 1 == 3)
      EXPECT_NEAR(jump[k], 80.0, 0.05) << "step 3";  // plus one step of integration error
    else
      EXPECT_NEAR(jump[k], 0.0, 0.05) << "step " << k + 1;
  }
}

}  // namespace
}  // namespace macromd
