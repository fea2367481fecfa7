#pragma once
// Lennard-Jones walls (core/wall.hpp): each free particle of a selected species at distance
// r < rc from the plane, on the wall's side, feels (reduced units, E in epsilon, r in sigma)
//   lj93   E(r) = eps [2/15 (s/r)^9 - (s/r)^3] - E(rc),          the 3D wall of a half-space
//          F(r) = eps [6/5 (s/r)^9 - 3 (s/r)^3] / r                of LJ 12/6 particles
//   lj104  E(r) = 2 pi eps [2/5 (s/r)^10 - (s/r)^4] - E(rc),     the 10/4 wall of one layer,
//          F(r) = 8 pi eps [(s/r)^10 - (s/r)^4] / r                used here for 2D
// with F > 0 pushing the particle away from the plane. The same expressions as LAMMPS's
// `fix wall/lj93` (tests/force/wall_lammps_test.cpp compares them) and the 10/4 part of
// `fix wall/lj1043`.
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

struct WallTerm {
  double force;   // along the normal, positive away from the plane, epsilon / sigma
  double energy;  // unshifted, epsilon
};

// Force and unshifted energy of an LJ wall kind at distance r > 0.
[[nodiscard]] WallTerm wall_term(WallKind kind, double epsilon, double sigma, double r);

template <int D>
class WallForce final : public ForceTerm<D> {
 public:
  [[nodiscard]] std::string_view name() const override { return "wall"; }
  // Acts on the Lennard-Jones walls of system.walls; reflecting walls are a motion rule.
  void compute(System<D>& system, const NeighborList<D>& neighbors, bool tally) const override;
};

}  // namespace macromd
