// Soft walls, every kind of the registry: the closed forms, the force is minus the derivative of
// the energy (central finite differences), the energy is shifted to zero at the cutoff, the wall
// acts only on its side and its species, the force on the wall balances the forces on the
// particles, and the virial is r F along the wall's axis.
#include "macromd/force/wall_force.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>
#include <string>
#include <string_view>

#include "macromd/force/wall_kinds.hpp"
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

WallLaw law_of(std::string_view kind) { return find_wall_kind(kind)->law; }

Wall soft_wall(std::string_view kind, WallSide side, double position) {
  Wall w;
  w.name = "w";
  w.axis = 1;
  w.position = position;
  w.side = side;
  w.law = law_of(kind);
  w.epsilon = 1.7;
  w.sigma = 1.3;
  w.cutoff = 3.0;
  return w;
}

TEST(WallTerm, MatchesTheClosedForms) {
  // lj93 at r = sigma: E = eps (2/15 - 1), F = eps (6/5 - 3) / sigma.
  const WallTerm a = law_of("lj93")(2.0, 1.5, 3.0, 1.5);
  EXPECT_DOUBLE_EQ(a.energy, 2.0 * (2.0 / 15.0 - 1.0));
  EXPECT_DOUBLE_EQ(a.force, 2.0 * (1.2 - 3.0) / 1.5);
  // lj104 has its minimum at r = sigma: F = 0, E = 2 pi eps (2/5 - 1).
  const WallTerm b = law_of("lj104")(2.0, 1.5, 3.0, 1.5);
  EXPECT_NEAR(b.force, 0.0, 1e-14);
  EXPECT_DOUBLE_EQ(b.energy, 2.0 * std::numbers::pi * 2.0 * (0.4 - 1.0));
  // lj93's minimum is at r = (2/5)^(1/6) sigma.
  EXPECT_NEAR(law_of("lj93")(1.0, 1.0, 2.5, std::pow(0.4, 1.0 / 6.0)).force, 0.0, 1e-13);
  // lj126 at r = sigma: E = 0, F = 24 eps / sigma; its minimum, -eps, at 2^(1/6) sigma.
  const WallTerm c = law_of("lj126")(2.0, 1.5, 3.0, 1.5);
  EXPECT_DOUBLE_EQ(c.energy, 0.0);
  EXPECT_DOUBLE_EQ(c.force, 24.0 * 2.0 / 1.5);
  const WallTerm c_min = law_of("lj126")(2.0, 1.5, 3.0, std::pow(2.0, 1.0 / 6.0) * 1.5);
  EXPECT_NEAR(c_min.force, 0.0, 1e-13);
  EXPECT_NEAR(c_min.energy, -2.0, 1e-14);
  // harmonic: E = eps (r - rc)^2, F = 2 eps (rc - r); sigma is not read.
  const WallTerm d = law_of("harmonic")(2.0, 99.0, 3.0, 1.0);
  EXPECT_DOUBLE_EQ(d.energy, 8.0);
  EXPECT_DOUBLE_EQ(d.force, 8.0);
  EXPECT_DOUBLE_EQ(law_of("harmonic")(2.0, 1.0, 3.0, 3.0).energy, 0.0);
}

TEST(WallKinds, TheRegistryNamesEachKindOnceAndOnlyReflectingHasNoLaw) {
  std::set<std::string> names;
  for (const WallKindSpec& kind : wall_kinds()) {
    EXPECT_TRUE(names.insert(std::string(kind.name)).second) << kind.name;
    EXPECT_EQ(kind.reflects(), kind.name == "reflecting") << kind.name;
    EXPECT_EQ(find_wall_kind(kind.name), &kind);
    if (!kind.lammps_fix.empty()) EXPECT_EQ(wall_kind_of_lammps_fix(kind.lammps_fix), &kind);
  }
  EXPECT_EQ(find_wall_kind("lj1043"), nullptr);
  EXPECT_TRUE(find_wall_kind("harmonic")->takes("cutoff"));
  EXPECT_FALSE(find_wall_kind("harmonic")->takes("sigma"));
  EXPECT_FALSE(find_wall_kind("reflecting")->takes("epsilon"));
}

template <int D>
void expect_force_is_minus_energy_gradient(std::string_view kind, WallSide side) {
  // Wall at y = 5; particles 0.9 to 2.65 from it, on its side (alternating sides for kBoth).
  std::vector<Vec<D>> positions;
  for (int k = 0; k < 6; ++k) {
    Vec<D> r;
    for (int d = 0; d < D; ++d) r[d] = 1.0 + 0.7 * k + 0.1 * d;
    const bool below = side == WallSide::kHi || (side == WallSide::kBoth && k % 2 == 1);
    r[1] = 5.0 + (below ? -1.0 : 1.0) * (0.9 + 0.35 * k);
    positions.push_back(r);
  }
  System<D> s = particles_near<D>(positions, soft_wall(kind, side, 5.0));
  wall_energy(s);
  const auto f = s.particles.f;
  const auto virial = s.particles.virial;
  double sum = 0.0;
  int felt = 0;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    sum += f[1][i];
    felt += f[1][i] != 0.0;
    for (int d = 0; d < D; ++d) {
      const double h = 1e-6, x0 = s.particles.x[d][i];
      s.particles.x[d][i] = x0 + h;
      const double up = wall_energy(s);
      s.particles.x[d][i] = x0 - h;
      const double down = wall_energy(s);
      s.particles.x[d][i] = x0;  // exactly: x0 + h - 2h + h need not be x0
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

TEST(WallForce, EveryKindsForceIsMinusEnergyGradientIn2DAnd3D) {
  for (const WallKindSpec& kind : wall_kinds()) {
    if (kind.reflects()) continue;
    SCOPED_TRACE(kind.name);
    for (const WallSide side : {WallSide::kLo, WallSide::kHi, WallSide::kBoth}) {
      expect_force_is_minus_energy_gradient<2>(kind.name, side);
      expect_force_is_minus_energy_gradient<3>(kind.name, side);
    }
  }
}

TEST(WallForce, EnergyIsShiftedToZeroAtTheCutoffAndNothingActsBeyond) {
  for (const WallKindSpec& kind : wall_kinds()) {
    if (kind.reflects()) continue;
    SCOPED_TRACE(kind.name);
    System<2> s = particles_near<2>({Vec<2>{{2.0, 5.0 + 3.0 - 1e-9}}, Vec<2>{{4.0, 5.0 + 3.01}}},
                                    soft_wall(kind.name, WallSide::kLo, 5.0));
    EXPECT_NEAR(wall_energy(s), 0.0, 1e-9);
    EXPECT_EQ(s.particles.f[1][1], 0.0);
    EXPECT_EQ(s.particles.pe[1], 0.0);
  }
}

TEST(WallForce, ActsOnlyOnItsSideItsSpeciesAndFreeParticles) {
  // Particles 1 and 3 are of species 0, 2 and 4 of species 1; 1 and 2 above, 3 and 4 below.
  System<2> s = particles_near<2>(
      {Vec<2>{{1.0, 6.0}}, Vec<2>{{2.0, 6.0}}, Vec<2>{{3.0, 4.0}}, Vec<2>{{4.0, 4.0}}},
      soft_wall("lj104", WallSide::kLo, 5.0), 2);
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
