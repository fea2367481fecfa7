#pragma once
// Uniform gravity on the selected particles (core/selection.hpp; by default every particle of
// a free body):
//   F_i = m_i g,      E_i = -m_i g . (r_i - lo) = m_i |g| h_i,
// g in sigma / tau^2, F in epsilon / sigma, E in epsilon. The energy's reference is the box's
// lower corner `lo`: with g = (0, -|g|) a particle's energy is m |g| times its height above the
// floor, so the total energy (kinetic + pair + bond + field) is conserved by an undamped run.
// Along a periodic axis the work of gravity is not a potential energy (a particle that goes
// round the box would come back with m |g| L more kinetic energy, as in any gravity-driven
// periodic flow), so the components of g along periodic axes exert their force but add no
// energy. An external field has no pair virial: r . F depends on the origin and is not part of
// the pressure, so the virial columns are left untouched.
#include <string_view>

#include "macromd/core/selection.hpp"
#include "macromd/core/vec.hpp"
#include "macromd/force/force_term.hpp"

namespace macromd {

template <int D>
class Gravity final : public ForceTerm<D> {
 public:
  Gravity(const Vec<D>& g, Selection selection) : g_(g), selection_(std::move(selection)) {}

  [[nodiscard]] std::string_view name() const override { return "gravity"; }
  [[nodiscard]] const Vec<D>& g() const { return g_; }
  void compute(System<D>& system, const NeighborList<D>& neighbors, bool tally) const override;

 private:
  Vec<D> g_;
  Selection selection_;
};

}  // namespace macromd
