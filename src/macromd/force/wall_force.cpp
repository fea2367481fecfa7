#include "macromd/force/wall_force.hpp"

namespace macromd {

template <int D>
void WallForce<D>::compute(System<D>& system, const NeighborList<D>& /*neighbors*/,
                           bool tally) const {
  auto& p = system.particles;
  const std::size_t n = p.n_local();
  for (Wall& wall : system.walls) {
    if (wall.reflects()) continue;
    const WallLaw law = wall.law;
    const double shift = law(wall.epsilon, wall.sigma, wall.cutoff, wall.cutoff).energy;
    const int a = wall.axis;
    const double* __restrict x = p.x[a].data();
    double* __restrict f = p.f[a].data();
    double on_wall = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double d = x[i] - wall.position;  // signed distance from the plane
      double sign = 0.0;
      if (d > 0.0 && wall.side != WallSide::kHi) sign = 1.0;
      if (d < 0.0 && wall.side != WallSide::kLo) sign = -1.0;
      const double r = sign * d;
      if (sign == 0.0 || r >= wall.cutoff) continue;
      if (system.groups[p.group[i]].motion != Motion::kFree || !wall.acts_on(p.species[i]))
        continue;
      const WallTerm t = law(wall.epsilon, wall.sigma, wall.cutoff, r);
      f[i] += sign * t.force;
      on_wall -= sign * t.force;
      if (tally) {
        p.pe[i] += t.energy - shift;
        p.virial[a][i] += r * t.force;  // diagonal components come first
      }
    }
    wall.force = on_wall;
  }
}

template class WallForce<2>;
template class WallForce<3>;

}  // namespace macromd
