#pragma once
// The pair term of a model: PairForce<D, P> for the one form P that every interacting species
// pair uses (wca runs as lj, see force/potentials.hpp), with pairs of potential "none" given a
// Pair that nothing is inside of; PairForce<D, Potentials::Mixed> when pairs use different
// forms; nothing (nullptr) when no pair interacts.
#include <memory>

#include "macromd/core/species.hpp"
#include "macromd/force/force_term.hpp"

namespace macromd {

template <int D>
[[nodiscard]] std::unique_ptr<ForceTerm<D>> make_pair_force(const PairTable& table);

}  // namespace macromd
