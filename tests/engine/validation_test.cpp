// Nonsense refused before any work, with a message naming the species or particle and value.
#include <gtest/gtest.h>

#include "macromd/core/error.hpp"
#include "support/test_systems.hpp"

namespace macromd {
namespace {

// Runs set-up and returns the InputError message, or "" if none was thrown.
template <int D>
std::string setup_error(System<D> system, EngineSettings settings = {}) {
  try {
    ForceField<D> forces = testing::lj_forces(system);
    Simulation<D> sim(std::move(system), std::move(forces), settings);
    sim.setup();
  } catch (const InputError& e) {
    return e.formatted();
  }
  return "";
}

std::string pair_table_error(std::vector<Species> species, double cutoff_factor = 2.5) {
  try {
    PairTable table(std::move(species), cutoff_factor);
  } catch (const InputError& e) {
    return e.formatted();
  }
  return "";
}

System<2> two_particles(double separation) {
  System<2> s;
  s.box = {{{0.0, 0.0}}, {{10.0, 10.0}}, {Boundary::kPeriodic, Boundary::kPeriodic}};
  s.pairs = PairTable({Species{"steel", 1.0, 1.0, 1.0}}, 2.5);
  s.particles.add(Vec<2>{{5.0, 5.0}}, Vec<2>{}, 0, 1);
  s.particles.add(Vec<2>{{5.0 + separation, 5.0}}, Vec<2>{}, 0, 2);
  return s;
}

TEST(Validation, RefusesNonPositiveMassSigmaEpsilonAndCutoff) {
  EXPECT_EQ(pair_table_error({Species{"lead", 0.0, 1.0, 1.0}}),
            "species 'lead': mass must be a positive number, got 0");
  EXPECT_EQ(pair_table_error({Species{"lead", -2.0, 1.0, 1.0}}),
            "species 'lead': mass must be a positive number, got -2");
  EXPECT_EQ(pair_table_error({Species{"foam", 1.0, 1.0, 0.0}}),
            "species 'foam': sigma must be a positive number, got 0");
  EXPECT_EQ(pair_table_error({Species{"foam", 1.0, -1.0, 1.0}}),
            "species 'foam': epsilon must be a positive number, got -1");
  EXPECT_EQ(pair_table_error({Species{"a"}}, 0.0),
            "pair table: cutoff factor must be a positive number, got 0");
  PairTable table({Species{"a"}, Species{"b"}});
  try {
    table.set(0, 1, PairParams{1.0, 1.0, -3.0});
    FAIL() << "a negative cutoff was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "pair 'a'-'b': cutoff must be a number >= 0, got -3");
  }
}

TEST(Validation, RefusesCutoffLongerThanHalfThePeriodicBox) {
  System<2> s = two_particles(1.1);
  s.pairs.set(0, 0, PairParams{1.0, 1.0, 5.5});
  EXPECT_EQ(setup_error(s),
            "cutoff 5.5 of pair 'steel'-'steel' is larger than half the periodic box length "
            "along x (5) (make the box larger or the cutoff shorter)");
  s.box.boundary = {Boundary::kReflecting, Boundary::kReflecting};
  EXPECT_EQ(setup_error(s), "");  // walls do not limit the cutoff
}

TEST(Validation, RefusesParticlesOutsideTheBox) {
  System<2> s = two_particles(1.1);
  s.particles.x[1][0] = 10.0;  // y = hi is outside a periodic [lo, hi)
  EXPECT_EQ(setup_error(s),
            "particle 1 (species 'steel') is outside the box at start: y = 10 is not in [0, 10)");
  s.box.boundary = {Boundary::kReflecting, Boundary::kReflecting};
  EXPECT_EQ(setup_error(s), "");  // a wall at y = 10 may hold a particle on it
  s.particles.x[0][1] = -0.25;
  EXPECT_EQ(setup_error(s),
            "particle 2 (species 'steel') is outside the box at start: x = -0.25 is not in "
            "[0, 10]");
}

TEST(Validation, RefusesParticlesCloserThanHalfSigmaUnlessAllowed) {
  EXPECT_EQ(setup_error(two_particles(0.3)),
            "particles 1 and 2 start 0.3 apart, closer than 0.5 sigma (0.5) of pair "
            "'steel'-'steel': the repulsion would throw them apart (space the particles further "
            "apart, or allow close starts explicitly)");
  EngineSettings allow;
  allow.allow_close_start = true;
  EXPECT_EQ(setup_error(two_particles(0.3), allow), "");
  EXPECT_EQ(setup_error(two_particles(0.6)), "");
}

TEST(Validation, RefusesNonPositiveTimestep) {
  EngineSettings settings;
  settings.dt = 0.0;
  EXPECT_EQ(setup_error(two_particles(1.1), settings), "timestep must be a positive number, got 0");
}

TEST(Validation, RefusesEmptyOrInvertedBox) {
  System<2> s = two_particles(1.1);
  s.box.hi[1] = 0.0;
  EXPECT_EQ(setup_error(s), "box extent along y is [0, 0]: it must be finite with lo < hi");
}

TEST(Validation, UnstableRunStopsWithAClearMessage) {
  // Two particles pushed almost on top of each other with an enormous timestep blow up.
  System<2> s = two_particles(0.55);
  EngineSettings settings;
  settings.dt = 0.5;
  ForceField<2> forces = testing::lj_forces(s);
  Simulation<2> sim(std::move(s), std::move(forces), settings);
  sim.setup();
  try {
    sim.run(200);
    FAIL() << "the unstable run did not stop";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("went unstable at step"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace macromd
