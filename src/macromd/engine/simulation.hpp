#pragma once
// The engine: a System, the model that acts on it (force terms, group motion rules, step
// operations), how it is executed (domain, halo, neighbour list, leap-frog) and who watches
// (observers). It runs the phases of a step in order and times each (engine/phase_timers.hpp);
// the main loop reads like the algorithm of the paper, section 4. It knows no step operation by
// name: thermostats, tools, walls, explosions and damage tracking are StepOperations added to
// it (integrate/step_operation.hpp).
#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "macromd/core/error.hpp"
#include "macromd/core/system.hpp"
#include "macromd/domain/domain.hpp"
#include "macromd/domain/halo_exchange.hpp"
#include "macromd/engine/last_good_state.hpp"
#include "macromd/engine/phase_timers.hpp"
#include "macromd/force/force_term.hpp"
#include "macromd/integrate/leap_frog.hpp"
#include "macromd/integrate/step_operation.hpp"
#include "macromd/neighbor/neighbor_list.hpp"
#include "macromd/observe/observer.hpp"
#include "macromd/parallel/communicator.hpp"
#include "macromd/parallel/gather.hpp"
#include "macromd/parallel/processor_grid.hpp"
#include "macromd/parallel/rank_halo.hpp"
#include "macromd/parallel/rank_migration.hpp"

namespace macromd {

struct EngineSettings {
  double dt = 0.005;
  double skin = 0.3;
  // Particles closer than this many sigma of their pair at start are refused unless allowed:
  // the repulsion would throw them apart at once.
  double min_start_distance = 0.5;
  bool allow_close_start = false;
  std::uint64_t seed = 1;  // of the run's random numbers (Langevin, thermal explosions)
};

template <int D>
class Simulation {
 public:
  Simulation(System<D> system, ForceField<D> forces, EngineSettings settings);

  void add_observer(std::unique_ptr<Observer<D>> observer);

  // Validates the set-up (throws InputError naming what is wrong), builds the neighbour list,
  // computes F(0) and turns the initial whole-step velocities into leap-frog's v(-1/2). Lets a
  // caller find every input error before it creates any output.
  void prepare();
  // prepare() if not done yet, then lets due observers see step 0. Called once, before the
  // first run() (which calls it if needed).
  void setup();
  // Advances `steps` steps. May be called again (stages); observers keep their intervals.
  // Returns early, at a step boundary, when a stop was requested (core/stop_request.hpp), or
  // after a step at whose end `pause_after` says true (a checkpoint is due).
  void run(std::int64_t steps, const std::function<bool()>& pause_after = {});
  // Lets every observer complete its files.
  void finish();

  // Makes this one rank of a run over comm's ranks, cut by `grid` (parallel/): before prepare(),
  // on every rank, with the same whole system. prepare() keeps the particles this rank owns;
  // the domain step migrates them, the halo step exchanges ghosts with the neighbouring ranks,
  // the decisions of a step (rebuild, stop, observe) are taken together, and observers (added
  // on rank 0 only) see the whole system gathered in id order (parallel/gather.hpp).
  void distribute(const Communicator& comm, const ProcessorGrid<D>& grid);
  [[nodiscard]] bool distributed() const { return comm_ != nullptr; }
  // Load balance of a distributed run (parallel/load_balance.hpp): the grid's faces move at
  // the first neighbour-list build and then at the first build at least `every` steps after
  // the last balance; 0 (the default): never, the sub-domains stay equal.
  void set_balance_every(std::int64_t every) { balance_every_ = every; }
  [[nodiscard]] std::int64_t balances() const { return balances_; }
  // This rank's sub-domains (distributed runs; the faces after the last balance).
  [[nodiscard]] const std::optional<ProcessorGrid<D>>& grid() const { return grid_; }
  // On rank 0, after each step observers saw: each rank's seconds of work so far (its own
  // computation: integrate, neighbour and force phases, not the time spent waiting for other
  // ranks) and its particles, in rank order; empty elsewhere and in a serial run.
  [[nodiscard]] const std::vector<double>& rank_work_seconds() const { return rank_work_; }
  [[nodiscard]] const std::vector<std::int64_t>& rank_particles() const { return rank_particles_; }
  // The state a checkpoint keeps, between two steps: the system, the clock's origin, the
  // neighbour list (neighbor/neighbor_list.hpp), every step operation's and every observer's.
  // On several ranks it is collective and the same as a serial run's, so that it resumes on any
  // number of ranks: every rank's particles and their positions at the last neighbour-list
  // build gathered in id order, the bonds broken on any rank, and rank 0's operations (whose
  // state is the same on every rank) and observers; rank 0 alone fills `out`.
  void write_state(StateWriter& out) const;
  // Continues from a state written by write_state, in place of setup(): after prepare() of the
  // same scenario, with its operations and observers added in the same order and the stage in
  // effect begun. Throws RunError when the state does not fit. On several ranks (collective)
  // every rank reads the whole state, written on any number of ranks, and keeps the particles
  // whose positions at the last build lie in its sub-domain, as that build would have placed
  // them; observers (rank 0's) read theirs on rank 0.
  void restore(StateReader& in);
  // On several ranks (collective): which particles each rank owns, in its order, the grid's
  // faces and the balance's books, for a resume on as many ranks (set_resume_layout); rank 0
  // alone fills `out`. A checkpoint keeps it beside the state, which does not depend on it.
  void write_layout(StateWriter& out) const;
  // Before restore() on several ranks: the layout written by a run on as many ranks with the
  // same processor grid makes each rank own the particles it owned, in their order, so that the
  // resumed run is bitwise the uninterrupted one; another rank count or grid ignores it.
  void set_resume_layout(std::string bytes) { resume_layout_ = std::move(bytes); }
  // The last good state of every rank, gathered on rank 0 in id order (collective; empty
  // elsewhere, or when the ranks did not take theirs at the same step). A serial run's own.
  [[nodiscard]] LastGoodState<D> gathered_last_good() const;

