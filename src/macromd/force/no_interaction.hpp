#pragma once
// No pair interaction ("none"; LAMMPS `pair zero`): E = 0, F = 0, cutoff 0. For species that
// interact only through bonds, such as a sheet's own particles.
#include <array>
#include <vector>

#include "macromd/force/pair_term.hpp"
#include "macromd/force/potential_schema.hpp"

namespace macromd {

struct NoInteraction {
  static constexpr std::string_view kName = "none";
  static constexpr std::array<ParameterSpec, 0> kParameters = {};
  [[nodiscard]] static double core_radius(const PairParams&) { return 0.0; }
  static void check(const PairParams&) {}
  [[nodiscard]] static double fixed_cutoff(const PairParams&) { return 0.0; }
  static constexpr std::string_view kLammpsStyle = "zero";
  [[nodiscard]] static std::vector<double> lammps_coefficients(const PairParams&) { return {}; }

  struct Pair {
    double rc2;
  };
  [[nodiscard]] static Pair prepare(const PairParams&) { return {0.0}; }
  [[nodiscard]] static PairTerm evaluate(double, const Pair&) noexcept { return {0.0, 0.0}; }
};

}  // namespace macromd
