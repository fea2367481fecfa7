#include "macromd/integrate/leap_frog.hpp"

#include <algorithm>

#include "macromd/core/boundary_rules.hpp"

namespace macromd {
namespace {

template <int D>
std::vector<double> inverse_masses(const System<D>& system) {
  std::vector<double> inv(system.pairs.size());
  for (int s = 0; s < system.pairs.size(); ++s) inv[s] = 1.0 / system.pairs.mass(s);
  return inv;
}

template <int D>
bool all_free(const System<D>& system) {
  for (const auto& g : system.groups)
    if (g.motion != Motion::kFree) return false;
  return true;
}

// Applies `kick_scale` * F/m dt to v for free particles, the rule of the group otherwise, and
// writes the result to `out` (which may alias v).
template <int D>
void kick(const System<D>& system, double dt, double kick_scale, NoDeduce<Columns<D>>& out) {
  const auto& p = system.particles;
  const std::size_t n = p.n_local();
  const std::vector<double> inv_mass = inverse_masses(system);
  const int* __restrict species = p.species.data();
  const bool free_only = all_free(system);
  for (int d = 0; d < D; ++d) {
    out[d].resize(std::max(out[d].size(), n));
    // `out` may be the velocity column itself, so these two must not be __restrict.
    const double* v = p.v[d].data();
    const double* __restrict f = p.f[d].data();
    double* o = out[d].data();
    const double* __restrict im = inv_mass.data();
    const double h = kick_scale * dt;
    if (free_only) {
#pragma omp parallel for schedule(static)
      for (std::size_t i = 0; i < n; ++i) o[i] = v[i] + h * f[i] * im[species[i]];
      continue;
    }
    const int* __restrict group = p.group.data();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      const Group<D>& g = system.groups[group[i]];
      switch (g.motion) {
        case Motion::kFree:
          o[i] = v[i] + h * f[i] * im[species[i]];
          break;
        case Motion::kFixed:
          o[i] = 0.0;
          break;
        case Motion::kKinematic:
          o[i] = g.velocity_at(system.time)[d];
          break;
      }
    }
  }
}

}  // namespace

template <int D>
void LeapFrog<D>::kick_and_drift(System<D>& system) const {
  auto& p = system.particles;
  kick(system, dt_, 1.0, p.v);
  const std::size_t n = p.n_local();
  for (int d = 0; d < D; ++d) {
    double* __restrict x = p.x[d].data();
    const double* __restrict v = p.v[d].data();
    const double dt = dt_;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) x[i] += v[i] * dt;
  }
}

template <int D>
void LeapFrog<D>::finish_step(System<D>& system) const {
  reflect_at_walls(system);
  ++system.step;
  system.time = origin_time_ + static_cast<double>(system.step - origin_step_) * dt_;
}

template <int D>
void LeapFrog<D>::start_from_whole_step(System<D>& system) const {
  kick(system, dt_, -0.5, system.particles.v);
}

template <int D>
void LeapFrog<D>::whole_step_velocities(const System<D>& system,
                                        std::array<std::vector<double>, D>& out) const {
  for (auto& c : out) c.resize(system.particles.n_local());
  kick(system, dt_, 0.5, out);
}

template class LeapFrog<2>;
template class LeapFrog<3>;

}  // namespace macromd
