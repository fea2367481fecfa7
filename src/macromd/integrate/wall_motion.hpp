#pragma once
// The motion rule of analytic walls (core/wall.hpp) and the books of their work.
//
// move_walls runs inside the leap-frog step, after the drift to r(n+1): each wall moves by
// u dt, with u its prescribed velocity at the start of the step (as kinematic groups do), and a
// reflecting wall then mirrors every selected free particle that has crossed it to the side it
// belongs on, x -> 2 X(n+1) - x, and reflects its normal velocity in the wall's frame,
// v -> 2u - v. For a fixed wall (u = 0) this is specular reflection and keeps |v|: no energy
// is made or lost. The kinetic energy a reflection adds, m (v'^2 - v^2) / 2 = 2 m u (u - v),
// is the work of a moving reflecting wall, booked exactly; the momentum it gives the particles
// divided by dt is the force on the wall for that step.
//
// settle_walls runs after F(n+1): for a Lennard-Jones wall the work of the step is the
// trapezoid  W += -(F(n) + F(n+1))/2 u dt  with F the force on the wall, the same rule as a
// tool's (observe/tool_ledger.hpp), so that total energy(t) - total energy(0) = W(t) up to
// O(dt^2). Particles are visited serially in index order: deterministic for any thread count.
//
// On several ranks every rank holds every wall and moves it alike; each books the reflections
// and the LJ force of the particles it owns, and the totals come from RankSums (rank order),
// so the walls' books agree on every rank: the impulse and work of reflections in move_walls,
// the force of an LJ wall (which force/wall_force.hpp leaves as this rank's part) in
// total_wall_forces, at the start and after every force evaluation.
#include <vector>

#include "macromd/core/system.hpp"
#include "macromd/integrate/step_operation.hpp"

namespace macromd {

template <int D>
void move_walls(System<D>& system, double dt, const RankSums& ranks = kOneRank);

// The LJ walls' forces summed over the ranks (nothing on one rank).
template <int D>
void total_wall_forces(System<D>& system, const RankSums& ranks);

template <int D>
void settle_walls(System<D>& system, double dt);

// The two as a step operation on System::walls, which also holds moving walls still in stages
// that hold the tools still (moving walls are tools too). The walls' positions and books are
// part of the System; the operation's own state is the stage's flag.
template <int D>
class WallMotion final : public StepOperation<D> {
 public:
  // Per stage, whether walls move; the first is in effect until a stage begins. Stages beyond
  // the list let them move.
  explicit WallMotion(std::vector<char> moving_per_stage = {});

  [[nodiscard]] std::string_view name() const override { return "wall_motion"; }
  [[nodiscard]] unsigned hooks() const override { return kAfterDrift | kAfterForce; }
  void start(System<D>& system, const StepContext<D>& context) override;
  void begin_stage(std::size_t stage, System<D>& system) override;
  void after_drift(System<D>& system, const StepContext<D>& context) override;
  void after_force(System<D>& system, const StepContext<D>& context) override;
  void write_state(StateWriter& out) const override;
  void read_state(StateReader& in) override;

 private:
  std::vector<char> moving_per_stage_;
  bool moving_ = true;
};

}  // namespace macromd
