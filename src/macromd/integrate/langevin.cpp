#include "macromd/integrate/langevin.hpp"

#include <cmath>
#include <vector>

#include "macromd/core/random.hpp"

namespace macromd {

template <int D>
void add_langevin_forces(System<D>& system, double temperature, double damping, double dt,
                         std::uint64_t seed) {
  auto& p = system.particles;
  const std::size_t n = p.n_local();
  const CounterRandom random(seed);
  std::vector<double> friction(system.pairs.size()), kick(system.pairs.size());
  for (int s = 0; s < system.pairs.size(); ++s) {
    const double m = system.pairs.mass(s);
    friction[s] = m / damping;
    kick[s] = std::sqrt(2.0 * m * temperature / (damping * dt));
  }
  const auto step = static_cast<std::uint64_t>(system.step);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (system.groups[p.group[i]].motion != Motion::kFree) continue;
    const int s = p.species[i];
    const auto xi =
        random.normal(static_cast<std::uint64_t>(p.id[i]), step, RandomPurpose::kLangevin);
    for (int d = 0; d < D; ++d) p.f[d][i] += -friction[s] * p.v[d][i] + kick[s] * xi[d];
  }
}

template void add_langevin_forces<2>(System<2>&, double, double, double, std::uint64_t);
template void add_langevin_forces<3>(System<3>&, double, double, double, std::uint64_t);

}  // namespace macromd
