#pragma once
// What a pair potential declares about its parameters, so that the scenario's [[pair]] table
// can be read, defaulted and checked without the reader knowing any potential by name
// (force/potentials.hpp lists the potentials; scenario/pair_section.cpp and setup/build_model.cpp
// ask it). A potential is a struct with
//   kName                    its name in `potential = "..."`
//   kParameters              its parameters (ParameterSpec below), in the order LAMMPS's
//                            pair_coeff takes them
//   core_radius(params)      inside which distance the pair is repulsive: a cutoff shorter than
//                            that is refused unless `allow_short_cutoff` (0: no such check)
//   check(params)            further conditions between parameters, as a ParameterError
//   fixed_cutoff(params)     the cutoff when `cutoff` is not among kParameters
//   kLammpsStyle, lammps_coefficients(params)
//                            the same pair as a LAMMPS pair style and its pair_coeff values
//   Pair, prepare(params)    the prepared coefficients for the loop; Pair has rc2
//   evaluate(r2, pair)       inline {F/r, E} at squared distance r2 (force/pair_term.hpp)
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "macromd/core/species.hpp"

namespace macromd {

// Where a parameter's value comes from when the [[pair]] table does not give it.
enum class ParameterDefault {
  kRequired,          // it must be given
  kMixedEpsilon,      // the pair's mixed epsilon (Lorentz-Berthelot, core/species.hpp)
  kMixedSigma,        // the pair's mixed sigma
  kCutoffTimesSigma,  // simulation.cutoff times the pair's (resolved) sigma
};

struct ParameterSpec {
  std::string_view name;
  ParameterDefault fallback;
  std::string_view meaning;  // one line, with units, for messages and docs
};

// A [[pair]] value that the potential refuses: `key` names it ("" for the table itself).
struct ParameterError : std::runtime_error {
  ParameterError(std::string key_, const std::string& message, std::string hint_ = {})
      : std::runtime_error(message), key(std::move(key_)), hint(std::move(hint_)) {}
  std::string key;
  std::string hint;
};

}  // namespace macromd
