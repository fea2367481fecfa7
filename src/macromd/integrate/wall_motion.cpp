#include "macromd/integrate/wall_motion.hpp"

namespace macromd {
namespace {

// True when a particle at signed distance `now` from the plane, and `before` a step earlier
// from where the plane was then, has crossed it from a side the wall acts on. A particle that
// was already on the other side is left alone (build_model refuses such starts).
bool crossed(WallSide side, double before, double now) {
  const bool down = before >= 0.0 && now < 0.0;  // from above to below
  const bool up = before <= 0.0 && now > 0.0;
  switch (side) {
    case WallSide::kLo:
      return down;
    case WallSide::kHi:
      return up;
    case WallSide::kBoth:
      break;
  }
  return (down && before > 0.0) || (up && before < 0.0);
}

}  // namespace

template <int D>
void move_walls(System<D>& system, double dt) {
  auto& p = system.particles;
  for (Wall& wall : system.walls) {
    const double u = wall.velocity_at(system.time);
    const double old_position = wall.position;
    wall.step_velocity = u;
    wall.force_before = wall.force;
    wall.position += u * dt;
    wall.impulse = 0.0;
    if (wall.kind != WallKind::kReflecting) continue;
    double* __restrict x = p.x[wall.axis].data();
    double* __restrict v = p.v[wall.axis].data();
    for (std::size_t i = 0; i < p.n_local(); ++i) {
      const double now = x[i] - wall.position;
      const double before = x[i] - v[i] * dt - old_position;
      if (!crossed(wall.side, before, now)) continue;
      if (system.groups[p.group[i]].motion != Motion::kFree || !wall.acts_on(p.species[i]))
        continue;
      const double m = system.pairs.mass(p.species[i]);
      const double reflected = 2.0 * u - v[i];
      x[i] = 2.0 * wall.position - x[i];
      wall.impulse += m * (reflected - v[i]);
      wall.work += 0.5 * m * (reflected * reflected - v[i] * v[i]);
      v[i] = reflected;
    }
  }
}

template <int D>
void settle_walls(System<D>& system, double dt) {
  for (Wall& wall : system.walls) {
    if (wall.kind == WallKind::kReflecting) {
      wall.force = -wall.impulse / dt;
    } else {
      wall.work -= 0.5 * (wall.force_before + wall.force) * wall.step_velocity * dt;
    }
  }
}

template void move_walls<2>(System<2>&, double);
template void move_walls<3>(System<3>&, double);
template void settle_walls<2>(System<2>&, double);
template void settle_walls<3>(System<3>&, double);

}  // namespace macromd