  // Adds a step operation; its hooks run after those of the operations added before it.
  void add_operation(std::unique_ptr<StepOperation<D>> operation);
  // Stage `stage` (from 0) begins: every operation takes its settings for it.
  void begin_stage(std::size_t stage);

  [[nodiscard]] const System<D>& system() const { return system_; }
  [[nodiscard]] System<D>& mutable_system() { return system_; }
  [[nodiscard]] const NeighborList<D>& neighbors() const { return neighbors_; }
  [[nodiscard]] const std::vector<std::unique_ptr<StepOperation<D>>>& operations() const {
    return operations_;
  }
  [[nodiscard]] const PhaseTimers& timings() const { return timers_; }
  [[nodiscard]] const EngineSettings& settings() const { return settings_; }
  [[nodiscard]] std::array<std::vector<double>, D> whole_step_velocities() const;
  // The state at the last neighbour-list build that was finite (for a run that goes unstable).
  // Its positions may be the neighbour list's (LastGoodState::take_at_build): pointed at anew
  // here, so that a Simulation moved since still reads its own.
  [[nodiscard]] const LastGoodState<D>& last_good() const {
    if (last_good_.shared_x) last_good_.shared_x = &neighbors_.positions_at_build();
    return last_good_;
  }

  // What the engine holds between steps, by owner, in bytes of capacity (bench/memory.cpp).
  struct MemoryShare {
    std::string what;
    std::size_t bytes = 0;
  };
  [[nodiscard]] std::vector<MemoryShare> memory_held() const;

 private:
  struct Due {
    bool any = false;    // some observer is due
    bool state = false;  // and one of them needs energies and velocities
  };
  [[nodiscard]] Due due_at(std::int64_t step) const;
  // due_at() as rank 0's observers see it (on every rank).
  [[nodiscard]] Due agreed_due_at(std::int64_t step) const;
  // Whether the run stops here: a stop request on any rank.
  [[nodiscard]] bool stop_now() const;
  void validate_start_distances_on_all_ranks() const;
  void notify_gathered(std::int64_t last_step, bool with_state);
  [[nodiscard]] StepContext<D> context(bool observed) const;
  // The domain, halo and neighbour phases when the list is stale, and then returns true; else
  // the ghosts follow.
  bool update_neighbors();
  void rebuild_neighbors();
  // Moves the grid's faces to balance the ranks' costs (collective; before a domain step).
  void rebalance();
  // Every rank's work seconds and particles to rank 0 (collective).
  void gather_rank_times();
  // `agreed`: on several ranks, a failure on any rank (a bond across a periodic face, found
  // when the bonds are laid out anew after a rebuild) is every rank's (parallel/agreed_failure).
  void compute_forces(bool tally, bool agreed = false);
  void write_gathered_state(StateWriter& out) const;
  // The step operations' and observers' parts of write_state and restore.
  void write_operations_state(StateWriter& out) const;
  void read_operations_state(StateReader& in);
  void run_hook(Hook hook, bool observed);
  void notify(std::int64_t last_step, bool with_state);

  System<D> system_;
  ForceField<D> forces_;
  EngineSettings settings_;
  Domain<D> domain_;
  std::unique_ptr<HaloExchange<D>> halo_;
  NeighborList<D> neighbors_;
  LeapFrog<D> integrator_;
  std::vector<std::unique_ptr<StepOperation<D>>> operations_;
  std::array<std::vector<StepOperation<D>*>, kHookCount> by_hook_;
  std::vector<std::unique_ptr<Observer<D>>> observers_;
  std::array<std::vector<double>, D> velocity_scratch_;
  PhaseTimers timers_;
  bool prepared_ = false;
  bool ready_ = false;
  mutable LastGoodState<D> last_good_;  // mutable: see last_good()
  const Communicator* comm_ = nullptr;  // set by distribute()
  std::optional<ProcessorGrid<D>> grid_;
  GatheredSystem<D> gathered_;                  // rank 0's view for observers
  std::vector<char> shared_broken_;             // per bond: its broken flag is known to every rank
  RankMigration<D>* rank_migration_ = nullptr;  // the domain's and halo's, for a new grid
  RankHalo<D>* rank_halo_ = nullptr;
  std::int64_t balance_every_ = 0;
  std::int64_t balances_ = 0;
  std::int64_t last_balance_step_ = 0;
  std::vector<double> rank_work_;
  std::vector<std::int64_t> rank_particles_;
  std::string resume_layout_;  // set_resume_layout
  // Keeps the particles the resume layout gives this rank (returns false when it does not
  // apply), with their entries of `at` (positions at the last build), in the saved order.
  bool own_as_laid_out(Columns<D>& at);
};

// Two particles that start too close, by global id: an InputError that callers who know where
// the particles came from (a scenario's bodies) can point at.
class CloseStartError : public InputError {
 public:
  CloseStartError(std::string message, std::string hint, std::int64_t first, std::int64_t second)
      : InputError(std::move(message), {}, std::move(hint)), first(first), second(second) {}
  std::int64_t first, second;
};

// The checks setup() makes before any work, exposed for `macromd check`.
template <int D>
void validate_setup(const System<D>& system, const EngineSettings& settings);
// Refuses pairs closer than settings.min_start_distance sigma (needs a built list).
template <int D>
void validate_start_distances(const System<D>& system, const NeighborList<D>& neighbors,
                              const EngineSettings& settings);

}  // namespace macromd
