// Lennard-Jones 12/6 evaluator: analytic values and force = -dE/dr by central differences.
#include "macromd/force/lennard_jones.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace macromd {
namespace {

TEST(LennardJones, MinimumIsMinusEpsilonPlusShiftAtTwoToTheSixthSigma) {
  const PairParams pp{0.7, 1.3, 3.0};
  const auto p = LennardJones::prepare(pp);
  const double r_min = std::pow(2.0, 1.0 / 6.0) * pp.sigma;
  const PairTerm t = LennardJones::evaluate(r_min * r_min, p);
  const double shift = 4.0 * 0.7 * (std::pow(1.3 / 3.0, 12) - std::pow(1.3 / 3.0, 6));
  EXPECT_NEAR(t.energy, -0.7 - shift, 1e-14);
  EXPECT_NEAR(t.force_over_r, 0.0, 1e-13);
}

TEST(LennardJones, EnergyIsZeroAtSigmaBeforeShiftAndZeroAtCutoffAfter) {
  const PairParams pp{1.0, 1.0, 2.5};
  const auto p = LennardJones::prepare(pp);
  EXPECT_NEAR(LennardJones::evaluate(1.0, p).energy, -p.shift, 1e-15);
  EXPECT_NEAR(LennardJones::evaluate(2.5 * 2.5, p).energy, 0.0, 1e-15);
  // The shift at rc = 2.5 sigma, as LAMMPS prints it for pair_modify shift yes.
  EXPECT_NEAR(p.shift, -0.016316891136, 1e-12);
}

TEST(LennardJones, ForceIsMinusEnergyGradientForManyDistancesAndPairs) {
  const PairParams pairs[] = {{1.0, 1.0, 2.5}, {0.5, 1.2, 3.0}, {2.0, 0.8, 2.0}, {1.5, 1.1, 2.75}};
  for (const PairParams& pp : pairs) {
    const auto p = LennardJones::prepare(pp);
    for (double r = 0.85 * pp.sigma; r < pp.cutoff - 1e-3; r += 0.01) {
      const double h = 1e-6 * r;
      const double e_plus = LennardJones::evaluate((r + h) * (r + h), p).energy;
      const double e_minus = LennardJones::evaluate((r - h) * (r - h), p).energy;
      const double force = -(e_plus - e_minus) / (2.0 * h);  // F(r) = -dE/dr
      const double analytic = LennardJones::evaluate(r * r, p).force_over_r * r;
      EXPECT_NEAR(analytic, force, 1e-6 * (1.0 + std::abs(force)))
          << "eps " << pp.epsilon << " sigma " << pp.sigma << " r " << r;
    }
  }
}

}  // namespace
}  // namespace macromd
