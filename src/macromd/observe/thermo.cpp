#include "macromd/observe/thermo.hpp"

namespace macromd {

template <int D>
Thermo<D> measure_thermo(const System<D>& system, const NoDeduce<Columns<D>>& velocity) {
  const auto& p = system.particles;
  const std::size_t n = p.n_local();
  Thermo<D> t;
  t.step = system.step;
  t.time = system.time;
  t.n = static_cast<std::int64_t>(n);
  t.lost = system.lost;
  t.bonds_broken = static_cast<std::int64_t>(system.broken_bonds());
  t.walls = system.walls;

  double kinetic = 0.0, potential = 0.0, virial = 0.0, free_mass = 0.0;
  Vec<D> free_momentum{};
  std::int64_t n_free = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double m = system.pairs.mass(p.species[i]);
    const bool is_free = system.groups[p.group[i]].motion == Motion::kFree;
    for (int d = 0; d < D; ++d) {
      const double u = velocity[d][i];
      kinetic += 0.5 * m * u * u;
      t.momentum[d] += m * u;
      if (is_free) free_momentum[d] += m * u;
      virial += p.virial[d][i];  // the trace: diagonal components come first
    }
    if (is_free) {
      free_mass += m;
      ++n_free;
    }
    potential += p.pe[i];
  }
  // K_th = K_free - |P_free|^2 / (2 M_free): the kinetic energy seen from the centre of mass.
  double kinetic_free = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (system.groups[p.group[i]].motion != Motion::kFree) continue;
    const double m = system.pairs.mass(p.species[i]);
    for (int d = 0; d < D; ++d) kinetic_free += 0.5 * m * velocity[d][i] * velocity[d][i];
  }
  const double kinetic_thermal =
      free_mass > 0.0 ? kinetic_free - 0.5 * dot(free_momentum, free_momentum) / free_mass : 0.0;
  const std::int64_t dof = n_free > 1 ? D * n_free - D : D * n_free;

  const double per = n > 0 ? 1.0 / static_cast<double>(n) : 0.0;
  t.kinetic_energy = kinetic * per;
  t.potential_energy = potential * per;
  t.total_energy = t.kinetic_energy + t.potential_energy;
  t.temperature = dof > 0 ? 2.0 * kinetic_thermal / static_cast<double>(dof) : 0.0;
  t.pressure = (2.0 * kinetic_thermal + virial) / (D * system.box.volume());
  return t;
}

template Thermo<2> measure_thermo<2>(const System<2>&, const std::array<std::vector<double>, 2>&);
template Thermo<3> measure_thermo<3>(const System<3>&, const std::array<std::vector<double>, 3>&);

}  // namespace macromd
