// Harmonic springs with dashpots (force/bond_force.hpp) on small systems: the force, energy
// and virial of one spring by hand; forces minus the gradient of the energy; the dashpot on
// the relative velocity along the bond only; exclusion of LJ between bonded partners; the
// nearest periodic copy; breaking; independence of the index order and of the thread count.
#include "macromd/force/bond_force.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <memory>
#include <random>

#include "macromd/force/lennard_jones.hpp"
#include "macromd/force/make_pair_force.hpp"
#include "macromd/force/pair_force.hpp"
#include "macromd/force/potentials.hpp"
#include "macromd/scene/bonds.hpp"
#include "support/test_systems.hpp"

namespace macromd {
namespace {

template <int D>
System<D> open_system(double size, Boundary boundary = Boundary::kOpen) {
  System<D> s;
  for (int d = 0; d < D; ++d) {
    s.box.lo[d] = 0.0;
    s.box.hi[d] = size;
    s.box.boundary[d] = boundary;
  }
  s.pairs = PairTable({Species{"a", 1.0, 1.0, 1.0}, Species{"b", 2.0, 1.0, 1.0}});
  return s;
}

Bond spring(std::int64_t a, std::int64_t b, double r0, double k, double c = 0.0) {
  Bond bond;
  bond.a = a;
  bond.b = b;
  bond.rest_length = r0;
  bond.stiffness = k;
  bond.damping = c;
  return bond;
}

template <int D>
std::size_t index_of(const System<D>& s, std::int64_t id) {
  for (std::size_t i = 0; i < s.particles.n_local(); ++i)
    if (s.particles.id[i] == id) return i;
  ADD_FAILURE() << "no particle " << id;
  return 0;
}

// Forces, energies and virials of `forces` on `s`, after a neighbour-list build.
template <int D>
void compute(System<D>& s, const ForceField<D>& forces, NeighborList<D>& list) {
  macromd::testing::rebuild(s, list);
  forces.compute(s, list, true);
}

template <int D>
ForceField<D> bonds_only() {
  ForceField<D> f;
  f.add(std::make_unique<BondForce<D>>());
  return f;
}

template <int D>
double total_energy(const System<D>& s) {
  double e = 0.0;
  for (std::size_t i = 0; i < s.particles.n_local(); ++i) e += s.particles.pe[i];
  return e;
}

TEST(BondForce, OneSpringHasHookesForceEnergyAndPairVirial) {
  System<2> s = open_system<2>(20.0);
  s.particles.add({{5.0, 5.0}}, {}, 0, 1);
  s.particles.add({{6.2, 5.9}}, {}, 0, 2);  // r = 1.5
  const double k = 40.0, r0 = 1.2;
  s.bonds.push_back(spring(1, 2, r0, k));
  NeighborList<2> list(s.pairs.max_cutoff(), 0.3);
  compute(s, bonds_only<2>(), list);
  const std::size_t a = index_of(s, 1), b = index_of(s, 2);
  const double r = 1.5, f = -k * (r - r0);    // along r_a - r_b, i.e. attractive when stretched
  const double ux = -1.2 / r, uy = -0.9 / r;  // unit vector from b to a
  EXPECT_NEAR(s.particles.f[0][a], f * ux, 1e-13);
  EXPECT_NEAR(s.particles.f[1][a], f * uy, 1e-13);
  EXPECT_EQ(s.particles.f[0][b], -s.particles.f[0][a]);
  EXPECT_EQ(s.particles.f[1][b], -s.particles.f[1][a]);
  EXPECT_NEAR(s.particles.pe[a], 0.25 * k * (r - r0) * (r - r0), 1e-13);
  EXPECT_EQ(s.particles.pe[a], s.particles.pe[b]);
  // Virial r_ab (x) F_a, half to each: xx, yy, xy.
  const double dx = -1.2, dy = -0.9;
  EXPECT_NEAR(s.particles.virial[0][a], 0.5 * dx * f * ux, 1e-13);
  EXPECT_NEAR(s.particles.virial[1][a], 0.5 * dy * f * uy, 1e-13);
  EXPECT_NEAR(s.particles.virial[2][a], 0.5 * dx * f * uy, 1e-13);
  EXPECT_EQ(s.particles.virial[2][b], s.particles.virial[2][a]);
}

// A jiggled fcc patch with springs to its 12 nearest neighbours.
System<3> jiggled_network(unsigned seed, Boundary boundary = Boundary::kOpen) {
  System<3> s =
      open_system<3>(boundary == Boundary::kPeriodic ? 4.0 * std::sqrt(2.0) : 12.0, boundary);
  std::mt19937_64 gen(seed);
  std::uniform_real_distribution<double> jiggle(-0.08, 0.08);
  const double a = std::sqrt(2.0);  // fcc spacing 1
  const Vec<3> basis[4] = {{{0, 0, 0}}, {{0.5, 0.5, 0}}, {{0.5, 0, 0.5}}, {{0, 0.5, 0.5}}};
  std::int64_t id = 1;
  const int cells = boundary == Boundary::kPeriodic ? 4 : 3;  // 256 or 108 particles
  for (int i = 0; i < cells; ++i)
    for (int j = 0; j < cells; ++j)
      for (int l = 0; l < cells; ++l)
        for (const Vec<3>& b : basis) {
          Vec<3> r{{(i + b[0]) * a + 0.3, (j + b[1]) * a + 0.3, (l + b[2]) * a + 0.3}};
          s.particles.add(r, {}, static_cast<int>(id % 2), id);
          ++id;
        }
  Bond proto = spring(0, 0, 1.0, 30.0);
  s.bonds = bond_neighbours(s.particles, 0, s.particles.n_local(), s.box, 1.2, proto);
  for (std::size_t i = 0; i < s.particles.n_local(); ++i)
    for (int d = 0; d < 3; ++d) {
      s.particles.x[d][i] += jiggle(gen);
      if (boundary == Boundary::kPeriodic)
        s.particles.x[d][i] = std::fmod(s.particles.x[d][i] + s.box.hi[d], s.box.hi[d]);
    }
  return s;
}

TEST(BondForce, ForcesAreMinusTheGradientOfTheEnergy) {
  for (const Boundary boundary : {Boundary::kOpen, Boundary::kPeriodic}) {
    const System<3> reference = jiggled_network(3, boundary);
    ASSERT_GT(reference.bonds.size(), 100u);
    const ForceField<3> forces = bonds_only<3>();
    System<3> s = reference;
    NeighborList<3> list(s.pairs.max_cutoff(), 0.3);
    compute(s, forces, list);
    // Particles are re-sorted by the rebuild: compare by id.
    for (std::size_t n = 0; n < reference.particles.n_local(); n += 11) {
      const std::int64_t id = reference.particles.id[n];
      for (int d = 0; d < 3; ++d) {
        const double h = 1e-6;
        System<3> plus = reference, minus = reference;
        plus.particles.x[d][n] += h;
        minus.particles.x[d][n] -= h;
        NeighborList<3> lp(s.pairs.max_cutoff(), 0.3), lm(s.pairs.max_cutoff(), 0.3);
        compute(plus, forces, lp);
        compute(minus, forces, lm);
        const double fd = -(total_energy(plus) - total_energy(minus)) / (2.0 * h);
        EXPECT_NEAR(s.particles.f[d][index_of(s, id)], fd, 1e-6 * (1.0 + std::abs(fd)))
            << "particle " << id << " axis " << d << " boundary " << to_string(boundary);
      }
    }
  }
}

TEST(BondForce, DashpotActsOnlyOnTheRelativeVelocityAlongTheBond) {
  System<2> s = open_system<2>(20.0);
  const double c = 0.7;
  s.particles.add({{5.0, 5.0}}, {{0.3, 2.0}}, 0, 1);  // the bond is along x, at rest length
  s.particles.add({{6.0, 5.0}}, {{-0.2, -1.0}}, 0, 2);
  s.bonds.push_back(spring(1, 2, 1.0, 10.0, c));
  NeighborList<2> list(s.pairs.max_cutoff(), 0.3);
  compute(s, bonds_only<2>(), list);
  const std::size_t a = index_of(s, 1), b = index_of(s, 2);
  // (v_a - v_b) . u = 0.5 along x: F_a = -c 0.5 x; the transverse velocities do nothing.
  EXPECT_NEAR(s.particles.f[0][a], -c * 0.5, 1e-15);
  EXPECT_EQ(s.particles.f[1][a], 0.0);
  EXPECT_EQ(s.particles.f[0][b], -s.particles.f[0][a]);
  EXPECT_EQ(s.particles.pe[a], 0.0);  // at rest length, and the dashpot stores nothing
}

TEST(BondForce, BondedPartnersFeelOnlyTheSpringWhenLennardJonesIsExcluded) {
  for (const double r : {0.85, 1.0, 1.12, 1.6, 2.4}) {
    System<2> s = open_system<2>(20.0);
    s.particles.add({{5.0, 5.0}}, {}, 0, 1);
    s.particles.add({{5.0 + r * 0.6, 5.0 + r * 0.8}}, {}, 1, 2);
    s.particles.add({{9.0, 9.0}}, {}, 0, 3);  // unbonded, out of range
    const double k = 25.0, r0 = 1.1;
    s.bonds.push_back(spring(1, 2, r0, k));
    ForceField<2> forces;
    forces.add(std::make_unique<PairForce<2, LennardJones>>(s.pairs));
    forces.add(std::make_unique<BondForce<2>>(s.pairs));
    NeighborList<2> list(s.pairs.max_cutoff(), 0.3);
    compute(s, forces, list);
    const std::size_t a = index_of(s, 1);
    const double spring_force = -k * (r - r0);
    EXPECT_NEAR(s.particles.f[0][a], -spring_force * 0.6, 1e-12) << "r = " << r;
    EXPECT_NEAR(s.particles.f[1][a], -spring_force * 0.8, 1e-12) << "r = " << r;
    EXPECT_NEAR(total_energy(s), 0.5 * k * (r - r0) * (r - r0), 1e-12) << "r = " << r;
    double w = 0.0;
    for (std::size_t i = 0; i < 3; ++i) w += s.particles.virial[0][i] + s.particles.virial[1][i];
    EXPECT_NEAR(w, r * spring_force, 1e-12) << "r = " << r;  // r . F_a = r F(r)

    // Without the exclusion, LJ acts as well.
    s.bonds[0].exclude_lj = false;
    compute(s, forces, list);
    const auto lj = LennardJones::evaluate(r * r, LennardJones::prepare(s.pairs(0, 1)));
    const double expected = spring_force + (r < 2.5 ? lj.force_over_r * r : 0.0);
    EXPECT_NEAR(s.particles.f[1][index_of(s, 1)], -expected * 0.8, 1e-11) << "r = " << r;
  }
}

TEST(BondForce, BondedPartnersAreExcludedWhateverTheirPairPotential) {
  // Morse between the partners, and the list leaves the pair out: only the spring acts.
  System<2> s = open_system<2>(20.0);
  s.pairs.set(0, 1,
              resolve_pair("morse",
                           std::vector<std::pair<std::string, double>>{
                               {"d0", 2.0}, {"alpha", 3.0}, {"r0", 1.0}, {"cutoff", 2.5}},
                           s.pairs(0, 1), 2.5, false));
  s.particles.add({{5.0, 5.0}}, {}, 0, 1);
  s.particles.add({{5.9, 5.0}}, {}, 1, 2);
  const double k = 25.0, r0 = 1.1;
  s.bonds.push_back(spring(1, 2, r0, k));
  ForceField<2> forces;
  forces.add(make_pair_force<2>(s.pairs));
  forces.add(std::make_unique<BondForce<2>>(s.pairs));
  NeighborList<2> list(s.pairs.max_cutoff(), 0.3);
  compute(s, forces, list);
  EXPECT_EQ(list.count(index_of(s, 1)), 0u);
  EXPECT_NEAR(s.particles.f[0][index_of(s, 1)], k * (0.9 - r0), 1e-12);
  EXPECT_NEAR(total_energy(s), 0.5 * k * (0.9 - r0) * (0.9 - r0), 1e-12);
}

TEST(BondForce, ABreakingBondGivesItsPairInteractionBackInTheStepItBreaks) {
  System<2> s = open_system<2>(20.0);
  s.particles.add({{5.0, 5.0}}, {}, 0, 1);
  s.particles.add({{6.25, 5.0}}, {}, 0, 2);  // strain 0.25 > 0.2: breaks at once
  Bond bond = spring(1, 2, 1.0, 10.0);
  bond.break_strain = 0.2;
  s.bonds.push_back(bond);
  ForceField<2> forces;
  forces.add(make_pair_force<2>(s.pairs));
  forces.add(std::make_unique<BondForce<2>>(s.pairs));
  NeighborList<2> list(s.pairs.max_cutoff(), 0.3);
  compute(s, forces, list);
  const PairTerm lj = LennardJones::evaluate(1.25 * 1.25, LennardJones::prepare(s.pairs(0, 0)));
  ASSERT_TRUE(s.bonds[0].broken);
  EXPECT_EQ(list.count(index_of(s, 1)), 0u);  // still excluded in this step's list ...
  EXPECT_EQ(s.particles.f[0][index_of(s, 1)], -lj.force_over_r * 1.25);  // ... yet LJ acts
  EXPECT_EQ(total_energy(s), lj.energy);
  EXPECT_EQ(s.exclusion_changes, 1);

  // The next update rebuilds with the pair in the list, and the pair loop gives the same.
  EXPECT_TRUE(list.stale(s));  // a bond broke: the exclusions changed
  macromd::testing::rebuild(s, list);
  EXPECT_EQ(list.count(index_of(s, 1)), 1u);
  forces.compute(s, list, true);
  EXPECT_EQ(s.particles.f[0][index_of(s, 1)], -lj.force_over_r * 1.25);
  EXPECT_EQ(total_energy(s), lj.energy);
  EXPECT_EQ(s.exclusion_changes, 1);
}

TEST(BondForce, PeriodicBondReachesTheNearestCopyOfItsPartner) {
  System<2> s = open_system<2>(10.0, Boundary::kPeriodic);
  s.particles.add({{0.3, 5.0}}, {}, 0, 1);
  s.particles.add({{9.5, 5.4}}, {}, 0, 2);  // nearest image at (-0.5, 5.4): r = sqrt(0.8)
  const double k = 10.0, r0 = 0.7, r = std::sqrt(0.8);
  s.bonds.push_back(spring(1, 2, r0, k));
  NeighborList<2> list(s.pairs.max_cutoff(), 0.3);
  compute(s, bonds_only<2>(), list);
  ASSERT_GT(s.particles.n_ghost(), 0u);
  const std::size_t a = index_of(s, 1), b = index_of(s, 2);
  const double f = -k * (r - r0);
  EXPECT_NEAR(s.particles.f[0][a], f * 0.8 / r, 1e-13);
  EXPECT_NEAR(s.particles.f[1][a], f * -0.4 / r, 1e-13);
  EXPECT_EQ(s.particles.f[0][b], -s.particles.f[0][a]);
  EXPECT_NEAR(total_energy(s), 0.5 * k * (r - r0) * (r - r0), 1e-13);
}

TEST(BondForce, BondBreaksForGoodOnceItsStrainExceedsTheLimit) {
  System<2> s = open_system<2>(20.0);
  s.particles.add({{5.0, 5.0}}, {}, 0, 1);
  s.particles.add({{6.19, 5.0}}, {}, 0, 2);  // strain 0.19
  Bond bond = spring(1, 2, 1.0, 10.0);
  bond.break_strain = 0.2;
  s.bonds.push_back(bond);
  const ForceField<2> forces = bonds_only<2>();
  NeighborList<2> list(s.pairs.max_cutoff(), 0.3);
  compute(s, forces, list);
  EXPECT_FALSE(s.bonds[0].broken);
  EXPECT_NEAR(s.particles.f[0][index_of(s, 1)], 10.0 * 0.19, 1e-12);
  EXPECT_EQ(s.broken_bonds(), 0u);

  s.particles.x[0][index_of(s, 2)] = 6.21;  // strain 0.21
  compute(s, forces, list);
  EXPECT_TRUE(s.bonds[0].broken);
  EXPECT_EQ(s.broken_bonds(), 1u);
  EXPECT_EQ(s.particles.f[0][index_of(s, 1)], 0.0);
  EXPECT_EQ(total_energy(s), 0.0);

  s.particles.x[0][index_of(s, 2)] = 6.0;  // back at rest length: stays broken
  compute(s, forces, list);
  EXPECT_TRUE(s.bonds[0].broken);
  EXPECT_EQ(s.particles.f[0][index_of(s, 1)], 0.0);
}

TEST(BondForce, CompressionNeverBreaksABond) {
  System<2> s = open_system<2>(20.0);
  s.particles.add({{5.0, 5.0}}, {}, 0, 1);
  s.particles.add({{5.5, 5.0}}, {}, 0, 2);  // strain -0.5
  Bond bond = spring(1, 2, 1.0, 10.0);
  bond.break_strain = 0.0;
  s.bonds.push_back(bond);
  NeighborList<2> list(s.pairs.max_cutoff(), 0.3);
  compute(s, bonds_only<2>(), list);
  EXPECT_FALSE(s.bonds[0].broken);
}

TEST(BondForce, BondOfAParticleThatLeftThroughAnOpenFaceExertsNothing) {
  System<2> s = open_system<2>(20.0);
  s.particles.add({{19.5, 5.0}}, {}, 0, 1);
  s.particles.add({{18.7, 5.0}}, {}, 0, 2);
  s.particles.add({{10.0, 5.0}}, {}, 0, 3);
  s.bonds.push_back(spring(1, 2, 1.0, 10.0));
  s.bonds.push_back(spring(2, 3, 8.0, 10.0));
  const ForceField<2> forces = bonds_only<2>();
  NeighborList<2> list(s.pairs.max_cutoff(), 0.3);
  compute(s, forces, list);
  EXPECT_NEAR(s.particles.f[0][index_of(s, 1)], 10.0 * 0.2, 1e-12);
  s.particles.x[0][index_of(s, 1)] = 20.5;  // out through the open face
  compute(s, forces, list);
  ASSERT_EQ(s.particles.n_local(), 2u);
  EXPECT_NEAR(s.particles.f[0][index_of(s, 2)], -10.0 * 0.7, 1e-12);  // only bond 2-3 acts
  EXPECT_FALSE(s.bonds[0].broken);                                    // gone, not broken
}

TEST(BondForce, FollowsItsParticlesThroughReordering) {
  System<3> s = jiggled_network(5);
  const ForceField<3> forces = bonds_only<3>();
  NeighborList<3> list(s.pairs.max_cutoff(), 0.3);
  compute(s, forces, list);
  std::vector<std::pair<std::int64_t, double>> before;
  for (std::size_t i = 0; i < s.particles.n_local(); ++i)
    before.emplace_back(s.particles.id[i], s.particles.f[2][i]);
  // Reverse the particles' order: a new build must find every partner again.
  std::vector<std::uint32_t> order(s.particles.n_local());
  for (std::size_t k = 0; k < order.size(); ++k)
    order[k] = static_cast<std::uint32_t>(order.size() - 1 - k);
  s.particles.clear_ghosts();
  s.particles.permute(order);
  compute(s, forces, list);
  for (const auto& [id, f] : before) EXPECT_EQ(s.particles.f[2][index_of(s, id)], f) << id;
}

TEST(BondForce, ResultsAreBitwiseIdenticalForAnyThreadCount) {
  const int threads = omp_get_max_threads();
  std::vector<System<3>> results;
  for (const int t : {1, 2, 3}) {
    omp_set_num_threads(t);
    System<3> s = jiggled_network(9, Boundary::kPeriodic);
    for (Bond& b : s.bonds) {
      b.break_strain = 0.05;  // some break, some do not
      b.damping = 0.3;
    }
    for (std::size_t i = 0; i < s.particles.n_local(); ++i) s.particles.v[0][i] = 0.01 * i;
    ForceField<3> forces;
    forces.add(std::make_unique<PairForce<3, LennardJones>>(s.pairs));
    forces.add(std::make_unique<BondForce<3>>(s.pairs));
    NeighborList<3> list(s.pairs.max_cutoff(), 0.3);
    compute(s, forces, list);
    results.push_back(std::move(s));
  }
  omp_set_num_threads(threads);
  const System<3>& first = results.front();
  EXPECT_GT(first.broken_bonds(), 0u);
  EXPECT_LT(first.broken_bonds(), first.bonds.size());
  for (const System<3>& s : results) {
    EXPECT_EQ(s.broken_bonds(), first.broken_bonds());
    for (std::size_t k = 0; k < s.bonds.size(); ++k)
      EXPECT_EQ(s.bonds[k].broken, first.bonds[k].broken);
    for (int d = 0; d < 3; ++d) EXPECT_EQ(s.particles.f[d], first.particles.f[d]);
    EXPECT_EQ(s.particles.pe, first.particles.pe);
    for (int c = 0; c < 6; ++c) EXPECT_EQ(s.particles.virial[c], first.particles.virial[c]);
  }
}

TEST(BondNeighbours, BondsASquareLatticesNearestNeighboursAndDiagonals) {
  System<2> s = open_system<2>(20.0);
  std::int64_t id = 1;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 4; ++j) s.particles.add({{2.0 + 1.1 * i, 3.0 + 1.1 * j}}, {}, 0, id++);
  const std::size_t n = s.particles.n_local();
  EXPECT_NEAR(nearest_neighbour_spacing(s.particles, 0, n, s.box), 1.1, 1e-12);
  const Bond proto = spring(0, 0, 0.0, 1.0);
  EXPECT_EQ(bond_neighbours(s.particles, 0, n, s.box, 1.2 * 1.1, proto).size(),
            5u * 3 + 4u * 4);  // rows and columns
  const auto with_diagonals = bond_neighbours(s.particles, 0, n, s.box, 1.5 * 1.1, proto);
  EXPECT_EQ(with_diagonals.size(), 5u * 3 + 4u * 4 + 2u * 4 * 3);
  for (const Bond& b : with_diagonals) {
    EXPECT_LT(b.a, b.b);
    EXPECT_TRUE(std::abs(b.rest_length - 1.1) < 1e-12 ||
                std::abs(b.rest_length - 1.1 * std::sqrt(2.0)) < 1e-12);
  }
}

TEST(BondNeighbours, BondsAcrossPeriodicFacesToTheNearestImage) {
  System<2> s = open_system<2>(10.0, Boundary::kPeriodic);
  std::int64_t id = 1;
  for (int i = 0; i < 10; ++i) s.particles.add({{0.5 + i, 5.0}}, {}, 0, id++);  // a closed ring
  const auto bonds =
      bond_neighbours(s.particles, 0, s.particles.n_local(), s.box, 1.2, spring(0, 0, 0, 1));
  ASSERT_EQ(bonds.size(), 10u);
  EXPECT_EQ(bonds[1].a, 1);
  EXPECT_EQ(bonds[1].b, 10);  // 0.5 and 9.5 are 1 apart through the face
  EXPECT_NEAR(bonds[1].rest_length, 1.0, 1e-12);
}

}  // namespace
}  // namespace macromd
