#pragma once
// Step operations: what acts on the system besides the forces and the integrator's group motion
// rules (thermostats, tools' books, moving walls, explosions, damage tracking), in the spirit of
// LAMMPS fixes with their masks and HOOMD's updaters. An operation names the hooks it uses; the
// engine (engine/simulation.hpp) calls each hook of every operation that uses it, in the order
// the operations were added, at these points of a step n -> n+1:
//
//   kick v(n+1/2), drift r(n+1)            integrator
//   after_drift                            clock still at t(n): walls move, tools take u(n)
//   reflecting faces, clock to n+1         integrator
//   after_integrate                        velocities may change here (rescaling thermostat)
//   domain, halo, neighbour list           if the list is stale
//   F(n+1)                                 force terms
//   after_force                            forces may change here (Langevin); books of F(n+1)
//   end_of_step                            one-shot events, analyses; then observers
//
// start() runs once after F(0), begin_stage() when a stage begins (its settings take effect).
// Each operation owns its state and writes it to and reads it from a StateWriter/StateReader
// (core/state_stream.hpp), which is what a checkpoint stores. One virtual call per operation per
// hook per step: the per-particle work inside is the operation's own loop.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "macromd/core/rank_sums.hpp"
#include "macromd/core/state_stream.hpp"
#include "macromd/core/system.hpp"
#include "macromd/integrate/leap_frog.hpp"

namespace macromd {

template <int D>
struct StepInfo;  // observe/observer.hpp: what observers get

// The hooks an operation uses, as bits of StepOperation::hooks().
enum Hook : unsigned {
  kAfterDrift = 1u << 0,
  kAfterIntegrate = 1u << 1,
  kAfterForce = 1u << 2,
  kEndOfStep = 1u << 3,
};
inline constexpr int kHookCount = 4;

// What the engine tells an operation at a hook.
template <int D>
struct StepContext {
  double dt = 0.0;
  std::uint64_t seed = 1;                   // of the run's random numbers
  const LeapFrog<D>* integrator = nullptr;  // for whole-step velocities
  bool observed = false;                    // an observer is due at the end of this step
  // Totals over the ranks of a distributed run (core/rank_sums.hpp); one rank: nothing to add.
  // An operation that sums over particles sums its own and passes the partial sums here.
  const RankSums* ranks = &kOneRank;
};

template <int D>
class StepOperation {
 public:
  virtual ~StepOperation() = default;
  [[nodiscard]] virtual std::string_view name() const = 0;
  // The Hook bits of the hooks this operation implements.
  [[nodiscard]] virtual unsigned hooks() const = 0;

  // Once, after F(0) is known and before the first step.
  virtual void start(System<D>& /*system*/, const StepContext<D>& /*context*/) {}
  // Stage `stage` (counted from 0) begins: its settings take effect.
  virtual void begin_stage(std::size_t /*stage*/, System<D>& /*system*/) {}

  virtual void after_drift(System<D>& /*system*/, const StepContext<D>& /*context*/) {}
  virtual void after_integrate(System<D>& /*system*/, const StepContext<D>& /*context*/) {}
  virtual void after_force(System<D>& /*system*/, const StepContext<D>& /*context*/) {}
  virtual void end_of_step(System<D>& /*system*/, const StepContext<D>& /*context*/) {}

  // Whether this operation only analyses the system for observers, at its end_of_step, and
  // changes nothing in it (damage tracking, whose books are kept by particle id over the whole
  // system): on several ranks the engine then runs its end_of_step on rank 0 alone, on the
  // system gathered in id order for observers, instead of on each rank's part.
  [[nodiscard]] virtual bool analyses_whole_system() const { return false; }
  // Hands observers what they may read of this operation (StepInfo's tools, damage).
  virtual void publish(StepInfo<D>& /*info*/) const {}
  // Its settings in stage `stage`, as ", ..." for `macromd check` ("" if it has none there).
  [[nodiscard]] virtual std::string describe_stage(std::size_t /*stage*/) const { return {}; }

  virtual void write_state(StateWriter& out) const = 0;
  virtual void read_state(StateReader& in) = 0;
};

}  // namespace macromd
