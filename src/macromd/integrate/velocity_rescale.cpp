#include "macromd/integrate/velocity_rescale.hpp"

#include <fmt/format.h>

#include <cmath>

namespace macromd {

template <int D>
void rescale_velocities(System<D>& system, double target_temperature,
                        const std::vector<char>& groups, const RankSums& ranks) {
  auto& p = system.particles;
  const auto selected = [&](std::size_t i) {
    return system.groups[p.group[i]].motion == Motion::kFree &&
           (groups.empty() || groups[p.group[i]]);
  };
  const std::size_t n = p.n_local();
  Vec<D> momentum{};
  double mass = 0.0, kinetic = 0.0;
  std::int64_t n_free = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!selected(i)) continue;
    const double m = system.pairs.mass(p.species[i]);
    for (int d = 0; d < D; ++d) {
      momentum[d] += m * p.v[d][i];
      kinetic += 0.5 * m * p.v[d][i] * p.v[d][i];
    }
    mass += m;
    ++n_free;
  }
  if (!ranks.single()) {
    // This rank's sums, then the totals (every rank gets the same, so all scale alike).
    double sums[D + 3];
    for (int d = 0; d < D; ++d) sums[d] = momentum[d];
    sums[D] = mass;
    sums[D + 1] = kinetic;
    sums[D + 2] = static_cast<double>(n_free);  // exact below 2^53
    ranks.sum(sums);
    for (int d = 0; d < D; ++d) momentum[d] = sums[d];
    mass = sums[D];
    kinetic = sums[D + 1];
    n_free = static_cast<std::int64_t>(sums[D + 2]);
  }
  if (n_free < 2) return;
  const double thermal = kinetic - 0.5 * dot(momentum, momentum) / mass;
  if (!(thermal > 0.0)) return;
  const double dof = static_cast<double>(D * n_free - D);
  const double scale = std::sqrt(target_temperature * dof / (2.0 * thermal));
  const Vec<D> v_com = momentum * (1.0 / mass);
  for (std::size_t i = 0; i < n; ++i) {
    if (!selected(i)) continue;
    for (int d = 0; d < D; ++d) p.v[d][i] = v_com[d] + scale * (p.v[d][i] - v_com[d]);
  }
}

template <int D>
VelocityRescale<D>::VelocityRescale(std::vector<RescaleSettings> stages)
    : stages_(std::move(stages)) {
  if (!stages_.empty()) active_ = stages_.front();
}

template <int D>
void VelocityRescale<D>::begin_stage(std::size_t stage, System<D>& /*system*/) {
  active_ = stage < stages_.size() ? stages_[stage] : RescaleSettings{};
}

template <int D>
void VelocityRescale<D>::after_integrate(System<D>& system, const StepContext<D>& context) {
  if (active_.every > 0 && system.step % active_.every == 0)
    rescale_velocities(system, active_.temperature, active_.groups, *context.ranks);
}

template <int D>
std::string VelocityRescale<D>::describe_stage(std::size_t stage) const {
  if (stage >= stages_.size() || stages_[stage].every <= 0) return {};
  return fmt::format(", thermostat T = {} every {}", stages_[stage].temperature,
                     stages_[stage].every);
}

template <int D>
void VelocityRescale<D>::write_state(StateWriter& out) const {
  out.tag("velocity_rescale");
  out.put(active_.temperature);
  out.put(active_.every);
  out.put_vector(active_.groups);
}

template <int D>
void VelocityRescale<D>::read_state(StateReader& in) {
  in.expect("velocity_rescale");
  active_.temperature = in.get<double>();
  active_.every = in.get<std::int64_t>();
  active_.groups = in.get_vector<char>();
}

template class VelocityRescale<2>;
template class VelocityRescale<3>;
template void rescale_velocities<2>(System<2>&, double, const std::vector<char>&, const RankSums&);
template void rescale_velocities<3>(System<3>&, double, const std::vector<char>&, const RankSums&);

}  // namespace macromd
