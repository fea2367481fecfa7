#pragma once
// Langevin thermostat for preparation stages: every free particle feels, besides its other
// forces,
//   F_i = -m_i v_i / tau_d + sqrt(2 m_i T / (tau_d dt)) xi_i,
// a friction with damping time tau_d (tau) and a random force whose strength balances it at the
// temperature T (epsilon / k_B, fluctuation-dissipation). xi_i are standard normal numbers from
// the counter-based generator keyed by (seed, particle id, step, kLangevin): they do not depend
// on the order particles are stored in, the thread count or the rank count, and each particle
// is written by one thread only, so runs are bitwise identical for any number of threads.
//
// v_i is leap-frog's stored v(n-1/2). For a free particle the half-step kinetic temperature
// then settles at T / (1 - dt / 2 tau_d), but the whole-step velocity v(n), the mean of the two
// half steps that observers see, has exactly <m v^2> = T per component. Without other forces
// the temperature relaxes as T(t) = T + (T(0) - T) exp(-2 t / tau_d).
#include <cstdint>
#include <vector>

#include "macromd/core/system.hpp"
#include "macromd/integrate/step_operation.hpp"

namespace macromd {

template <int D>
void add_langevin_forces(System<D>& system, double temperature, double damping, double dt,
                         std::uint64_t seed);

// The thermostat as a step operation: its forces are added to every F(n+1) while the stage's
// damping is positive (0: off).
struct LangevinSettings {
  double temperature = 0.0;
  double damping = 0.0;  // tau_d, in tau
};

template <int D>
class LangevinThermostat final : public StepOperation<D> {
 public:
  // Settings per stage; the first are in effect until a stage begins. Stages beyond the list
  // have it off.
  explicit LangevinThermostat(std::vector<LangevinSettings> stages);

  [[nodiscard]] std::string_view name() const override { return "langevin"; }
  [[nodiscard]] unsigned hooks() const override { return kAfterForce; }
  void begin_stage(std::size_t stage, System<D>& system) override;
  void after_force(System<D>& system, const StepContext<D>& context) override;
  [[nodiscard]] std::string describe_stage(std::size_t stage) const override;
  void write_state(StateWriter& out) const override;
  void read_state(StateReader& in) override;

  [[nodiscard]] const LangevinSettings& active() const { return active_; }

 private:
  std::vector<LangevinSettings> stages_;
  LangevinSettings active_;
};

}  // namespace macromd
