#include "macromd/force/wall_force.hpp"

#include <numbers>

namespace macromd {

WallTerm wall_term(WallKind kind, double epsilon, double sigma, double r) {
  const double s = sigma / r;
  if (kind == WallKind::kLj93) {
    const double s3 = s * s * s, s9 = s3 * s3 * s3;
    return {epsilon * (1.2 * s9 - 3.0 * s3) / r, epsilon * (2.0 / 15.0 * s9 - s3)};
  }
  const double s2 = s * s, s4 = s2 * s2, s10 = s4 * s4 * s2;
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  return {kTwoPi * epsilon * 4.0 * (s10 - s4) / r, kTwoPi * epsilon * (0.4 * s10 - s4)};
}

template <int D>
void WallForce<D>::compute(System<D>& system, const NeighborList<D>& /*neighbors*/,
                           bool tally) const {
  auto& p = system.particles;
  const std::size_t n = p.n_local();
  for (Wall& wall : system.walls) {
    if (wall.kind == WallKind::kReflecting) continue;
    const double shift = wall_term(wall.kind, wall.epsilon, wall.sigma, wall.cutoff).energy;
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
      const WallTerm t = wall_term(wall.kind, wall.epsilon, wall.sigma, r);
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
