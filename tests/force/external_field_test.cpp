// Gravity and drag (force/gravity.hpp, force/drag.hpp) on a few particles: the force on each,
// the energy and its reference, which particles a selection takes, and that neither touches
// the virial.
#include <gtest/gtest.h>

#include <memory>

#include "macromd/force/drag.hpp"
#include "macromd/force/gravity.hpp"

namespace macromd {
namespace {

// Species a (m = 1) and b (m = 3); groups: 0 free, 1 fixed, 2 free.
System<2> three_groups(Boundary x_boundary = Boundary::kReflecting) {
  System<2> s;
  s.box.lo = {{-5.0, 2.0}};
  s.box.hi = {{15.0, 30.0}};
  s.box.boundary = {x_boundary, Boundary::kReflecting};
  s.pairs = PairTable({Species{"a", 1.0, 1.0, 1.0}, Species{"b", 3.0, 1.0, 1.0}});
  s.groups.clear();
  Group<2> free, fixed, other;
  free.name = "sheet";
  fixed.name = "holder";
  fixed.motion = Motion::kFixed;
  other.name = "ball";
  s.groups = {free, fixed, other};
  s.particles.add({{1.0, 5.0}}, {{0.5, -1.0}}, 0, 1, 0);
  s.particles.add({{2.0, 7.0}}, {{0.0, 2.0}}, 1, 2, 0);
  s.particles.add({{3.0, 9.0}}, {{0.0, 0.0}}, 0, 3, 1);
  s.particles.add({{4.0, 11.0}}, {{-3.0, 0.0}}, 1, 4, 2);
  return s;
}

template <int D>
void compute(System<D>& s, const ForceTerm<D>& term) {
  ForceField<D> none;
  const NeighborList<D> list;
  none.compute(s, list, true);  // zeroes forces and tallies
  term.compute(s, list, true);
}

TEST(Gravity, PullsEveryFreeParticleWithItsWeightAndStoresMGH) {
  System<2> s = three_groups();
  const Gravity<2> gravity({{0.5, -2.0}}, {});
  compute(s, gravity);
  const auto& p = s.particles;
  const double mass[4] = {1.0, 3.0, 0.0 /* fixed: not selected */, 3.0};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(p.f[0][i], mass[i] * 0.5) << i;
    EXPECT_EQ(p.f[1][i], mass[i] * -2.0) << i;
    // E = -m g . (r - lo), lo = (-5, 2): with g = (0.5, -2), m (2 (y - 2) - 0.5 (x + 5)).
    EXPECT_DOUBLE_EQ(p.pe[i], mass[i] * (2.0 * (p.x[1][i] - 2.0) - 0.5 * (p.x[0][i] + 5.0))) << i;
    for (int c = 0; c < 3; ++c) EXPECT_EQ(p.virial[c][i], 0.0);
  }
}

TEST(Gravity, ComponentsAlongPeriodicAxesPullButStoreNoEnergy) {
  System<2> s = three_groups(Boundary::kPeriodic);
  compute(s, Gravity<2>({{0.5, -2.0}}, {}));
  EXPECT_EQ(s.particles.f[0][0], 0.5);
  EXPECT_DOUBLE_EQ(s.particles.pe[0], 2.0 * (5.0 - 2.0));
}

TEST(Gravity, SelectionBySpeciesAndByBody) {
  System<2> s = three_groups();
  compute(s, Gravity<2>({{0.0, -1.0}}, Selection{{1}, {}}));  // species b in free bodies
  EXPECT_EQ(s.particles.f[1][0], 0.0);
  EXPECT_EQ(s.particles.f[1][1], -3.0);
  EXPECT_EQ(s.particles.f[1][3], -3.0);

  compute(s, Gravity<2>({{0.0, -1.0}}, Selection{{}, {1, 2}}));  // named bodies, fixed too
  EXPECT_EQ(s.particles.f[1][0], 0.0);
  EXPECT_EQ(s.particles.f[1][1], 0.0);
  EXPECT_EQ(s.particles.f[1][2], -1.0);
  EXPECT_EQ(s.particles.f[1][3], -3.0);

  compute(s, Gravity<2>({{0.0, -1.0}}, Selection{{0}, {0, 2}}));  // both: the intersection
  EXPECT_EQ(s.particles.f[1][0], -1.0);
  EXPECT_EQ(s.particles.f[1][1], 0.0);
  EXPECT_EQ(s.particles.f[1][2], 0.0);
  EXPECT_EQ(s.particles.f[1][3], 0.0);
}

TEST(Drag, OpposesTheHalfStepVelocityAndStoresNothing) {
  System<2> s = three_groups();
  compute(s, Drag<2>(0.25, {}));
  const auto& p = s.particles;
  const bool selected[4] = {true, true, false, true};
  for (std::size_t i = 0; i < 4; ++i) {
    for (int d = 0; d < 2; ++d) EXPECT_EQ(p.f[d][i], selected[i] ? -0.25 * p.v[d][i] : 0.0);
    EXPECT_EQ(p.pe[i], 0.0);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(p.virial[c][i], 0.0);
  }
  compute(s, Drag<2>(0.25, Selection{{}, {2}}));
  EXPECT_EQ(p.f[0][0], 0.0);
  EXPECT_EQ(p.f[0][3], 0.75);
}

TEST(Drag, AndGravityAddToWhatIsThere) {
  System<2> s = three_groups();
  ForceField<2> forces;
  forces.add(std::make_unique<Gravity<2>>(Vec<2>{{0.0, -1.0}}, Selection{}));
  forces.add(std::make_unique<Drag<2>>(1.0, Selection{}));
  forces.compute(s, NeighborList<2>{}, false);
  EXPECT_EQ(s.particles.f[0][0], -0.5);
  EXPECT_EQ(s.particles.f[1][0], -1.0 + 1.0);
}

}  // namespace
}  // namespace macromd
