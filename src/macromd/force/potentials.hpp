#pragma once
// The pair potentials a scenario can choose per species pair (`[[pair]] potential = "..."`),
// and what the rest of the program asks of them by name: the names, each one's parameters, the
// resolution of a [[pair]] table into PairParams (defaults, checks), and a slow evaluation of
// one pair for rare events (a bond that breaks). The loop itself is force/pair_force.hpp,
// instantiated per potential by force/make_pair_force.cpp.
//
// Adding a potential: its header (force/potential_schema.hpp says what it declares), one entry
// in the list below, its tests. Nothing else names potentials.
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "macromd/core/species.hpp"
#include "macromd/force/lennard_jones.hpp"
#include "macromd/force/mie.hpp"
#include "macromd/force/mixed_potential.hpp"
#include "macromd/force/morse.hpp"
#include "macromd/force/no_interaction.hpp"
#include "macromd/force/potential_schema.hpp"
#include "macromd/force/wca.hpp"

namespace macromd {

template <class... Ps>
struct PotentialList {
  using Mixed = MixedPotential<Ps...>;
  // Calls f.template operator()<P>() for each potential, in order.
  template <class F>
  static void for_each(F&& f) {
    (f.template operator()<Ps>(), ...);
  }
};

// The registration: one entry per potential.
using Potentials = PotentialList<LennardJones, Mie, Morse, Wca, NoInteraction>;

// The form the loop evaluates a potential with: its own, unless it declares `using Evaluator`
// (wca is Lennard-Jones with a fixed cutoff, so an lj + wca run is one lj loop).
template <class P>
struct EvaluatorOf {
  using type = P;
};
template <class P>
requires requires { typename P::Evaluator; }
struct EvaluatorOf<P> {
  using type = typename P::Evaluator;
};

[[nodiscard]] std::vector<std::string> potential_names();
[[nodiscard]] bool is_potential(std::string_view name);
// The parameters of potential `name` (empty for "none" or an unknown name).
[[nodiscard]] std::span<const ParameterSpec> potential_parameters(std::string_view name);

// A [[pair]] table's values resolved for potential `potential`: every parameter from `given`
// or its default (ParameterDefault; `mixed` holds the pair's mixed epsilon and sigma,
// `cutoff_factor` is simulation.cutoff), then the potential's checks. Throws ParameterError
// on a missing required parameter, a value that is not > 0, a failed check, or a cutoff
// inside the repulsive core unless `allow_short_cutoff`. `given` must hold only parameters of
// the potential (the parser sees to that).
[[nodiscard]] PairParams resolve_pair(std::string_view potential,
                                      std::span<const std::pair<std::string, double>> given,
                                      const PairParams& mixed, double cutoff_factor,
                                      bool allow_short_cutoff);

// The LAMMPS pair style of `p` and its pair_coeff values ("mie/cut 1 1 12 6 2.5", %.17g):
// the same pair, with `pair_modify shift yes`.
[[nodiscard]] std::string lammps_style(const PairParams& p);
[[nodiscard]] std::string lammps_pair_coeff(const PairParams& p);

// E and F/r of one pair of species (a, b) at squared distance r2, zero beyond its cutoff:
// the loop's arithmetic for one pair, for rare events outside the loop.
class PairEvaluator {
 public:
  explicit PairEvaluator(const PairTable& table);
  [[nodiscard]] PairTerm operator()(int a, int b, double r2) const {
    const auto& p = pairs_[static_cast<std::size_t>(a) * n_species_ + b];
    if (!(r2 < p.rc2)) return {0.0, 0.0};
    return Potentials::Mixed::evaluate(r2, p);
  }

 private:
  int n_species_ = 0;
  std::vector<Potentials::Mixed::Pair> pairs_;
};

}  // namespace macromd
