#pragma once
// Velocity rescaling, the simplest thermostat, for preparation stages: the thermal part of the
// free particles' velocities (relative to their centre of mass) is scaled so that their
// temperature, 2 K_th / (D N - D), equals the target. It acts on leap-frog's half-step
// velocities, which is the usual approximation; sums run serially in index order, so the result
// does not depend on the thread count (and on several ranks are added in rank order).
#include <cstdint>
#include <vector>

#include "macromd/core/system.hpp"
#include "macromd/integrate/step_operation.hpp"

namespace macromd {

// `groups`, when not empty, says per group whether it is thermostatted (free groups only);
// their centre of mass is removed as a whole. On several ranks the sums (mass, momentum,
// kinetic energy, count) are totalled by `ranks`, so every rank scales by the same factor.
template <int D>
void rescale_velocities(System<D>& system, double target_temperature,
                        const std::vector<char>& groups = {}, const RankSums& ranks = kOneRank);

// The thermostat as a step operation: after the step that makes the clock a multiple of
// `every` (0: off), the selected free particles are rescaled to `temperature`, before the
// neighbour list and F(n+1) (which does not depend on velocities) are made.
struct RescaleSettings {
  double temperature = 0.0;
  std::int64_t every = 0;
  std::vector<char> groups;  // per group, nonzero = thermostatted; empty: every free group
};

template <int D>
class VelocityRescale final : public StepOperation<D> {
 public:
  // Settings per stage; the first are in effect until a stage begins. Stages beyond the list
  // have the thermostat off.
  explicit VelocityRescale(std::vector<RescaleSettings> stages);

  [[nodiscard]] std::string_view name() const override { return "velocity_rescale"; }
  [[nodiscard]] unsigned hooks() const override { return kAfterIntegrate; }
  void begin_stage(std::size_t stage, System<D>& system) override;
  void after_integrate(System<D>& system, const StepContext<D>& context) override;
  [[nodiscard]] std::string describe_stage(std::size_t stage) const override;
  void write_state(StateWriter& out) const override;
  void read_state(StateReader& in) override;

  [[nodiscard]] const RescaleSettings& active() const { return active_; }

 private:
  std::vector<RescaleSettings> stages_;
  RescaleSettings active_;
};

}  // namespace macromd
