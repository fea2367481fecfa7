#include "macromd/scene/velocities.hpp"

#include <fmt/format.h>

#include <cmath>
#include <vector>

#include "macromd/core/error.hpp"
#include "macromd/core/random.hpp"

namespace macromd {

template <int D>
void assign_temperature(System<D>& system, double temperature, std::uint64_t seed,
                        const std::function<bool(std::size_t)>& selected) {
  if (!(temperature >= 0.0) || !std::isfinite(temperature))
    throw InputError(fmt::format("temperature must be >= 0, got {}", temperature));
  auto& p = system.particles;
  const CounterRandom random(seed);
  std::vector<std::size_t> chosen;
  for (std::size_t i = 0; i < p.n_local(); ++i)
    if (!selected || selected(i)) chosen.push_back(i);
  if (chosen.empty()) return;

  Vec<D> momentum{};
  double mass = 0.0;
  for (const std::size_t i : chosen) {
    const double m = system.pairs.mass(p.species[i]);
    const auto g =
        random.normal(static_cast<std::uint64_t>(p.id[i]), 0, RandomPurpose::kInitialVelocity);
    for (int d = 0; d < D; ++d) {
      p.v[d][i] = std::sqrt(temperature / m) * g[d];
      momentum[d] += m * p.v[d][i];
    }
    mass += m;
  }
  double kinetic = 0.0;
  for (const std::size_t i : chosen) {
    const double m = system.pairs.mass(p.species[i]);
    for (int d = 0; d < D; ++d) {
      p.v[d][i] -= momentum[d] / mass;
      kinetic += 0.5 * m * p.v[d][i] * p.v[d][i];
    }
  }
  const std::size_t n = chosen.size();
  const double dof = n > 1 ? static_cast<double>(D * n - D) : static_cast<double>(D * n);
  const double scale = kinetic > 0.0 ? std::sqrt(temperature * dof / (2.0 * kinetic)) : 0.0;
  for (const std::size_t i : chosen)
    for (int d = 0; d < D; ++d) p.v[d][i] *= scale;
}

template void assign_temperature<2>(System<2>&, double, std::uint64_t,
                                    const std::function<bool(std::size_t)>&);
template void assign_temperature<3>(System<3>&, double, std::uint64_t,
                                    const std::function<bool(std::size_t)>&);

}  // namespace macromd
