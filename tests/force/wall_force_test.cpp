// Lennard-Jones walls: the force is minus the derivative of the energy (central finite
// differences), the energy is shifted to zero at the cutoff, the wall acts only on its side and
// its species, the force on the wall balances the forces on the particles, and the virial is
// r F along the wall's axis.
#include "macromd/force/wall_force.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "macromd/neighbor/neighbor_list.hpp"

namespace macromd {
namespace {

template <int D>
System<D> particles_near(const std::vector<Vec<D>>& positions, Wall wall, int n_species = 1) {
  System<D> s;
  for (int d = 0; d < D; ++d) {
    s.box.lo[d] = 0.0;
    s.box.hi[d] = 10.0;
    s.box.boundary[d] = Boundary::kReflecting;
  }
  std::vector<Species> species;
  for (int k = 0; k < n_species; ++k) species.push_back(Species{"s" + std::to_string(k)});
  s.pairs = PairTable(species, 2.5);
  std::int64_t id = 1;
  for (const Vec<D>& r : positions) {
    s.particles.add(r, Vec<D>{}, static_cast<int>((id - 1) % n_species), id);
    ++id;
  }
  s.walls.push_back(std::move(wall));
  return s;
}

template <int D>
double wall_energy(System<D>& s) {
  const NeighborList<D> unused(2.5, 0.3);
  s.particles.resize_owned_columns();
  for (auto& c : s.particles.f) std::fill(c.begin(), c.end(), 0.0);
  std::fill(s.particles.pe.begin(), s.particles.pe.end(), 0.0);
  for (auto& c : s.particles.virial) std::fill(c.begin(), c.end(), 0.0);
  WallForce<D>().compute(s, unused, true);
  double e = 0.0;
  for (const double pe : s.particles.pe) e += pe;
  return e;
}

Wall lj_wall(WallKind kind, WallSide side, double position) {
  Wall w;
  w.name = "w";
  w.axis = 1;
  w.position = position;
  w.side = side;
  w.kind = kind;
  w.epsilon = 1.7;
  w.sigma = 1.3;
  w.cutoff = 3.0;
  return w;
}

TEST(WallTerm, MatchesTheClosedForms) {
  // lj93 at r = sigma: E = eps (2/15 - 1), F = eps (6/5 - 3) / sigma.
  const WallTerm a = wall_term(WallKind::kLj93, 2.0, 1.5, 1.5);
  EXPECT_DOUBLE_EQ(a.energy, 2.0 * (2.0 / 15.0 - 1.0));
  EXPECT_DOUBLE_EQ(a.force, 2.0 * (1.2 - 3.0) / 1.5);
  // lj104 has its minimum at r = sigma: F = 0, E = 2 pi eps (2/5 - 1).
  const WallTerm b = wall_term(WallKind::kLj104, 2.0, 1.5, 1.5);
  EXPECT_NEAR(b.force, 0.0, 1e-14);
  EXPECT_DOUBLE_EQ(b.energy, 2.0 * std::numbers::pi * 2.0 * (0.4 - 1.0));
  // lj93's minimum is at r = (2/5)^(1/6) sigma.
  EXPECT_NEAR(wall_term(WallKind::kLj93, 1.0, 1.0, std::pow(0.4, 1.0 / 6.0)).force, 0.0, 1e-13);
}

template <int D>
void expect_force_is_minus_energy_gradient(WallKind kind, WallSide side) {
  // Wall at y = 5; particles 0.9 to 2.65 from it, on its side (alternating sides for kBoth).
  std::vector<Vec<D>> positions;
  for (int k = 0; k < 6; ++k) {
    Vec<D> r;
    for (int d = 0; d < D; ++d) r[d] = 1.0 + 0.7 * k + 0.1 * d;
    const bool below = side == WallSide::kHi || (side == WallSide::kBoth && k % 2 == 1);
    r[1] = 5.0 + (below ? -1.0 : 1.0) * (0.9 + 0.35 * k);
    positions.push_back(r);
  }
  System<D> s = particles_near<D>(positions, lj_wall(kind, side, 5.0));
  wall_energy(s);
  const auto f = s.particles.f;
  const auto virial = s.particles.virial;
  double sum = 0.0;
  int felt = 0;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    sum += f[1][i];
    felt += f[1][i] != 0.0;
    for (int d = 0; d < D; ++d) {
      const double h = 1e-6;
      s.particles.x[d][i] += h;
      const double up = wall_energy(s);
      s.particles.x[d][i] -= 2 * h;
      const double down = wall_energy(s);
      s.particles.x[d][i] += h;
      const double numeric = -(up - down) / (2 * h);
      EXPECT_NEAR(f[d][i], numeric, 1e-6 * std::max(1.0, std::abs(numeric)))
          << "particle " << i << " axis " << d;
    }
    const double r = s.particles.x[1][i] - s.walls[0].position;
    EXPECT_NEAR(virial[1][i], r * f[1][i], 1e-12 * std::max(1.0, std::abs(r * f[1][i])));
    EXPECT_EQ(virial[0][i], 0.0);
  }
  EXPECT_GE(felt, 4) << "most particles should be within the cutoff";
  wall_energy(s);
  EXPECT_DOUBLE_EQ(s.walls[0].force, -sum) << "the wall feels minus what it exerts";
}

TEST(WallForce, Lj93ForceIsMinusEnergyGradient3D) {
  expect_force_is_minus_energy_gradient<3>(WallKind::kLj93, WallSide::kLo);
  expect_force_is_minus_energy_gradient<3>(WallKind::kLj93, WallSide::kHi);
  expect_force_is_minus_energy_gradient<3>(WallKind::kLj93, WallSide::kBoth);
}

TEST(WallForce, Lj104ForceIsMinusEnergyGradient2D) {
  expect_force_is_minus_energy_gradient<2>(WallKind::kLj104, WallSide::kLo);
  expect_force_is_minus_energy_gradient<2>(WallKind::kLj104, WallSide::kHi);
  expect_force_is_minus_energy_gradient<2>(WallKind::kLj104, WallSide::kBoth);
}

TEST(WallForce, EnergyIsShiftedToZeroAtTheCutoffAndNothingActsBeyond) {
  for (const WallKind kind : {WallKind::kLj93, WallKind::kLj104}) {
    System<2> s = particles_near<2>({Vec<2>{{2.0, 5.0 + 3.0 - 1e-9}}, Vec<2>{{4.0, 5.0 + 3.01}}},
                                    lj_wall(kind, WallSide::kLo, 5.0));
    EXPECT_NEAR(wall_energy(s), 0.0, 1e-9);
    EXPECT_EQ(s.particles.f[1][1], 0.0);
    EXPECT_EQ(s.particles.pe[1], 0.0);
  }
}

TEST(WallForce, ActsOnlyOnItsSideItsSpeciesAndFreeParticles) {
  // Particles 1 and 3 are of species 0, 2 and 4 of species 1; 1 and 2 above, 3 and 4 below.
  System<2> s = particles_near<2>(
      {Vec<2>{{1.0, 6.0}}, Vec<2>{{2.0, 6.0}}, Vec<2>{{3.0, 4.0}}, Vec<2>{{4.0, 4.0}}},
      lj_wall(WallKind::kLj104, WallSide::kLo, 5.0), 2);
  s.walls[0].species = {1, 0};
  wall_energy(s);
  EXPECT_GT(s.particles.f[1][0], 0.0);  // above, species 0, r = 1 < sigma: pushed up
  EXPECT_EQ(s.particles.f[1][1], 0.0);  // species 1 is not selected
  EXPECT_EQ(s.particles.f[1][2], 0.0);  // below a floor
  EXPECT_EQ(s.particles.f[1][3], 0.0);
  s.groups.push_back(Group<2>{"holder", Motion::kFixed});
  s.particles.group[0] = 1;
  wall_energy(s);
  EXPECT_EQ(s.particles.f[1][0], 0.0) << "a fixed particle ignores forces, so walls skip it";
}

}  // namespace
}  // namespace macromd
