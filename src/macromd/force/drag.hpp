#pragma once
// Viscous drag on the selected particles (core/selection.hpp; by default every particle of a
// free body), a medium at rest that damps motion:
//   F_i = -gamma v_i,
// gamma in m / tau (a velocity decays as exp(-gamma t / m)), F in epsilon / sigma. Dissipative:
// no energy and no virial are tallied; the energy it removes is missing from the total.
//
// The velocity is leap-frog's half-step v(n-1/2), the one stored when F(n) is computed (the
// whole-step v(n) needs F(n) itself). Each step then multiplies v by (1 - gamma dt / m) instead
// of exp(-gamma dt / m): first order in dt, a relative error of about (gamma t / m)(gamma dt /
// m) / 2 after a time t, which is small wherever dt resolves the damping time m / gamma.
#include <string_view>

#include "macromd/core/selection.hpp"
#include "macromd/force/force_term.hpp"

namespace macromd {

template <int D>
class Drag final : public ForceTerm<D> {
 public:
  Drag(double gamma, Selection selection) : gamma_(gamma), selection_(std::move(selection)) {}

  [[nodiscard]] std::string_view name() const override { return "drag"; }
  [[nodiscard]] double gamma() const { return gamma_; }
  void compute(System<D>& system, const NeighborList<D>& neighbors, bool tally) const override;

 private:
  double gamma_;
  Selection selection_;
};

}  // namespace macromd
