#include "macromd/engine/simulation.hpp"

#include <fmt/format.h>

#include <cmath>

#include "macromd/core/error.hpp"
#include "macromd/core/stop_request.hpp"
#include "macromd/integrate/langevin.hpp"
#include "macromd/integrate/velocity_rescale.hpp"
#include "macromd/integrate/wall_motion.hpp"

namespace macromd {

template <int D>
Simulation<D>::Simulation(System<D> system, ForceField<D> forces, EngineSettings settings)
    : system_(std::move(system)),
      forces_(std::move(forces)),
      settings_(settings),
      neighbors_(system_.pairs.max_cutoff(), settings.skin),
      integrator_(settings.dt) {}

template <int D>
void Simulation<D>::add_observer(std::unique_ptr<Observer<D>> observer) {
  observers_.push_back(std::move(observer));
}

template <int D>
void validate_setup(const System<D>& system, const EngineSettings& settings) {
  validate(system.box);
  if (!(settings.dt > 0.0) || !std::isfinite(settings.dt))
    throw InputError(fmt::format("timestep must be a positive number, got {}", settings.dt));
  if (!(settings.skin >= 0.0))
    throw InputError(fmt::format("neighbour skin must be >= 0, got {}", settings.skin));

  const PairTable& pairs = system.pairs;
  for (int d = 0; d < D; ++d) {
    if (!system.box.periodic(d)) continue;
    const double half = 0.5 * system.box.length(d);
    for (int a = 0; a < pairs.size(); ++a)
      for (int b = a; b < pairs.size(); ++b)
        if (pairs(a, b).cutoff > half)
          throw InputError(
              fmt::format("cutoff {} of pair '{}'-'{}' is larger than half the periodic box "
                          "length along {} ({})",
                          pairs(a, b).cutoff, pairs.species()[a].name, pairs.species()[b].name,
                          kAxisName[d], half),
              {}, "make the box larger or the cutoff shorter");
    if (pairs.max_cutoff() + settings.skin > system.box.length(d))
      throw InputError(
          fmt::format("cutoff + skin ({}) exceeds the periodic box length along {} ({})",
                      pairs.max_cutoff() + settings.skin, kAxisName[d], system.box.length(d)));
  }

  if (system.groups.empty()) throw InputError("the system has no group");
  const auto& p = system.particles;
  for (std::size_t i = 0; i < p.n_local(); ++i) {
    if (p.species[i] < 0 || p.species[i] >= pairs.size())
      throw InputError(fmt::format("particle {} has species index {}, but only {} species exist",
                                   p.id[i], p.species[i], pairs.size()));
    if (p.group[i] < 0 || p.group[i] >= static_cast<int>(system.groups.size()))
      throw InputError(fmt::format("particle {} has group index {}, but only {} groups exist",
                                   p.id[i], p.group[i], system.groups.size()));
    for (int d = 0; d < D; ++d) {
      const double xd = p.x[d][i];
      const bool inside = system.box.periodic(d) ? xd >= system.box.lo[d] && xd < system.box.hi[d]
                                                 : xd >= system.box.lo[d] && xd <= system.box.hi[d];
      if (!inside || !std::isfinite(p.v[d][i]))
        throw InputError(fmt::format(
            "particle {} (species '{}') is outside the box at start: {} = {} is not in [{}, {}{}",
            p.id[i], pairs.species()[p.species[i]].name, kAxisName[d], xd, system.box.lo[d],
            system.box.hi[d], system.box.periodic(d) ? ")" : "]"));
    }
  }
}

template <int D>
void validate_start_distances(const System<D>& system, const NeighborList<D>& neighbors,
                              const EngineSettings& settings) {
  if (settings.allow_close_start) return;
  const auto& p = system.particles;
  for (std::size_t i = 0; i < p.n_local(); ++i) {
    for (const std::uint32_t j : neighbors.neighbors_of(i)) {
      const PairParams& pp = system.pairs(p.species[i], p.species[j]);
      const double limit = settings.min_start_distance * pp.sigma;
      double r2 = 0.0;
      for (int d = 0; d < D; ++d) r2 += (p.x[d][i] - p.x[d][j]) * (p.x[d][i] - p.x[d][j]);
      if (r2 < limit * limit)
        throw CloseStartError(
            fmt::format("particles {} and {} start {:.4g} apart, closer than {} sigma ({:.4g}) "
                        "of pair '{}'-'{}': the repulsion would throw them apart",
                        p.id[i], p.id[j], std::sqrt(r2), settings.min_start_distance, limit,
                        system.pairs.species()[p.species[i]].name,
                        system.pairs.species()[p.species[j]].name),
            "space the particles further apart, or allow close starts explicitly", p.id[i],
            p.id[j]);
    }
  }
}

template <int D>
Simulation<D>::Due Simulation<D>::due_at(std::int64_t step) const {
  Due due;
  for (const auto& o : observers_) {
    if (!o->due(step)) continue;
    due.any = true;
    due.state = due.state || o->needs_state();
  }
  return due;
}

template <int D>
std::array<std::vector<double>, D> Simulation<D>::whole_step_velocities() const {
  std::array<std::vector<double>, D> v;
  integrator_.whole_step_velocities(system_, v);
  return v;
}

template <int D>
void Simulation<D>::notify(std::int64_t last_step, bool with_state) {
  if (with_state) integrator_.whole_step_velocities(system_, velocity_scratch_);
  StepInfo<D> info{settings_.dt, &velocity_scratch_, neighbors_.rebuilds(), last_step, &tools_};
  if (damage_) {
    damage_->update(system_);
    info.damage = &*damage_;
  }
  for (const auto& o : observers_)
    if (o->due(system_.step)) o->observe(system_, info);
}

template <int D>
void Simulation<D>::prepare() {
  if (prepared_) return;
  validate_setup(system_, settings_);
  integrator_.set_clock_origin(system_.step, system_.time);
  neighbors_.rebuild(system_);
  validate_start_distances(system_, neighbors_, settings_);
  forces_.compute(system_, neighbors_, true);  // tallied: step 0 may be observed
  tools_.open(system_);
  tools_.start(system_, neighbors_.rebuilds());
  integrator_.start_from_whole_step(system_);
  last_good_.take(system_);
  prepared_ = true;
}

template <int D>
void Simulation<D>::setup() {
  if (ready_) return;
  prepare();
  fire_due_explosions();
  const Due due = due_at(system_.step);
  if (due.any) notify(system_.step, due.state);
  ready_ = true;
}

template <int D>
void Simulation<D>::run(std::int64_t steps) {
  if (!ready_) setup();
  const std::int64_t last = system_.step + steps;
  while (system_.step < last && !stop_requested()) {
    if (!tools_.empty()) tools_.before_step(system_);
    integrator_.advance(system_);  // kick with F(n), drift to n+1, reflect
    if (thermostat_every_ > 0 && system_.step % thermostat_every_ == 0)
      rescale_velocities(system_, thermostat_temperature_, thermostat_groups_);
    if (neighbors_.update_if_needed(system_))  // Verlet list with skin; ghosts follow
      last_good_.take(system_);                // positions just checked finite
    const Due due = due_at(system_.step);
    forces_.compute(system_, neighbors_, due.state);  // F(n+1); energies if observed
    if (langevin_damping_ > 0.0)
      add_langevin_forces(system_, langevin_temperature_, langevin_damping_, integrator_.dt(),
                          settings_.seed);
    if (!system_.walls.empty()) settle_walls(system_, integrator_.dt());  // walls' work
    if (!tools_.empty()) tools_.after_forces(system_, integrator_.dt(), neighbors_.rebuilds());
    if (!explosions_.empty()) fire_due_explosions();
    if (due.any) notify(last, due.state);
  }
}

template <int D>
void Simulation<D>::set_thermostat(double temperature, std::int64_t every,
                                   std::vector<char> groups) {
  thermostat_temperature_ = temperature;
  thermostat_groups_ = std::move(groups);
  thermostat_every_ = every;
}

template <int D>
void Simulation<D>::set_langevin(double temperature, double damping) {
  langevin_temperature_ = temperature;
  langevin_damping_ = damping;
}

template <int D>
void Simulation<D>::add_explosion(Explosion<D> explosion) {
  explosions_.push_back(std::move(explosion));
}

template <int D>
void Simulation<D>::fire_due_explosions() {
  // Due at the first whole step whose time is not before the explosion's (a step's time is
  // exact to round-off, hence the tolerance of a millionth of a step).
  const double now = system_.time + 1e-6 * integrator_.dt();
  for (auto it = explosions_.begin(); it != explosions_.end();) {
    if (it->time > now) {
      ++it;
      continue;
    }
    integrator_.whole_step_velocities(system_, velocity_scratch_);
    explode(system_, *it, velocity_scratch_, settings_.seed);
    it = explosions_.erase(it);
  }
}

template <int D>
void Simulation<D>::set_tools_move(bool move) {
  for (auto& g : system_.groups) g.moving = move;
  for (auto& w : system_.walls) w.moving = move;  // moving walls are tools too
}

template <int D>
void Simulation<D>::track_damage(double factor, bool fragments) {
  validate_contact_distance(system_.box, system_.pairs, factor);
  damage_.emplace(factor, fragments);
}

template <int D>
void Simulation<D>::finish() {
  for (const auto& o : observers_) o->finish(system_);
}

template class Simulation<2>;
template class Simulation<3>;
template void validate_setup<2>(const System<2>&, const EngineSettings&);
template void validate_setup<3>(const System<3>&, const EngineSettings&);
template void validate_start_distances<2>(const System<2>&, const NeighborList<2>&,
                                          const EngineSettings&);
template void validate_start_distances<3>(const System<3>&, const NeighborList<3>&,
                                          const EngineSettings&);

}  // namespace macromd
