#pragma once
// Soft walls (core/wall.hpp): each free particle of a selected species at distance r < rc from
// the plane, on the wall's side, feels the wall's law (force/wall_kinds.hpp: lj93, lj104, lj126,
// harmonic), E(r) - E(rc) and F(r) = -dE/dr, with F > 0 pushing the particle away from the
// plane. The kinds with a LAMMPS counterpart agree with its `fix wall/...` to round-off
// (tests/force/wall_lammps_test.cpp).
//
// On tally steps each particle gets the whole wall energy (the wall has no share) and the
// virial r_n F_n, with r_n the particle's signed distance from the plane, on the diagonal
// component of the wall's axis: the wall is treated as a partner sitting at the foot of the
// normal, as LAMMPS does with `fix_modify virial yes`, so that the pressure includes the push
// of the walls. The force the material exerts on each wall (minus the sum of the forces on the
// particles) is written to the wall's books. Sums run serially in index order so that the
// books do not depend on the thread count; a wall is one O(N) pass, small beside the pair loop.
#include <string_view>

#include "macromd/force/force_term.hpp"

namespace macromd {

template <int D>
class WallForce final : public ForceTerm<D> {
 public:
  [[nodiscard]] std::string_view name() const override { return "wall"; }
  // Acts on the soft walls of system.walls; reflecting walls are a motion rule.
  void compute(System<D>& system, const NeighborList<D>& neighbors, bool tally) const override;
};

}  // namespace macromd
