#pragma once
// Weeks-Chandler-Andersen: the repulsive part of Lennard-Jones 12/6, cut at its minimum
// rc = 2^(1/6) sigma and shifted by eps so that E(rc) = 0:
//   E(r) = 4 eps [(sigma/r)^12 - (sigma/r)^6] + eps  for r < rc,   F(r)/r as for lj.
// The same as LAMMPS `pair lj/cut` with that cutoff and `pair_modify shift yes`; the cutoff
// is not a parameter.
#include <array>
#include <cmath>
#include <vector>

#include "macromd/force/lennard_jones.hpp"

namespace macromd {

struct Wca {
  static constexpr std::string_view kName = "wca";
  static constexpr std::array kParameters = {
      ParameterSpec{"epsilon", ParameterDefault::kMixedEpsilon, "energy scale"},
      ParameterSpec{"sigma", ParameterDefault::kMixedSigma, "size, length"},
  };
  [[nodiscard]] static double core_radius(const PairParams&) { return 0.0; }
  static void check(const PairParams&) {}
  [[nodiscard]] static double fixed_cutoff(const PairParams& p) {
    return std::pow(2.0, 1.0 / 6.0) * p.sigma;
  }
  static constexpr std::string_view kLammpsStyle = "lj/cut";
  [[nodiscard]] static std::vector<double> lammps_coefficients(const PairParams& p) {
    return {p.epsilon, p.sigma, p.cutoff};
  }

  using Evaluator = LennardJones;  // the loop runs wca pairs as lj pairs
  using Pair = LennardJones::Pair;
  [[nodiscard]] static Pair prepare(const PairParams& p) { return LennardJones::prepare(p); }
  [[nodiscard]] static PairTerm evaluate(double r2, const Pair& p) noexcept {
    return LennardJones::evaluate(r2, p);
  }
};

}  // namespace macromd
