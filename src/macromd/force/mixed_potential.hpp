#pragma once
// A potential that is one of several per species pair: what the pair loop runs when a scenario
// mixes potentials of different forms (say lj and morse). Each pair holds a kind and the
// prepared coefficients of every form; evaluate() computes every form and keeps the pair's
// own, a blend without branches, so that the loop still vectorises. The cost is the sum of the
// forms' costs, paid only by runs that mix forms (force/make_pair_force.cpp picks a single
// form whenever it can). An unused form's zeroed coefficients give finite values that the
// blend drops.
#include <cstddef>
#include <tuple>
#include <utility>

#include "macromd/core/species.hpp"
#include "macromd/force/pair_term.hpp"

namespace macromd {

template <class... Ps>
struct MixedPotential {
  struct Pair {
    double rc2 = 0.0;
    int kind = -1;  // index into Ps; -1: no interaction (rc2 = 0)
    std::tuple<typename Ps::Pair...> each{};
  };

  [[nodiscard]] static Pair prepare(const PairParams& p) {
    Pair out;
    [&]<std::size_t... I>(std::index_sequence<I...>) {
      ((p.potential == Ps::kName
            ? (void)(out.kind = static_cast<int>(I), std::get<I>(out.each) = Ps::prepare(p),
                     out.rc2 = std::get<I>(out.each).rc2)
            : void()),
       ...);
    }
    (std::index_sequence_for<Ps...>{});
    return out;
  }

  [[nodiscard]] static PairTerm evaluate(double r2, const Pair& p) noexcept {
    PairTerm out{0.0, 0.0};
    [&]<std::size_t... I>(std::index_sequence<I...>) {
      (
          [&] {
            const PairTerm t = Ps::evaluate(r2, std::get<I>(p.each));
            const bool mine = p.kind == static_cast<int>(I);
            out.force_over_r = mine ? t.force_over_r : out.force_over_r;
            out.energy = mine ? t.energy : out.energy;
          }(),
          ...);
    }
    (std::index_sequence_for<Ps...>{});
    return out;
  }
};

}  // namespace macromd
