#pragma once
// Lennard-Jones 12/6 (paper Eq. 26), truncated at rc and shifted so that E(rc) = 0:
//   E(r)   = 4 eps [(sigma/r)^12 - (sigma/r)^6] - E_shift,
//   E_shift = 4 eps [(sigma/rc)^12 - (sigma/rc)^6],
//   F(r)/r = 24 eps / r^2 [2 (sigma/r)^12 - (sigma/r)^6]    (force on i along r_i - r_j, over r)
// The shift makes the energy continuous at rc without changing any force (the force itself
// still jumps at rc, as in LAMMPS `pair lj/cut` with `pair_modify shift yes`).
// Reduced units: energy in epsilon of the reference species, length in its sigma.
#include <array>
#include <vector>

#include "macromd/core/species.hpp"
#include "macromd/force/pair_term.hpp"
#include "macromd/force/potential_schema.hpp"

namespace macromd {

struct LennardJones {
  static constexpr std::string_view kName = "lj";
  static constexpr std::array kParameters = {
      ParameterSpec{"epsilon", ParameterDefault::kMixedEpsilon, "well depth, energy"},
      ParameterSpec{"sigma", ParameterDefault::kMixedSigma, "zero of the unshifted energy, length"},
      ParameterSpec{"cutoff", ParameterDefault::kCutoffTimesSigma, "rc, length"},
  };
  [[nodiscard]] static double core_radius(const PairParams& p) { return p.sigma; }
  static void check(const PairParams&) {}
  // LAMMPS's name and pair_coeff values of the same pair (with `pair_modify shift yes`).
  static constexpr std::string_view kLammpsStyle = "lj/cut";
  [[nodiscard]] static std::vector<double> lammps_coefficients(const PairParams& p) {
    return {p.epsilon, p.sigma, p.cutoff};
  }
  [[nodiscard]] static double fixed_cutoff(const PairParams& p) { return p.cutoff; }

  struct Pair {
    double eps4, eps24, sigma2, rc2, shift;
  };

  [[nodiscard]] static Pair prepare(const PairParams& p) noexcept {
    const double s2 = p.sigma * p.sigma / (p.cutoff * p.cutoff), s6 = s2 * s2 * s2;
    return {4.0 * p.epsilon, 24.0 * p.epsilon, p.sigma * p.sigma, p.cutoff * p.cutoff,
            4.0 * p.epsilon * s6 * (s6 - 1.0)};
  }

  [[nodiscard]] static PairTerm evaluate(double r2, const Pair& p) noexcept {
    const double inv_r2 = 1.0 / r2;
    const double s2 = p.sigma2 * inv_r2, s6 = s2 * s2 * s2;
    return {p.eps24 * inv_r2 * s6 * (2.0 * s6 - 1.0), p.eps4 * s6 * (s6 - 1.0) - p.shift};
  }
};

}  // namespace macromd
