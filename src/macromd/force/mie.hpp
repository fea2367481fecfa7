#pragma once
// Mie n-m potential (LAMMPS `pair mie/cut`, gammaR = n, gammaA = m), truncated at rc and
// shifted so that E(rc) = 0:
//   E(r)   = C eps [(sigma/r)^n - (sigma/r)^m] - E_shift,   C = n/(n-m) (n/m)^(m/(n-m)),
//   E_shift = C eps [(sigma/rc)^n - (sigma/rc)^m],
//   F(r)/r = C eps / r^2 [n (sigma/r)^n - m (sigma/r)^m].
// C makes the well depth eps at r_min = sigma (n/m)^(1/(n-m)); n = 12, m = 6 is Lennard-Jones
// (C = 4). Energy in epsilon, length in sigma, n > m > 0 (exponents need not be integers).
#include <array>
#include <cmath>
#include <vector>

#include "macromd/force/pair_term.hpp"
#include "macromd/force/potential_schema.hpp"

namespace macromd {

struct Mie {
  static constexpr std::string_view kName = "mie";
  static constexpr std::array kParameters = {
      ParameterSpec{"epsilon", ParameterDefault::kMixedEpsilon, "well depth, energy"},
      ParameterSpec{"sigma", ParameterDefault::kMixedSigma, "zero of the unshifted energy, length"},
      ParameterSpec{"n", ParameterDefault::kRequired, "repulsive exponent (gammaR), > m"},
      ParameterSpec{"m", ParameterDefault::kRequired, "attractive exponent (gammaA)"},
      ParameterSpec{"cutoff", ParameterDefault::kCutoffTimesSigma, "rc, length"},
  };
  [[nodiscard]] static double core_radius(const PairParams& p) { return p.sigma; }
  static void check(const PairParams& p) {
    if (!(p.coefficient("n") > p.coefficient("m")))
      throw ParameterError("n", "the repulsive exponent n must be larger than m",
                           "n = 12, m = 6 is Lennard-Jones");
  }
  [[nodiscard]] static double fixed_cutoff(const PairParams& p) { return p.cutoff; }
  static constexpr std::string_view kLammpsStyle = "mie/cut";
  [[nodiscard]] static std::vector<double> lammps_coefficients(const PairParams& p) {
    return {p.epsilon, p.sigma, p.coefficient("n"), p.coefficient("m"), p.cutoff};
  }

  struct Pair {
    double c_n, c_m;        // C eps sigma^n, C eps sigma^m
    double half_n, half_m;  // n/2, m/2: powers of 1/r^2
    double n, m, rc2, shift;
  };

  [[nodiscard]] static Pair prepare(const PairParams& p) {
    const double n = p.coefficient("n"), m = p.coefficient("m");
    const double c = n / (n - m) * std::pow(n / m, m / (n - m)) * p.epsilon;
    const double sr = p.sigma / p.cutoff;
    return {c * std::pow(p.sigma, n),
            c * std::pow(p.sigma, m),
            0.5 * n,
            0.5 * m,
            n,
            m,
            p.cutoff * p.cutoff,
            c * (std::pow(sr, n) - std::pow(sr, m))};
  }

  [[nodiscard]] static PairTerm evaluate(double r2, const Pair& p) noexcept {
    const double inv_r2 = 1.0 / r2;
    const double rn = std::pow(inv_r2, p.half_n), rm = std::pow(inv_r2, p.half_m);
    return {(p.n * p.c_n * rn - p.m * p.c_m * rm) * inv_r2, p.c_n * rn - p.c_m * rm - p.shift};
  }
};

}  // namespace macromd
