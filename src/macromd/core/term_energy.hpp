#pragma once
// The potential energy one force term added at a tally step: sum_i pe_i after the term minus
// before it, so that the entries of a step add up to sum_i pe_i (the thermo's per-term columns,
// observe/thermo.hpp). Written by ForceField (force/force_term.hpp).
#include <string_view>
#include <vector>

namespace macromd {

struct TermEnergy {
  std::string_view term;  // ForceTerm::name(), a literal
  double energy = 0.0;
};
using TermEnergies = std::vector<TermEnergy>;

}  // namespace macromd
