// The elastic constants that [units] matches a material to, checked against the engine itself:
// a periodic crystal at the computed zero-pressure spacing has zero virial stress, and a small
// uniaxial strain gives the stresses C11 and C12 predict, measured from the engine's own
// per-particle virials (the same pair loop a run uses, not the lattice sum again).
#include "macromd/analysis/lattice_elasticity.hpp"

#include <gtest/gtest.h>

#include <array>
#include <memory>

#include "support/test_systems.hpp"

namespace macromd {
namespace {

template <int D>
class VirialProbe final : public Observer<D> {
 public:
  explicit VirialProbe(std::array<double, kSymComponents<D>>* sum) : Observer<D>(1), sum_(sum) {}
  void observe(const System<D>& system, const StepInfo<D>&) override {
    sum_->fill(0.0);
    for (int c = 0; c < kSymComponents<D>; ++c)
      for (std::size_t i = 0; i < system.particles.n_local(); ++i)
        (*sum_)[c] += system.particles.virial[c][i];
  }

 private:
  std::array<double, kSymComponents<D>>* sum_;
};

// The static stress tensor -W / V of a periodic crystal of `cells` unit cells at
// nearest-neighbour distance `spacing`, stretched along x by (1 + strain), from the engine.
template <int D>
std::array<double, kSymComponents<D>> engine_stress(LatticeKind kind, double spacing, double strain,
                                                    int cells) {
  Lattice<D> lattice;
  lattice.kind = kind;
  lattice.a = kind == LatticeKind::kFcc ? spacing * std::sqrt(2.0) : spacing;
  const Vec<D> cell = lattice.cell();
  System<D> system;
  system.pairs = PairTable({Species{"a", 1.0, 1.0, 1.0}}, 2.5);
  Vec<D> lo{}, hi;
  for (int d = 0; d < D; ++d) hi[d] = cells * cell[d];
  system.box.lo = lo;
  system.box.hi = hi;
  system.box.hi[0] *= 1.0 + strain;
  std::int64_t id = 1;
  for (Vec<D> r : lattice.points(lo, hi, lo)) {
    r[0] *= 1.0 + strain;
    system.particles.add(r, Vec<D>{}, 0, id++);
  }
  double volume = 1.0;
  for (int d = 0; d < D; ++d) volume *= system.box.length(d);
  std::array<double, kSymComponents<D>> virial{};
  ForceField<D> forces = testing::lj_forces(system);
  Simulation<D> sim(std::move(system), std::move(forces), EngineSettings{});
  sim.add_observer(std::make_unique<VirialProbe<D>>(&virial));
  sim.setup();
  for (double& w : virial) w = -w / volume;
  return virial;
}

TEST(LatticeElasticity, HexZeroPressureSpacingIsStressFreeInTheEngine) {
  const PairParams pair{1.0, 1.0, 2.5};
  const double a0 = zero_pressure_spacing(LatticeKind::kHex, pair);
  EXPECT_NEAR(a0, 1.1132, 1e-4);
  const auto stress = engine_stress<2>(LatticeKind::kHex, a0, 0.0, 12);
  std::printf("hex a0 = %.8f sigma: engine stress xx %.3g yy %.3g xy %.3g\n", a0, stress[0],
              stress[1], stress[2]);
  for (double s : stress) EXPECT_NEAR(s, 0.0, 1e-9);
  EXPECT_NEAR(lattice_elasticity(LatticeKind::kHex, a0, pair, 1.0).pressure, 0.0, 1e-10);
}

TEST(LatticeElasticity, HexC11AndC12MatchTheEngineUnderUniaxialStrain) {
  const PairParams pair{1.0, 1.0, 2.5};
  const double a0 = zero_pressure_spacing(LatticeKind::kHex, pair);
  const LatticeElasticity e = lattice_elasticity(LatticeKind::kHex, a0, pair, 1.0);
  constexpr double h = 1e-5;
  const auto plus = engine_stress<2>(LatticeKind::kHex, a0, h, 12);
  const auto minus = engine_stress<2>(LatticeKind::kHex, a0, -h, 12);
  const double c11 = (plus[0] - minus[0]) / (2 * h), c12 = (plus[1] - minus[1]) / (2 * h);
  std::printf("hex: C11 lattice sum %.6f engine %.6f; C12 %.6f engine %.6f\n", e.c11, c11, e.c12,
              c12);
  EXPECT_NEAR(c11, e.c11, 1e-5 * e.c11);
  EXPECT_NEAR(c12, e.c12, 1e-5 * e.c11);
  EXPECT_NEAR(plus[2], 0.0, 1e-8);
  // Isotropy and the Cauchy relation of a central-force triangular lattice: C11 = 3 C12 = 3 C66.
  EXPECT_NEAR(e.c11, 3.0 * e.c12, 1e-9 * e.c11);
  EXPECT_NEAR(e.c12, e.c44, 1e-12 * e.c11);
  EXPECT_NEAR(e.youngs_modulus(), 8.0 / 9.0 * e.c11, 1e-9 * e.c11);
  // The documented constants (docs/units.md).
  EXPECT_NEAR(e.c11, 83.4995, 1e-4);
  EXPECT_NEAR(e.sound_speed(), 9.46631, 1e-5);
}

TEST(LatticeElasticity, FccC11AndC12MatchTheEngineUnderUniaxialStrain) {
  const PairParams pair{1.0, 1.0, 2.5};
  const double a0 = zero_pressure_spacing(LatticeKind::kFcc, pair);
  const LatticeElasticity e = lattice_elasticity(LatticeKind::kFcc, a0, pair, 1.0);
  const auto rest = engine_stress<3>(LatticeKind::kFcc, a0, 0.0, 5);
  for (int c = 0; c < 6; ++c) EXPECT_NEAR(rest[c], 0.0, 1e-9) << c;
  constexpr double h = 1e-5;
  const auto plus = engine_stress<3>(LatticeKind::kFcc, a0, h, 5);
  const auto minus = engine_stress<3>(LatticeKind::kFcc, a0, -h, 5);
  const double c11 = (plus[0] - minus[0]) / (2 * h), c12 = (plus[1] - minus[1]) / (2 * h);
  std::printf("fcc a0 = %.8f: C11 lattice sum %.6f engine %.6f; C12 %.6f engine %.6f\n", a0, e.c11,
              c11, e.c12, c12);
  EXPECT_NEAR(c11, e.c11, 1e-5 * e.c11);
  EXPECT_NEAR(c12, e.c12, 1e-5 * e.c11);
  EXPECT_NEAR((plus[2] - minus[2]) / (2 * h), e.c12, 1e-5 * e.c11);  // zz like yy: cubic
  EXPECT_NEAR(e.c12, e.c44, 1e-12 * e.c11);
  EXPECT_NEAR(a0, 1.09574, 1e-5);
  EXPECT_NEAR(e.c11, 97.7121, 1e-4);
}

TEST(LatticeElasticity, ScalesWithEpsilonAndSigmaOfThePair) {
  // Moduli go as epsilon / sigma^D at the same spacing in sigma; the sound speed as
  // sqrt(epsilon / m).
  const PairParams unit{1.0, 1.0, 2.5}, other{3.0, 2.0, 5.0};
  const double a0 = zero_pressure_spacing(LatticeKind::kHex, unit);
  EXPECT_NEAR(zero_pressure_spacing(LatticeKind::kHex, other), 2.0 * a0, 1e-12);
  const LatticeElasticity e1 = lattice_elasticity(LatticeKind::kHex, a0, unit, 1.0);
  const LatticeElasticity e2 = lattice_elasticity(LatticeKind::kHex, 2.0 * a0, other, 5.0);
  EXPECT_NEAR(e2.c11, e1.c11 * 3.0 / 4.0, 1e-10 * e1.c11);
  EXPECT_NEAR(e2.sound_speed(), e1.sound_speed() * std::sqrt(3.0 / 5.0), 1e-10);
}

TEST(LatticeElasticity, RefusesLatticesWithoutConstants) {
  EXPECT_THROW((void)lattice_elasticity(LatticeKind::kSquare, 1.1, PairParams{}, 1.0),
               std::invalid_argument);
}

}  // namespace
}  // namespace macromd
