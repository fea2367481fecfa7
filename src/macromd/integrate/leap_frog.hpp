#pragma once
// Leap-frog integration, paper Eq. 24-25, in reduced units:
//   v(n+1/2) = v(n-1/2) + F(n)/m dt,     r(n+1) = r(n) + v(n+1/2) dt.
// Velocities live at half steps and positions at whole steps. The velocity at a whole step,
// needed for the kinetic energy and temperature, is v(n) = v(n-1/2) + F(n)/(2m) dt, the mean
// of the two half-step velocities around it; this is exactly the velocity of the equivalent
// velocity-Verlet scheme, so the energies agree with LAMMPS's `fix nve` step by step.
//
// Group motion rules are applied in the same pass: fixed particles keep v = 0 and do not move,
// kinematic ones move with their group's prescribed velocity whatever the force.
#include <array>
#include <cstdint>
#include <vector>

#include "macromd/core/system.hpp"

namespace macromd {

template <int D>
class LeapFrog {
 public:
  explicit LeapFrog(double dt) : dt_(dt) {}

  [[nodiscard]] double dt() const { return dt_; }
  // The clock is time = origin_time + (step - origin_step) dt, not a running sum, so that it
  // carries no accumulated round-off; a new timestep starts a new origin.
  void set_clock_origin(std::int64_t step, double time) {
    origin_step_ = step;
    origin_time_ = time;
  }
  [[nodiscard]] std::int64_t origin_step() const { return origin_step_; }
  [[nodiscard]] double origin_time() const { return origin_time_; }

  // One step in two halves, between which step operations act on the drifted positions (walls
  // move, integrate/step_operation.hpp): the kick and drift with the current forces F(n), then
  // the box's reflecting faces and the clock's move to step n+1.
  void kick_and_drift(System<D>& system) const;
  void finish_step(System<D>& system) const;

  // Converts whole-step velocities v(n) into the half-step v(n-1/2) = v(n) - F(n)/(2m) dt that
  // leap-frog carries; done once, after the first force evaluation.
  void start_from_whole_step(System<D>& system) const;

  // Velocities at the current whole step, for observers (owned particles).
  void whole_step_velocities(const System<D>& system,
                             std::array<std::vector<double>, D>& out) const;

 private:
  double dt_;
  std::int64_t origin_step_ = 0;
  double origin_time_ = 0.0;
};

}  // namespace macromd
