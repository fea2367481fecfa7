#include "macromd/integrate/explosion.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "macromd/core/error.hpp"
#include "macromd/core/random.hpp"
#include "macromd/scene/shape.hpp"

namespace macromd {

template <int D>
std::vector<std::size_t> explosion_members(const System<D>& system, const Explosion<D>& blast) {
  const auto& p = system.particles;
  std::vector<std::size_t> members;
  for (std::size_t i = 0; i < p.n_local(); ++i)
    if (system.groups[p.group[i]].motion == Motion::kFree && blast.region->contains(p.position(i)))
      members.push_back(i);
  return members;
}

template <int D>
std::size_t explode(System<D>& system, const Explosion<D>& blast, const NoDeduce<Columns<D>>& whole,
                    std::uint64_t seed, const RankSums& ranks) {
  auto& p = system.particles;
  const std::vector<std::size_t> members = explosion_members(system, blast);
  std::vector<Vec<D>> w(members.size());
  if (blast.mode == ExplosionMode::kRadial) {
    for (std::size_t k = 0; k < members.size(); ++k) w[k] = p.position(members[k]) - blast.center;
  } else {
    const CounterRandom random(seed);
    // The step counter carries the blast's index in its high bits: two blasts at one step draw
    // different numbers.
    const std::uint64_t counter =
        static_cast<std::uint64_t>(system.step) | (static_cast<std::uint64_t>(blast.index) << 48);
    Vec<D> momentum{};
    double mass = 0.0;
    for (std::size_t k = 0; k < members.size(); ++k) {
      const std::size_t i = members[k];
      const double m = system.pairs.mass(p.species[i]);
      const auto xi =
          random.normal(static_cast<std::uint64_t>(p.id[i]), counter, RandomPurpose::kExplosion);
      for (int d = 0; d < D; ++d) w[k][d] = xi[d] / std::sqrt(m);
      momentum += m * w[k];
      mass += m;
    }
    if (!ranks.single()) {  // the blast's mean over every rank's members
      double sums[D + 1];
      for (int d = 0; d < D; ++d) sums[d] = momentum[d];
      sums[D] = mass;
      ranks.sum(sums);
      for (int d = 0; d < D; ++d) momentum[d] = sums[d];
      mass = sums[D];
    }
    for (Vec<D>& wk : w) wk -= momentum * (1.0 / mass);
  }
  double a = 0.0, b = 0.0;
  for (std::size_t k = 0; k < members.size(); ++k) {
    const std::size_t i = members[k];
    const double m = system.pairs.mass(p.species[i]);
    for (int d = 0; d < D; ++d) {
      a += m * w[k][d] * w[k][d];
      b += m * whole[d][i] * w[k][d];
    }
  }
  double n_members = static_cast<double>(members.size());
  if (!ranks.single()) {
    double sums[3] = {a, b, n_members};
    ranks.sum(sums);
    a = sums[0];
    b = sums[1];
    n_members = sums[2];
  }
  if (!(a > 0.0))
    throw RunError(fmt::format(
        "explosion '{}' at step {}: {} free particle(s) in its region, which cannot take its "
        "energy{}",
        blast.name, system.step, static_cast<std::int64_t>(n_members),
        blast.mode == ExplosionMode::kThermal ? " with zero net momentum"
                                              : " (all at the centre)"));
  const double scale = 2.0 * blast.energy / (b + std::sqrt(b * b + 2.0 * a * blast.energy));
  for (std::size_t k = 0; k < members.size(); ++k)
    for (int d = 0; d < D; ++d) p.v[d][members[k]] += scale * w[k][d];
  return static_cast<std::size_t>(n_members);
}

template <int D>
void Explosions<D>::end_of_step(System<D>& system, const StepContext<D>& context) {
  // Due at the first whole step whose time is not before the explosion's (a step's time is
  // exact to round-off, hence the tolerance of a millionth of a step).
  const double now = system.time + 1e-6 * context.dt;
  for (auto it = pending_.begin(); it != pending_.end();) {
    if (it->time > now) {
      ++it;
      continue;
    }
    context.integrator->whole_step_velocities(system, whole_);
    explode(system, *it, whole_, context.seed, *context.ranks);
    it = pending_.erase(it);
  }
}

template <int D>
void Explosions<D>::write_state(StateWriter& out) const {
  out.tag("explosions");
  std::vector<int> indices;
  for (const Explosion<D>& e : pending_) indices.push_back(e.index);
  out.put_vector(indices);
}

template <int D>
void Explosions<D>::read_state(StateReader& in) {
  in.expect("explosions");
  const std::vector<int> still = in.get_vector<int>();
  std::erase_if(pending_, [&](const Explosion<D>& e) {
    return std::find(still.begin(), still.end(), e.index) == still.end();
  });
}

template class Explosions<2>;
template class Explosions<3>;
template std::vector<std::size_t> explosion_members<2>(const System<2>&, const Explosion<2>&);
template std::vector<std::size_t> explosion_members<3>(const System<3>&, const Explosion<3>&);
template std::size_t explode<2>(System<2>&, const Explosion<2>&, const Columns<2>&, std::uint64_t,
                                const RankSums&);
template std::size_t explode<3>(System<3>&, const Explosion<3>&, const Columns<3>&, std::uint64_t,
                                const RankSums&);

}  // namespace macromd
