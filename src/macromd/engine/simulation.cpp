#include "macromd/engine/simulation.hpp"

#include <fmt/format.h>

#include <bit>
#include <cmath>
#include <unordered_map>

#include "macromd/core/error.hpp"
#include "macromd/core/stop_request.hpp"
#include "macromd/core/system_state.hpp"
#include "macromd/domain/periodic_halo.hpp"
#include "macromd/parallel/agreed_failure.hpp"
#include "macromd/parallel/load_balance.hpp"
#include "macromd/parallel/rank_bonds.hpp"
#include "macromd/parallel/rank_halo.hpp"
#include "macromd/parallel/rank_migration.hpp"

namespace macromd {
namespace {

template <int D>
bool velocities_finite(const System<D>& system) {
  const Particles<D>& p = system.particles;
  for (int d = 0; d < D; ++d)
    for (std::size_t i = 0; i < p.n_local(); ++i)
      if (!std::isfinite(p.v[d][i])) return false;
  return true;
}

// Frees the room the particle columns have beyond their size: appending one particle at a time
// leaves up to as much again, for the whole run.
template <int D>
void shrink_columns(Particles<D>& p) {
  const auto shrink = [](auto& columns) {
    for (auto& c : columns) c.shrink_to_fit();
  };
  shrink(p.x);
  shrink(p.v);
  shrink(p.f);
  shrink(p.image);
  shrink(p.virial);
  p.species.shrink_to_fit();
  p.id.shrink_to_fit();
  p.group.shrink_to_fit();
  p.pe.shrink_to_fit();
}

}  // namespace

template <int D>
Simulation<D>::Simulation(System<D> system, ForceField<D> forces, EngineSettings settings)
    : system_(std::move(system)),
      forces_(std::move(forces)),
      settings_(settings),
      domain_(system_.pairs.max_cutoff() + settings.skin),
      halo_(std::make_unique<PeriodicHalo<D>>()),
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
void Simulation<D>::distribute(const Communicator& comm, const ProcessorGrid<D>& grid) {
  comm_ = &comm;
  grid_ = grid;
  auto migration = std::make_unique<RankMigration<D>>(comm, grid);
  auto halo = std::make_unique<RankHalo<D>>(comm, grid);
  rank_migration_ = migration.get();
  rank_halo_ = halo.get();
  domain_.set_migration(std::move(migration));
  halo_ = std::move(halo);
}

template <int D>
void Simulation<D>::rebalance() {
  const Particles<D>& p = system_.particles;
  // The cost of a particle: itself and its pairs in the list of the last build (whose order
  // the particles still have: the domain step sorts after this).
  std::vector<std::int64_t> cost(p.n_local(), 1);
  if (neighbors_.rebuilds() > 0)
    for (std::size_t i = 0; i < p.n_local(); ++i) cost[i] += neighbors_.count(i);
  const double range = neighbors_.cutoff() + neighbors_.skin();
  grid_->set_cuts(balanced_faces(*comm_, *grid_, p, cost, range));
  rank_migration_->set_grid(*grid_);
  rank_halo_->set_grid(*grid_);
  ++balances_;
  last_balance_step_ = system_.step;
}

template <int D>
void Simulation<D>::gather_rank_times() {
  struct Busy {
    double seconds;
    std::int64_t particles;
  };
  const Busy mine{timers_.seconds(Phase::kIntegrate) + timers_.seconds(Phase::kNeighbor) +
                      timers_.seconds(Phase::kForce),
                  static_cast<std::int64_t>(system_.particles.n_local())};
  const std::vector<Busy> one{mine};
  const auto all = comm_->gather(as_bytes_of(one));
  if (!comm_->root()) return;
  rank_work_.clear();
  rank_particles_.clear();
  for (const auto& bytes : all)
    for (const Busy& b : records_of<Busy>(bytes)) {
      rank_work_.push_back(b.seconds);
      rank_particles_.push_back(b.particles);
    }
}

template <int D>
Simulation<D>::Due Simulation<D>::agreed_due_at(std::int64_t step) const {
  Due due = due_at(step);
  if (!comm_) return due;
  std::int64_t flags[2] = {due.any, due.state};
  comm_->max_in_place(flags);
  return {flags[0] != 0, flags[1] != 0};
}

template <int D>
bool Simulation<D>::stop_now() const {
  if (!comm_) return stop_requested() != 0;
  return comm_->any(stop_requested() != 0);
}

// A pair too close at start may lie on one rank only: the first rank that finds one tells every
// rank, and all throw the same error, which rank 0 reports.
template <int D>
void Simulation<D>::validate_start_distances_on_all_ranks() const {
  std::vector<std::byte> bytes;
  try {
    validate_start_distances(system_, neighbors_, settings_);
  } catch (const CloseStartError& e) {
    const std::string text = fmt::format("{}\n{}\n{}\n{}", e.first, e.second, e.hint(), e.what());
    bytes = bytes_of(text);
  }
  const int first = comm_->min(bytes.empty() ? comm_->size() : comm_->rank());
  if (first == comm_->size()) return;
  comm_->broadcast(bytes, first);
  std::string text = string_of(bytes);
  std::string fields[3];
  for (std::string& f : fields) {
    const std::size_t end = text.find('\n');
    f = text.substr(0, end);
    text.erase(0, end + 1);
  }
  throw CloseStartError(text, fields[2], std::stoll(fields[0]), std::stoll(fields[1]));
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
void Simulation<D>::add_operation(std::unique_ptr<StepOperation<D>> operation) {
  for (int h = 0; h < kHookCount; ++h)
    if (operation->hooks() & (1u << h)) by_hook_[h].push_back(operation.get());
  operations_.push_back(std::move(operation));
}

template <int D>
void Simulation<D>::begin_stage(std::size_t stage) {
  for (const auto& op : operations_) op->begin_stage(stage, system_);
}

template <int D>
StepContext<D> Simulation<D>::context(bool observed) const {
  const RankSums* ranks = comm_ ? static_cast<const RankSums*>(comm_) : &kOneRank;
  return {integrator_.dt(), settings_.seed, &integrator_, observed, ranks};
}

template <int D>
void Simulation<D>::run_hook(Hook hook, bool observed) {
  const int h = std::countr_zero(static_cast<unsigned>(hook));
  if (by_hook_[h].empty()) return;
  const auto timer = timers_.time(Phase::kOperations);
  const StepContext<D> ctx = context(observed);
  for (StepOperation<D>* op : by_hook_[h]) {
    if (comm_ && op->analyses_whole_system()) continue;  // on rank 0's gathered system
    switch (hook) {
      case kAfterDrift:
        op->after_drift(system_, ctx);
        break;
      case kAfterIntegrate:
        op->after_integrate(system_, ctx);
        break;
      case kAfterForce:
        op->after_force(system_, ctx);
        break;
      case kEndOfStep:
        op->end_of_step(system_, ctx);
        break;
    }
  }
}

template <int D>
void Simulation<D>::rebuild_neighbors() {
  const double range = neighbors_.cutoff() + neighbors_.skin();
  {
    const auto timer = timers_.time(Phase::kDomain);
    if (comm_ && balance_every_ > 0 &&
        (balances_ == 0 || system_.step - last_balance_step_ >= balance_every_))
      rebalance();
    // A coordinate that is not finite on any rank is every rank's failure, before migration.
    if (comm_) run_agreed(*comm_, [&] { require_finite_positions(system_); });
    // Finite check, escapes removed, wrap, sort (a new sort epoch), in the list's cell grid.
    domain_.update(system_, &neighbors_.cell_grid());
    // Every rank's broken bonds broken on all, before the exclusions are made anew.
    if (comm_ && !system_.bonds.empty()) share_broken_bonds(*comm_, system_.bonds, shared_broken_);
  }
  {
    const auto timer = timers_.time(Phase::kHalo);
    halo_->build(system_.particles, system_.box, range);
    if (comm_ && !system_.bonds.empty())
      run_agreed(*comm_, [&] { check_bond_reach(*comm_, system_, range); });
  }
  const auto timer = timers_.time(Phase::kNeighbor);
  neighbors_.build(system_);
}

template <int D>
bool Simulation<D>::update_neighbors() {
  bool stale = false;
  std::exception_ptr failure;  // on several ranks: a particle moved too far, told to all below
  {
    const auto timer = timers_.time(Phase::kNeighbor);
    if (!comm_) {
      stale = neighbors_.stale(system_);
    } else {
      try {
        stale = neighbors_.stale(system_);
      } catch (...) {
        failure = std::current_exception();
      }
    }
  }
  if (!stale || comm_) {
    const auto timer = timers_.time(Phase::kDomain);
    stale = stale || domain_.needs_update(system_);
    if (comm_) {  // every rank rebuilds, or none; every rank fails, or none
      std::int64_t flags[2] = {stale ? 1 : 0, failure ? 1 : 0};
      comm_->max_in_place(flags);
      if (flags[1] != 0) agree_on_failure(*comm_, failure);
      stale = flags[0] != 0;
    }
  }
  if (stale) {
    // The last good state may share the list's positions at its build, which the rebuild
    // replaces: it keeps its own copy when the new state could not replace it (a velocity is
    // not finite; non-finite positions stop the run in the domain step, before the list).
    if (comm_ || !velocities_finite(system_)) last_good_.keep_own_positions();
    rebuild_neighbors();
    if (comm_)
      last_good_.take(system_);  // migration may have brought particles of any state
    else
      last_good_.take_at_build(system_, neighbors_.positions_at_build());
    return true;
  }
  const auto timer = timers_.time(Phase::kHalo);
  halo_->update(system_.particles);
  return false;
}

template <int D>
void Simulation<D>::compute_forces(bool tally, bool agreed) {
  const auto timer = timers_.time(Phase::kForce);
  if (comm_ && agreed) {
    run_agreed(*comm_, [&] { forces_.compute(system_, neighbors_, tally); });
    return;
  }
  forces_.compute(system_, neighbors_, tally);
}

template <int D>
void Simulation<D>::notify_gathered(std::int64_t last_step, bool with_state) {
  if (with_state) integrator_.whole_step_velocities(system_, velocity_scratch_);
  if (!system_.bonds.empty()) share_broken_bonds(*comm_, system_.bonds, shared_broken_);
  gather_rank_times();
  gather_system(*comm_, system_, velocity_scratch_, gathered_);
  if (TermEnergies* terms = forces_.term_energies(); terms && with_state) {
    std::vector<double> energies;
    for (const TermEnergy& t : *terms) energies.push_back(t.energy);
    sum_on_root(*comm_, energies);
    for (std::size_t k = 0; k < terms->size(); ++k) (*terms)[k].energy = energies[k];
  }
  // Rank 0 observes; a failure there (a write refused) is every rank's.
  run_agreed(*comm_, [&] {
    if (!comm_->root()) return;
    const StepContext<D> whole{integrator_.dt(), settings_.seed, &integrator_, true, &kOneRank};
    for (const auto& op : operations_)
      if (op->analyses_whole_system()) op->end_of_step(gathered_.system, whole);
    StepInfo<D> info{settings_.dt, &gathered_.velocity, neighbors_.rebuilds(), last_step};
    for (const auto& op : operations_) op->publish(info);
    for (const auto& o : observers_)
      if (o->due(system_.step)) o->observe(gathered_.system, info);
  });
}

template <int D>
void Simulation<D>::notify(std::int64_t last_step, bool with_state) {
  const auto timer = timers_.time(Phase::kObservers);
  if (comm_) {
    notify_gathered(last_step, with_state);
    return;
  }
  if (with_state) integrator_.whole_step_velocities(system_, velocity_scratch_);
  StepInfo<D> info{settings_.dt, &velocity_scratch_, neighbors_.rebuilds(), last_step};
  for (const auto& op : operations_) op->publish(info);
  for (const auto& o : observers_)
    if (o->due(system_.step)) o->observe(system_, info);
}

template <int D>
void Simulation<D>::prepare() {
  if (prepared_) return;
  validate_setup(system_, settings_);
  if (grid_) keep_owned(system_.particles, *grid_);
  integrator_.set_clock_origin(system_.step, system_.time);
  shrink_columns(system_.particles);  // the builders appended one particle at a time
  rebuild_neighbors();
  if (comm_)
    validate_start_distances_on_all_ranks();
  else
    validate_start_distances(system_, neighbors_, settings_);
  compute_forces(true);  // tallied: step 0 may be observed
  {
    const auto timer = timers_.time(Phase::kOperations);
    const StepContext<D> ctx = context(false);
    for (const auto& op : operations_) op->start(system_, ctx);
  }
  integrator_.start_from_whole_step(system_);
  last_good_.take(system_);
  prepared_ = true;
}

template <int D>
void Simulation<D>::setup() {
  if (ready_) return;
  prepare();
  const Due due = agreed_due_at(system_.step);
  run_hook(kEndOfStep, due.any);  // explosions due at step 0; analyses of it
  if (due.any) notify(system_.step, due.state);
  ready_ = true;
}

// One leap-frog step (paper Eq. 24-25) from n to n+1, in phases; the step operations act at
// their hooks (integrate/step_operation.hpp). Forces come at the end, so that observers of step
// n+1 see F(n+1) and whole-step velocities.
template <int D>
void Simulation<D>::run(std::int64_t steps, const std::function<bool()>& pause_after) {
  if (!ready_) setup();
  const std::int64_t last = system_.step + steps;
  while (system_.step < last && !stop_now()) {
    {
      const auto timer = timers_.time(Phase::kIntegrate);
      integrator_.kick_and_drift(system_);  // v(n+1/2) from F(n), group rules; r(n+1)
    }
    run_hook(kAfterDrift, false);  // walls move, tools take their step velocity
    {
      const auto timer = timers_.time(Phase::kIntegrate);
      integrator_.finish_step(system_);  // reflecting faces; the clock reads n+1
    }
    run_hook(kAfterIntegrate, false);         // rescaling thermostat
    const bool rebuilt = update_neighbors();  // domain, halo, list if stale; else ghosts follow
    const Due due = agreed_due_at(system_.step);
    compute_forces(due.state, rebuilt && !system_.bonds.empty());  // F(n+1); tallies if observed
    run_hook(kAfterForce, due.any);  // Langevin forces; books of walls and tools
    run_hook(kEndOfStep, due.any);   // explosions; damage
    if (due.any) notify(last, due.state);
    if (pause_after && pause_after()) return;
  }
}

template <int D>
void Simulation<D>::finish() {
  if (comm_) {
    if (!system_.bonds.empty()) share_broken_bonds(*comm_, system_.bonds, shared_broken_);
    gather_system(*comm_, system_, velocity_scratch_, gathered_);
    run_agreed(*comm_, [&] {
      for (const auto& o : observers_) o->finish(gathered_.system);
    });
    return;
  }
  for (const auto& o : observers_) o->finish(system_);
}

template <int D>
void Simulation<D>::write_state(StateWriter& out) const {
  if (comm_) {
    write_gathered_state(out);
    return;
  }
  write_system_state(out, system_);
  out.tag("clock");
  out.put(integrator_.origin_step());
  out.put(integrator_.origin_time());
  neighbors_.write_state(out);
  write_operations_state(out);
}

template <int D>
void Simulation<D>::write_gathered_state(StateWriter& out) const {
  const Particles<D>& p = system_.particles;
  GatheredSystem<D> whole;
  gather_system(*comm_, system_, Columns<D>{}, whole);
  struct AtBuild {
    std::int64_t id;
    double x[D];
  };
  typename NeighborList<D>::SavedState list = neighbors_.saved_state();
  std::vector<AtBuild> mine(p.n_local());
  for (std::size_t i = 0; i < p.n_local(); ++i) {
    mine[i].id = p.id[i];
    for (int d = 0; d < D; ++d) mine[i].x[d] = list.x_at_build[d][i];
  }
  const std::vector<AtBuild> at_build = gather_by_id(*comm_, mine);
  std::vector<std::int64_t> broken;  // a bond broken on a rank may not be shared yet
  for (std::size_t k = 0; k < system_.bonds.size(); ++k)
    if (system_.bonds[k].broken) broken.push_back(static_cast<std::int64_t>(k));
  const auto broken_on_ranks = comm_->gather(as_bytes_of(broken));
  // Each rank counts its own exclusion changes; both counts only grow, so their sums differ
  // exactly when some rank's list is stale for a broken bond.
  std::int64_t changes[2] = {system_.exclusion_changes, list.exclusion_changes_at_build};
  comm_->sum_in_place(changes);
  std::int64_t longest_row = static_cast<std::int64_t>(list.longest_row);
  comm_->max_in_place({&longest_row, 1});
  if (!comm_->root()) return;

  whole.system.exclusion_changes = changes[0];
  for (const auto& bytes : broken_on_ranks)
    for (const std::int64_t k : records_of<std::int64_t>(bytes))
      whole.system.bonds[static_cast<std::size_t>(k)].broken = true;
  write_system_state(out, whole.system);
  out.tag("clock");
  out.put(integrator_.origin_step());
  out.put(integrator_.origin_time());
  list.longest_row = static_cast<std::uint64_t>(longest_row);
  list.exclusion_changes_at_build = changes[1];
  for (int d = 0; d < D; ++d) {
    list.x_at_build[d].resize(at_build.size());
    for (std::size_t i = 0; i < at_build.size(); ++i) list.x_at_build[d][i] = at_build[i].x[d];
  }
  NeighborList<D>::write_state(out, list);
  write_operations_state(out);
}

template <int D>
void Simulation<D>::write_operations_state(StateWriter& out) const {
  out.put<std::uint64_t>(operations_.size());
  for (const auto& op : operations_) {
    out.tag(op->name());
    op->write_state(out);
  }
  std::uint64_t kept = 0;
  for (const auto& o : observers_) kept += o->in_checkpoint();
  out.put(kept);
  for (const auto& o : observers_) {
    if (!o->in_checkpoint()) continue;
    out.tag("observer");
    o->write_state(out);
  }
}

// Keeps owned particles keep[0], keep[1], ... in that order, with their forces (which
// Particles' own reordering leaves alone: it runs before forces are known) and entries of `at`.
template <int D>
void keep_in_order(Particles<D>& p, const std::vector<std::uint32_t>& keep, Columns<D>& at) {
  Columns<D> f, kept_at;
  for (int d = 0; d < D; ++d)
    for (const std::uint32_t i : keep) {
      f[d].push_back(p.f[d][i]);
      kept_at[d].push_back(at[d][i]);
    }
  std::vector<char> others(p.n_local(), 1);
  for (const std::uint32_t i : keep) others[i] = 0;
  // After the removal the kept particles are in increasing old index: old index i is at
  // new_index[i]; then particle k of `keep` is moved to k.
  std::vector<std::uint32_t> new_index(p.n_local(), 0);
  std::uint32_t next = 0;
  for (std::size_t i = 0; i < p.n_local(); ++i)
    if (!others[i]) new_index[i] = next++;
  p.remove_flagged(others);
  std::vector<std::uint32_t> order(keep.size());
  for (std::size_t k = 0; k < keep.size(); ++k) order[k] = new_index[keep[k]];
  p.permute(order);
  for (int d = 0; d < D; ++d) p.f[d] = std::move(f[d]);
  at = std::move(kept_at);
}

// The particles whose positions `at` lie in this rank's sub-domain, in their order.
template <int D>
void keep_owned_at(Particles<D>& p, Columns<D>& at, const ProcessorGrid<D>& grid) {
  std::vector<std::uint32_t> keep;
  for (std::size_t i = 0; i < p.n_local(); ++i) {
    Vec<D> x;
    for (int d = 0; d < D; ++d) x[d] = at[d][i];
    if (grid.owner_of(x) == grid.rank) keep.push_back(static_cast<std::uint32_t>(i));
  }
  keep_in_order<D>(p, keep, at);
}

template <int D>
void Simulation<D>::restore(StateReader& in) {
  if (!prepared_) prepare();
  read_system_state(in, system_);
  in.expect("clock");
  const auto origin_step = in.get<std::int64_t>();
  const auto origin_time = in.get<double>();
  integrator_.set_clock_origin(origin_step, origin_time);
  const double range = neighbors_.cutoff() + neighbors_.skin();
  // The rows of the last build, from the positions it saw: the same ghosts, the same order.
  const auto make_ghosts = [&] { halo_->build(system_.particles, system_.box, range); };
  if (comm_) {
    typename NeighborList<D>::SavedState list = NeighborList<D>::read_state(in);
    if (list.x_at_build[0].size() != system_.particles.n_local())
      throw RunError("the saved neighbour list is of another number of particles");
    if (!own_as_laid_out(list.x_at_build))
      keep_owned_at<D>(system_.particles, list.x_at_build, *grid_);
    neighbors_.restore(std::move(list), system_, make_ghosts);
  } else {
    neighbors_.restore(in, system_, make_ghosts);
  }
  halo_->update(system_.particles);  // the ghosts follow today's positions
  read_operations_state(in);
  last_good_.take(system_);
  ready_ = true;
}

template <int D>
void Simulation<D>::write_layout(StateWriter& out) const {
  const std::vector<std::int64_t> mine(
      system_.particles.id.begin(),
      system_.particles.id.begin() + static_cast<std::ptrdiff_t>(system_.particles.n_local()));
  const auto all = comm_->gather(as_bytes_of(mine));
  if (!comm_->root()) return;
  out.tag("layout");
  out.put<std::int32_t>(comm_->size());
  out.put_vector(std::vector<int>(grid_->dims.begin(), grid_->dims.end()));
  for (int d = 0; d < D; ++d) out.put_vector(grid_->cuts[d]);
  out.put(balance_every_);
  out.put(balances_);
  out.put(last_balance_step_);
  for (const auto& bytes : all) out.put_vector(records_of<std::int64_t>(bytes));
}

template <int D>
bool Simulation<D>::own_as_laid_out(Columns<D>& at) {
  if (resume_layout_.empty()) return false;
  StateReader in(resume_layout_);
  in.expect("layout");
  if (in.get<std::int32_t>() != comm_->size()) return false;
  if (in.get_vector<int>() != std::vector<int>(grid_->dims.begin(), grid_->dims.end()))
    return false;
  std::array<std::vector<double>, D> cuts;
  for (int d = 0; d < D; ++d) cuts[d] = in.get_vector<double>();
  const auto balance_every = in.get<std::int64_t>();
  const auto balances = in.get<std::int64_t>();
  const auto last_balance_step = in.get<std::int64_t>();
  std::vector<std::int64_t> ids;
  for (int r = 0; r <= comm_->rank(); ++r) ids = in.get_vector<std::int64_t>();
  // Every particle read (all ranks'), by id; this rank's in the saved order.
  Particles<D>& p = system_.particles;
  std::unordered_map<std::int64_t, std::uint32_t> index;
  for (std::size_t i = 0; i < p.n_local(); ++i)
    index.emplace(p.id[i], static_cast<std::uint32_t>(i));
  std::vector<std::uint32_t> keep;
  for (const std::int64_t id : ids) {
    const auto it = index.find(id);
    if (it == index.end())
      throw RunError(fmt::format("the saved layout names particle {}, not in the state", id));
    keep.push_back(it->second);
  }
  keep_in_order<D>(p, keep, at);
  bool cut = false;
  for (int d = 0; d < D; ++d) cut = cut || !cuts[d].empty();
  if (cut) {
    grid_->set_cuts(cuts);
    rank_migration_->set_grid(*grid_);
    rank_halo_->set_grid(*grid_);
  }
  if (balance_every_ == 0) balance_every_ = balance_every;
  balances_ = balances;
  last_balance_step_ = last_balance_step;
  return true;
}

template <int D>
void Simulation<D>::read_operations_state(StateReader& in) {
  if (in.get<std::uint64_t>() != operations_.size())
    throw RunError("the saved state has another set of step operations");
  for (const auto& op : operations_) {
    in.expect(op->name());
    op->read_state(in);
  }
  if (comm_ && !comm_->root()) return;  // the observers are rank 0's
  std::uint64_t kept = 0;
  for (const auto& o : observers_) kept += o->in_checkpoint();
  if (in.get<std::uint64_t>() != kept) throw RunError("the saved state has another set of outputs");
  for (const auto& o : observers_) {
    if (!o->in_checkpoint()) continue;
    in.expect("observer");
    o->read_state(in, system_);
  }
  if (!in.at_end()) throw RunError("the saved state has more bytes than this run reads");
}

template <int D>
LastGoodState<D> Simulation<D>::gathered_last_good() const {
  if (!comm_) return last_good_;
  struct Record {
    std::int64_t id;
    double x[D], v[D];
    std::int32_t species, group;
  };
  const LastGoodState<D>& mine = last_good_;
  std::vector<Record> records(mine.id.size());
  for (std::size_t i = 0; i < records.size(); ++i) {
    records[i].id = mine.id[i];
    for (int d = 0; d < D; ++d) {
      records[i].x[d] = mine.positions()[d][i];
      records[i].v[d] = mine.v[d][i];
    }
    records[i].species = mine.species[i];
    records[i].group = mine.group[i];
  }
  const std::vector<Record> all = gather_by_id(*comm_, records);
  std::int64_t steps[2] = {mine.step, -mine.step};  // the latest and the earliest
  comm_->max_in_place(steps);
  LastGoodState<D> whole;
  if (!comm_->root() || steps[0] != -steps[1] || mine.empty()) return whole;
  for (const Record& r : all) {
    for (int d = 0; d < D; ++d) {
      whole.x[d].push_back(r.x[d]);
      whole.v[d].push_back(r.v[d]);
    }
    whole.id.push_back(r.id);
    whole.species.push_back(r.species);
    whole.group.push_back(r.group);
  }
  whole.step = mine.step;
  whole.time = mine.time;
  return whole;
}

namespace {

template <typename T>
std::size_t capacity_bytes(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}
template <typename T, std::size_t K>
std::size_t capacity_bytes(const std::array<std::vector<T>, K>& columns) {
  std::size_t total = 0;
  for (const auto& c : columns) total += capacity_bytes(c);
  return total;
}

}  // namespace

template <int D>
std::vector<typename Simulation<D>::MemoryShare> Simulation<D>::memory_held() const {
  const Particles<D>& p = system_.particles;
  const LastGoodState<D>& g = last_good_;
  return {
      {"particles: x, v", capacity_bytes(p.x) + capacity_bytes(p.v)},
      {"particles: f", capacity_bytes(p.f)},
      {"particles: id, species, group",
       capacity_bytes(p.id) + capacity_bytes(p.species) + capacity_bytes(p.group)},
      {"particles: image", capacity_bytes(p.image)},
      {"particles: pe, virial", capacity_bytes(p.pe) + capacity_bytes(p.virial)},
      {"neighbour table", neighbors_.table().bytes()},
      {"neighbour positions at build", neighbors_.positions_at_build_bytes()},
      {"cell grid (neighbour list)", neighbors_.grid_bytes()},
      {"cell grid (domain sort)", domain_.bytes()},
      {"halo (ghost sources, shifts)",
       halo_->size() * (sizeof(std::uint32_t) + D * sizeof(double))},
      {"last good state (positions shared when possible)",
       capacity_bytes(g.x) + capacity_bytes(g.v) + capacity_bytes(g.id) +
           capacity_bytes(g.species) + capacity_bytes(g.group)},
      {"whole-step velocities (observers)", capacity_bytes(velocity_scratch_)},
  };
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
