// The pair loop over the neighbour table, on whole systems: forces are minus the gradient of
// the brute-force total energy, they sum to zero (Newton's third law), and the tallied energy
// equals the brute-force energy.
#include "macromd/force/pair_force.hpp"

#include <gtest/gtest.h>

#include "support/test_systems.hpp"

namespace macromd {
namespace {

using testing::add_random_particles;
using testing::brute_force_energy;
using testing::lj_forces;

template <int D>
System<D> mixture(std::array<Boundary, D> boundary, int count, unsigned seed) {
  System<D> s;
  for (int d = 0; d < D; ++d) {
    s.box.lo[d] = -2.0;
    s.box.hi[d] = D == 2 ? 14.0 : 8.0;
    s.box.boundary[d] = boundary[d];
  }
  s.pairs = PairTable(
      {Species{"a", 1.0, 1.0, 1.0}, Species{"b", 2.0, 0.6, 1.3}, Species{"c", 0.5, 1.4, 0.9}}, 2.5);
  s.pairs.set(0, 2, PairParams{0.8, 1.05, 2.2});
  add_random_particles(s, count, 0.95, seed, 3);
  return s;
}

template <int D>
void compute(System<D>& s, NeighborList<D>& list) {
  testing::rebuild(s, list);
  lj_forces(s).compute(s, list, true);
}

template <int D>
void check_gradient(std::array<Boundary, D> boundary, int count) {
  System<D> s = mixture<D>(boundary, count, 7);
  NeighborList<D> list(s.pairs.max_cutoff(), 0.3);
  compute(s, list);
  double tallied = 0.0;
  for (std::size_t i = 0; i < s.particles.n_local(); ++i) tallied += s.particles.pe[i];
  EXPECT_NEAR(tallied, brute_force_energy(s), 1e-10 * (1.0 + std::abs(tallied)));

  // Central differences of the brute-force energy for a sample of particles and axes.
  const System<D> reference = s;
  for (std::size_t i = 0; i < s.particles.n_local(); i += 7) {
    for (int d = 0; d < D; ++d) {
      const double h = 1e-6;
      System<D> plus = reference, minus = reference;
      plus.particles.x[d][i] += h;
      minus.particles.x[d][i] -= h;
      const double fd = -(brute_force_energy(plus) - brute_force_energy(minus)) / (2.0 * h);
      EXPECT_NEAR(reference.particles.f[d][i], fd, 1e-5 * (1.0 + std::abs(fd)))
          << "particle " << reference.particles.id[i] << " axis " << d;
    }
  }
}

TEST(PairForce, ForcesAreMinusGradientOfEnergyPeriodic2D) {
  check_gradient<2>({Boundary::kPeriodic, Boundary::kPeriodic}, 150);
}
TEST(PairForce, ForcesAreMinusGradientOfEnergyMixedBoundaries2D) {
  check_gradient<2>({Boundary::kPeriodic, Boundary::kReflecting}, 150);
}
TEST(PairForce, ForcesAreMinusGradientOfEnergyPeriodic3D) {
  check_gradient<3>({Boundary::kPeriodic, Boundary::kPeriodic, Boundary::kPeriodic}, 250);
}
TEST(PairForce, ForcesAreMinusGradientOfEnergyOpenAndPeriodic3D) {
  check_gradient<3>({Boundary::kOpen, Boundary::kPeriodic, Boundary::kReflecting}, 250);
}

template <int D>
void check_newton(std::array<Boundary, D> boundary) {
  System<D> s = mixture<D>(boundary, D == 2 ? 200 : 300, 11);
  NeighborList<D> list(s.pairs.max_cutoff(), 0.3);
  compute(s, list);
  Vec<D> total{};
  double scale = 0.0;
  for (std::size_t i = 0; i < s.particles.n_local(); ++i)
    for (int d = 0; d < D; ++d) {
      total[d] += s.particles.f[d][i];
      scale += std::abs(s.particles.f[d][i]);
    }
  for (int d = 0; d < D; ++d) EXPECT_LE(std::abs(total[d]), 1e-12 * scale) << "axis " << d;
}

TEST(PairForce, ForcesSumToZero2D) { check_newton<2>({Boundary::kPeriodic, Boundary::kOpen}); }
TEST(PairForce, ForcesSumToZero3D) {
  check_newton<3>({Boundary::kPeriodic, Boundary::kPeriodic, Boundary::kPeriodic});
}

TEST(PairForce, VirialTraceMatchesSumOfPairTerms) {
  System<2> s = mixture<2>({Boundary::kPeriodic, Boundary::kPeriodic}, 120, 5);
  NeighborList<2> list(s.pairs.max_cutoff(), 0.3);
  compute(s, list);
  double trace = 0.0;
  for (std::size_t i = 0; i < s.particles.n_local(); ++i)
    trace += s.particles.virial[0][i] + s.particles.virial[1][i];
  // W = sum over pairs r . f = sum over pairs F(r) r, by the minimum image (box > 2 rc).
  double expected = 0.0;
  const auto& p = s.particles;
  for (std::size_t i = 0; i < p.n_local(); ++i)
    for (std::size_t j = i + 1; j < p.n_local(); ++j) {
      const auto pp = LennardJones::prepare(s.pairs(p.species[i], p.species[j]));
      double r2 = 0.0;
      for (int d = 0; d < 2; ++d) {
        double dx = p.x[d][i] - p.x[d][j];
        dx -= s.box.length(d) * std::round(dx / s.box.length(d));
        r2 += dx * dx;
      }
      if (r2 < pp.rc2) expected += LennardJones::evaluate(r2, pp).force_over_r * r2;
    }
  EXPECT_NEAR(trace, expected, 1e-10 * (1.0 + std::abs(expected)));
}

}  // namespace
}  // namespace macromd
