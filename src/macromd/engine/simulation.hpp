#pragma once
// The engine: a System, the model that acts on it (force terms, group motion rules), how it is
// executed (neighbour list, leap-frog) and who watches (observers). The main loop reads like
// the algorithm of the paper, section 4.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "macromd/core/error.hpp"
#include "macromd/core/system.hpp"
#include "macromd/engine/last_good_state.hpp"
#include "macromd/force/force_term.hpp"
#include "macromd/integrate/explosion.hpp"
#include "macromd/integrate/leap_frog.hpp"
#include "macromd/neighbor/neighbor_list.hpp"
#include "macromd/observe/observer.hpp"
#include "macromd/observe/tool_ledger.hpp"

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
  // Returns early, at a step boundary, when a stop was requested (core/stop_request.hpp).
  void run(std::int64_t steps);
  // Lets every observer complete its files.
  void finish();

  // Stage controls. A thermostat rescales the free particles to `temperature` every `every`
  // steps (every = 0 switches it off); tools_move holds kinematic groups still when false.
  // `groups` (per group, nonzero = thermostatted) limits it to some free groups; empty: all.
  void set_thermostat(double temperature, std::int64_t every, std::vector<char> groups = {});
  // A Langevin thermostat (integrate/langevin.hpp) on the free particles from the next force
  // evaluation on; damping = 0 switches it off.
  void set_langevin(double temperature, double damping);
  void set_tools_move(bool move);
  // A one-shot event, applied at the first whole step at or after its time (before observers
  // of that step look).
  void add_explosion(Explosion<D> explosion);
  // Tracks contacts (coordination, damage, and fragments if asked) at every step an observer
  // is due, with contacts closer than `factor` pair sigma; observers find it in StepInfo.
  void track_damage(double factor, bool fragments);

  [[nodiscard]] const System<D>& system() const { return system_; }
  [[nodiscard]] System<D>& mutable_system() { return system_; }
  [[nodiscard]] const NeighborList<D>& neighbors() const { return neighbors_; }
  [[nodiscard]] const LeapFrog<D>& integrator() const { return integrator_; }
  [[nodiscard]] const ToolLedger<D>& tools() const { return tools_; }
  [[nodiscard]] const EngineSettings& settings() const { return settings_; }
  [[nodiscard]] std::array<std::vector<double>, D> whole_step_velocities() const;
  // The state at the last neighbour-list build that was finite (for a run that goes unstable).
  [[nodiscard]] const LastGoodState<D>& last_good() const { return last_good_; }

 private:
  struct Due {
    bool any = false;    // some observer is due
    bool state = false;  // and one of them needs energies and velocities
  };
  [[nodiscard]] Due due_at(std::int64_t step) const;
  void notify(std::int64_t last_step, bool with_state);
  void fire_due_explosions();

  System<D> system_;
  ForceField<D> forces_;
  EngineSettings settings_;
  NeighborList<D> neighbors_;
  LeapFrog<D> integrator_;
  ToolLedger<D> tools_;
  std::vector<std::unique_ptr<Observer<D>>> observers_;
  std::optional<DamageTracker<D>> damage_;
  std::array<std::vector<double>, D> velocity_scratch_;
  bool prepared_ = false;
  bool ready_ = false;
  double thermostat_temperature_ = 0.0;
  std::int64_t thermostat_every_ = 0;
  std::vector<char> thermostat_groups_;
  double langevin_temperature_ = 0.0;
  double langevin_damping_ = 0.0;
  std::vector<Explosion<D>> explosions_;  // not yet applied
  LastGoodState<D> last_good_;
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
