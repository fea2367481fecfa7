// Every registered pair potential against its analytic energy, the force against a central
// finite difference of the energy, the shift (E(rc) = 0), and the schema: defaults, required
// parameters, and the cutoff inside the repulsive core.
#include "macromd/force/potentials.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "macromd/force/make_pair_force.hpp"
#include "macromd/force/pair_force.hpp"
#include "macromd/neighbor/neighbor_list.hpp"
#include "support/test_systems.hpp"

namespace macromd {
namespace {

using Given = std::vector<std::pair<std::string, double>>;

// The pair with mixed epsilon 1.2, sigma 1.1 and simulation.cutoff 2.5.
PairParams mixed() { return PairParams{1.2, 1.1, 2.75}; }

PairParams resolve(std::string_view potential, const Given& given, bool allow_short = false) {
  return resolve_pair(potential, given, mixed(), 2.5, allow_short);
}

// E(r) from the formulas of the headers, written out anew (unshifted).
double lj(double r, double eps, double sigma) {
  return 4.0 * eps * (std::pow(sigma / r, 12) - std::pow(sigma / r, 6));
}
double mie(double r, double eps, double sigma, double n, double m) {
  const double c = n / (n - m) * std::pow(n / m, m / (n - m));
  return c * eps * (std::pow(sigma / r, n) - std::pow(sigma / r, m));
}
double morse(double r, double d0, double alpha, double r0) {
  return d0 * (std::exp(-2.0 * alpha * (r - r0)) - 2.0 * std::exp(-alpha * (r - r0)));
}

// E and F/r through the loop's own arithmetic.
PairTerm term(const PairParams& p, double r) {
  PairTable table({Species{"a", 1.0, p.epsilon, p.sigma}}, 2.5);
  table.set(0, 0, p);
  return PairEvaluator(table)(0, 0, r * r);
}

void expect_matches(const PairParams& p, const std::function<double(double)>& energy,
                    const std::vector<double>& radii) {
  const double shift = energy(p.cutoff);
  for (const double r : radii) {
    ASSERT_LT(r, p.cutoff);
    const PairTerm t = term(p, r);
    EXPECT_NEAR(t.energy, energy(r) - shift, 1e-12 * std::max(1.0, std::abs(energy(r))))
        << p.potential << " at r = " << r;
    const double h = 1e-6;
    const double force = -(term(p, r + h).energy - term(p, r - h).energy) / (2.0 * h);
    EXPECT_NEAR(t.force_over_r * r, force, 1e-6 * std::max(1.0, std::abs(force)))
        << p.potential << " at r = " << r;
  }
  // Shifted to zero at the cutoff, and nothing beyond it.
  EXPECT_NEAR(term(p, p.cutoff * (1.0 - 1e-12)).energy, 0.0, 1e-9) << p.potential;
  EXPECT_EQ(term(p, p.cutoff * 1.0001).energy, 0.0) << p.potential;
  EXPECT_EQ(term(p, p.cutoff * 1.0001).force_over_r, 0.0) << p.potential;
}

TEST(Potentials, LennardJonesMatchesItsFormulaAndDefaultsToTheMixedPair) {
  const PairParams p = resolve("lj", {});
  EXPECT_EQ(p.epsilon, 1.2);
  EXPECT_EQ(p.sigma, 1.1);
  EXPECT_EQ(p.cutoff, 2.5 * 1.1);
  expect_matches(p, [](double r) { return lj(r, 1.2, 1.1); }, {0.95, 1.1, 1.234, 2.0, 2.7});
}

TEST(Potentials, MieMatchesItsFormulaAndIsLennardJonesAtTwelveSix) {
  const PairParams p = resolve("mie", {{"n", 14.5}, {"m", 5.5}, {"cutoff", 3.0}});
  EXPECT_EQ(p.epsilon, 1.2);  // mixed
  EXPECT_EQ(p.sigma, 1.1);
  expect_matches(p, [](double r) { return mie(r, 1.2, 1.1, 14.5, 5.5); },
                 {0.9, 1.1, 1.3, 2.2, 2.9});
  // The well depth is epsilon, at r_min = sigma (n/m)^(1/(n-m)).
  const double r_min = 1.1 * std::pow(14.5 / 5.5, 1.0 / 9.0);
  EXPECT_NEAR(mie(r_min, 1.2, 1.1, 14.5, 5.5), -1.2, 1e-12);

  const PairParams twelve_six = resolve("mie", {{"n", 12.0}, {"m", 6.0}});
  EXPECT_EQ(twelve_six.cutoff, 2.5 * 1.1);  // simulation.cutoff * sigma
  const PairParams as_lj = resolve("lj", {});
  for (const double r : {0.97, 1.2, 2.1}) {
    EXPECT_NEAR(term(twelve_six, r).energy, term(as_lj, r).energy, 1e-12);
    EXPECT_NEAR(term(twelve_six, r).force_over_r, term(as_lj, r).force_over_r, 1e-11);
  }
}

TEST(Potentials, MorseMatchesItsFormulaAndNeedsAllFourParameters) {
  const PairParams p =
      resolve("morse", {{"d0", 0.8}, {"alpha", 2.5}, {"r0", 1.2}, {"cutoff", 2.6}});
  expect_matches(p, [](double r) { return morse(r, 0.8, 2.5, 1.2); }, {0.7, 1.0, 1.2, 1.7, 2.5});
  // The minimum is at r0, with depth d0 (before the shift).
  EXPECT_NEAR(term(p, 1.2).force_over_r, 0.0, 1e-14);
  for (const char* missing : {"d0", "alpha", "r0", "cutoff"}) {
    Given given = {{"d0", 0.8}, {"alpha", 2.5}, {"r0", 1.2}, {"cutoff", 2.6}};
    std::erase_if(given, [&](const auto& kv) { return kv.first == missing; });
    try {
      (void)resolve("morse", given);
      ADD_FAILURE() << "morse without " << missing << " was accepted";
    } catch (const ParameterError& e) {
      EXPECT_EQ(e.key, missing);
      EXPECT_NE(std::string(e.what()).find("missing required parameter"), std::string::npos);
    }
  }
}

TEST(Potentials, WcaIsTheRepulsiveLennardJonesCutAtItsMinimum) {
  const PairParams p = resolve("wca", {{"epsilon", 0.7}});
  EXPECT_EQ(p.sigma, 1.1);
  EXPECT_DOUBLE_EQ(p.cutoff, std::pow(2.0, 1.0 / 6.0) * 1.1);
  expect_matches(p, [](double r) { return lj(r, 0.7, 1.1); }, {0.9, 1.0, 1.1, 1.2});
  // E = 4 eps [...] + eps: purely repulsive, zero with zero force at rc.
  for (const double r : {0.9, 1.0, 1.1, 1.2}) EXPECT_GT(term(p, r).force_over_r, 0.0);
  EXPECT_NEAR(term(p, 1.1).energy, 0.7, 1e-12);
}

TEST(Potentials, NoneHasNeitherEnergyNorForce) {
  const PairParams p = resolve("none", {});
  EXPECT_EQ(p.cutoff, 0.0);
  for (const double r : {0.5, 1.0, 2.0}) {
    EXPECT_EQ(term(p, r).energy, 0.0);
    EXPECT_EQ(term(p, r).force_over_r, 0.0);
  }
}

TEST(Potentials, ACutoffInsideTheRepulsiveCoreIsRefusedUnlessAllowed) {
  const auto refused = [](std::string_view potential, const Given& given) {
    try {
      (void)resolve(potential, given);
    } catch (const ParameterError& e) {
      EXPECT_EQ(e.key, "cutoff");
      EXPECT_NE(std::string(e.what()).find("inside the repulsive core"), std::string::npos);
      return true;
    }
    return false;
  };
  EXPECT_TRUE(refused("lj", {{"cutoff", 1.0}}));  // sigma 1.1
  EXPECT_TRUE(refused("mie", {{"n", 12.0}, {"m", 6.0}, {"cutoff", 1.05}}));
  EXPECT_TRUE(refused("morse", {{"d0", 1.0}, {"alpha", 2.0}, {"r0", 1.5}, {"cutoff", 1.4}}));
  EXPECT_FALSE(refused("lj", {{"cutoff", 1.12}}));
  EXPECT_EQ(resolve("lj", {{"cutoff", 1.0}}, true).cutoff, 1.0);
}

TEST(Potentials, MieNeedsTheRepulsiveExponentAboveTheAttractive) {
  try {
    (void)resolve("mie", {{"n", 6.0}, {"m", 12.0}});
    FAIL() << "n < m was accepted";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.key, "n");
  }
}

TEST(Potentials, EveryRegisteredNameHasItsSchemaAndLammpsStyle) {
  const std::vector<std::string> names = potential_names();
  EXPECT_EQ(names, (std::vector<std::string>{"lj", "mie", "morse", "wca", "none"}));
  for (const std::string& name : names) EXPECT_TRUE(is_potential(name));
  EXPECT_FALSE(is_potential("lj/cut"));
  EXPECT_EQ(potential_parameters("morse").size(), 4u);
  EXPECT_EQ(lammps_pair_coeff(resolve("mie", {{"n", 12.0}, {"m", 6.0}})),
            "mie/cut 1.2 1.1000000000000001 12 6 2.75");
  EXPECT_EQ(lammps_pair_coeff(resolve("none", {})), "zero");
}

// A mixed run is one loop over the MixedPotential: each pair's force and energy must be those
// of its own potential, for every pair of a random configuration.
TEST(Potentials, MixedLoopGivesEachPairItsOwnPotential) {
  PairTable table(
      {Species{"a", 1.0, 1.0, 1.0}, Species{"b", 1.0, 1.0, 1.2}, Species{"c", 1.0, 1.0, 0.9}}, 2.5);
  table.set(0, 1,
            resolve_pair("morse", Given{{"d0", 1.0}, {"alpha", 3.0}, {"r0", 1.1}, {"cutoff", 2.4}},
                         table(0, 1), 2.5, false));
  table.set(1, 1, resolve_pair("mie", Given{{"n", 10.0}, {"m", 5.0}}, table(1, 1), 2.5, false));
  table.set(0, 2, resolve_pair("wca", {}, table(0, 2), 2.5, false));
  table.set(1, 2, resolve_pair("none", {}, table(1, 2), 2.5, false));
  System<2> system;
  system.pairs = table;
  system.box.lo = {0.0, 0.0};
  system.box.hi = {12.0, 12.0};
  system.box.boundary = {Boundary::kReflecting, Boundary::kReflecting};
  testing::add_random_particles(system, 120, 0.8, 12345, 3);
  NeighborList<2> list(table.max_cutoff(), 0.3);
  testing::rebuild(system, list);
  auto& p = system.particles;
  p.resize_owned_columns();
  for (int d = 0; d < 2; ++d) std::fill(p.f[d].begin(), p.f[d].end(), 0.0);
  std::fill(p.pe.begin(), p.pe.end(), 0.0);
  const auto term_ptr = make_pair_force<2>(table);
  term_ptr->compute(system, list, true);

  const PairEvaluator one(table);
  for (std::size_t i = 0; i < p.n_local(); ++i) {
    double f[2] = {}, e = 0.0;
    for (std::size_t j = 0; j < p.n_local(); ++j) {
      if (j == i) continue;
      const double dx = p.x[0][i] - p.x[0][j], dy = p.x[1][i] - p.x[1][j];
      const PairTerm t = one(p.species[i], p.species[j], dx * dx + dy * dy);
      f[0] += t.force_over_r * dx;
      f[1] += t.force_over_r * dy;
      e += 0.5 * t.energy;
    }
    EXPECT_NEAR(p.f[0][i], f[0], 1e-10 * (1.0 + std::abs(f[0])));
    EXPECT_NEAR(p.f[1][i], f[1], 1e-10 * (1.0 + std::abs(f[1])));
    EXPECT_NEAR(p.pe[i], e, 1e-12 * (1.0 + std::abs(e)));
  }
}

}  // namespace
}  // namespace macromd
