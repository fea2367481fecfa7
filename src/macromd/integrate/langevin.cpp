#include "macromd/integrate/langevin.hpp"

#include <fmt/format.h>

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

template <int D>
LangevinThermostat<D>::LangevinThermostat(std::vector<LangevinSettings> stages)
    : stages_(std::move(stages)) {
  if (!stages_.empty()) active_ = stages_.front();
}

template <int D>
void LangevinThermostat<D>::begin_stage(std::size_t stage, System<D>& /*system*/) {
  active_ = stage < stages_.size() ? stages_[stage] : LangevinSettings{};
}

template <int D>
void LangevinThermostat<D>::after_force(System<D>& system, const StepContext<D>& context) {
  if (active_.damping > 0.0)
    add_langevin_forces(system, active_.temperature, active_.damping, context.dt, context.seed);
}

template <int D>
std::string LangevinThermostat<D>::describe_stage(std::size_t stage) const {
  if (stage >= stages_.size() || !(stages_[stage].damping > 0.0)) return {};
  return fmt::format(", Langevin T = {} damping {}", stages_[stage].temperature,
                     stages_[stage].damping);
}

template <int D>
void LangevinThermostat<D>::write_state(StateWriter& out) const {
  out.tag("langevin");
  out.put(active_.temperature);
  out.put(active_.damping);
}

template <int D>
void LangevinThermostat<D>::read_state(StateReader& in) {
  in.expect("langevin");
  active_.temperature = in.get<double>();
  active_.damping = in.get<double>();
}

template class LangevinThermostat<2>;
template class LangevinThermostat<3>;
template void add_langevin_forces<2>(System<2>&, double, double, double, std::uint64_t);
template void add_langevin_forces<3>(System<3>&, double, double, double, std::uint64_t);

}  // namespace macromd
