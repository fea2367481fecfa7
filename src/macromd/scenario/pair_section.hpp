#pragma once
// One [[pair]] table: the potential and its parameters, checked against the potential's own
// schema (force/potentials.hpp) so that every mistake is reported at its key: an unknown
// potential (with a suggestion), a parameter of another potential, a missing required one, a
// value out of range, a cutoff inside the repulsive core.
#include <string>

#include "macromd/scenario/scenario.hpp"
#include "macromd/scenario/toml_reader.hpp"

namespace macromd {

// Reads everything but `species` (the caller has checked the names a and b, which must be
// species of `scenario`; its [simulation] and species are already read).
[[nodiscard]] PairSection read_pair_section(const TableReader& r, const std::string& a,
                                            const std::string& b, const Scenario& scenario);

// The keys a [[pair]] table may hold besides the potential's parameters.
[[nodiscard]] const std::vector<std::string>& pair_common_keys();

}  // namespace macromd
