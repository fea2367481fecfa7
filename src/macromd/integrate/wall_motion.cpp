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
void move_walls(System<D>& system, double dt, const RankSums& ranks) {
  auto& p = system.particles;
  // On several ranks each rank books its own particles' reflections from zero, and the walls'
  // impulses and work are totalled below (a serial run adds to the work directly, as always).
  std::vector<double> work_before;
  if (!ranks.single())
    for (Wall& wall : system.walls) {
      work_before.push_back(wall.work);
      wall.work = 0.0;
    }
  for (Wall& wall : system.walls) {
    const double u = wall.velocity_at(system.time);
    const double old_position = wall.position;
    wall.step_velocity = u;
    wall.force_before = wall.force;
    wall.position += u * dt;
    wall.impulse = 0.0;
    if (!wall.reflects()) continue;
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
  if (ranks.single()) return;
  std::vector<double> books;
  for (const Wall& wall : system.walls) {
    books.push_back(wall.impulse);
    books.push_back(wall.work);
  }
  ranks.sum(books);
  for (std::size_t w = 0; w < system.walls.size(); ++w) {
    system.walls[w].impulse = books[2 * w];
    system.walls[w].work = work_before[w] + books[2 * w + 1];
  }
}

template <int D>
void total_wall_forces(System<D>& system, const RankSums& ranks) {
  if (ranks.single()) return;
  std::vector<double> forces;
  for (const Wall& wall : system.walls)
    if (!wall.reflects()) forces.push_back(wall.force);
  ranks.sum(forces);
  std::size_t k = 0;
  for (Wall& wall : system.walls)
    if (!wall.reflects()) wall.force = forces[k++];
}

template <int D>
void settle_walls(System<D>& system, double dt) {
  for (Wall& wall : system.walls) {
    if (wall.reflects()) {
      wall.force = -wall.impulse / dt;
    } else {
      wall.work -= 0.5 * (wall.force_before + wall.force) * wall.step_velocity * dt;
    }
  }
}

template <int D>
WallMotion<D>::WallMotion(std::vector<char> moving_per_stage)
    : moving_per_stage_(std::move(moving_per_stage)) {
  if (!moving_per_stage_.empty()) moving_ = moving_per_stage_.front() != 0;
}

template <int D>
void WallMotion<D>::begin_stage(std::size_t stage, System<D>& system) {
  moving_ = stage >= moving_per_stage_.size() || moving_per_stage_[stage] != 0;
  for (Wall& w : system.walls) w.moving = moving_;
}

template <int D>
void WallMotion<D>::start(System<D>& system, const StepContext<D>& context) {
  total_wall_forces(system, *context.ranks);
}

template <int D>
void WallMotion<D>::after_drift(System<D>& system, const StepContext<D>& context) {
  if (!system.walls.empty()) move_walls(system, context.dt, *context.ranks);
}

template <int D>
void WallMotion<D>::after_force(System<D>& system, const StepContext<D>& context) {
  if (system.walls.empty()) return;
  total_wall_forces(system, *context.ranks);
  settle_walls(system, context.dt);
}

template <int D>
void WallMotion<D>::write_state(StateWriter& out) const {
  out.tag("wall_motion");
  out.put(moving_);
}

template <int D>
void WallMotion<D>::read_state(StateReader& in) {
  in.expect("wall_motion");
  moving_ = in.get<bool>();
}

template class WallMotion<2>;
template class WallMotion<3>;
template void move_walls<2>(System<2>&, double, const RankSums&);
template void move_walls<3>(System<3>&, double, const RankSums&);
template void total_wall_forces<2>(System<2>&, const RankSums&);
template void total_wall_forces<3>(System<3>&, const RankSums&);
template void settle_walls<2>(System<2>&, double);
template void settle_walls<3>(System<3>&, double);

}  // namespace macromd
