#pragma once
// Morse potential (LAMMPS `pair morse`), truncated at rc and shifted so that E(rc) = 0:
//   E(r)   = d0 [exp(-2 alpha (r - r0)) - 2 exp(-alpha (r - r0))] - E_shift,
//   E_shift = d0 [exp(-2 alpha (rc - r0)) - 2 exp(-alpha (rc - r0))],
//   F(r)/r = 2 alpha d0 [exp(-2 alpha (r - r0)) - exp(-alpha (r - r0))] / r.
// d0 is the well depth (energy), r0 the equilibrium distance (length), alpha its stiffness
// (1/length). Morse has no mixing rule: all four parameters are given per pair.
#include <array>
#include <cmath>
#include <vector>

#include "macromd/force/pair_term.hpp"
#include "macromd/force/potential_schema.hpp"

namespace macromd {

struct Morse {
  static constexpr std::string_view kName = "morse";
  static constexpr std::array kParameters = {
      ParameterSpec{"d0", ParameterDefault::kRequired, "well depth, energy"},
      ParameterSpec{"alpha", ParameterDefault::kRequired, "stiffness, 1/length"},
      ParameterSpec{"r0", ParameterDefault::kRequired, "equilibrium distance, length"},
      ParameterSpec{"cutoff", ParameterDefault::kRequired, "rc, length"},
  };
  [[nodiscard]] static double core_radius(const PairParams& p) { return p.coefficient("r0"); }
  static void check(const PairParams&) {}
  [[nodiscard]] static double fixed_cutoff(const PairParams& p) { return p.cutoff; }
  static constexpr std::string_view kLammpsStyle = "morse";
  [[nodiscard]] static std::vector<double> lammps_coefficients(const PairParams& p) {
    return {p.coefficient("d0"), p.coefficient("alpha"), p.coefficient("r0"), p.cutoff};
  }

  struct Pair {
    double d0, alpha2d0, alpha, r0, rc2, shift;
  };

  [[nodiscard]] static Pair prepare(const PairParams& p) {
    const double d0 = p.coefficient("d0"), alpha = p.coefficient("alpha");
    const double r0 = p.coefficient("r0");
    const double e = std::exp(-alpha * (p.cutoff - r0));
    return {d0, 2.0 * alpha * d0, alpha, r0, p.cutoff * p.cutoff, d0 * (e * e - 2.0 * e)};
  }

  [[nodiscard]] static PairTerm evaluate(double r2, const Pair& p) noexcept {
    const double r = std::sqrt(r2);
    const double e = std::exp(-p.alpha * (r - p.r0));
    return {p.alpha2d0 * (e * e - e) / r, p.d0 * (e * e - 2.0 * e) - p.shift};
  }
};

}  // namespace macromd
