#pragma once
// Fields at points over time (`[[output.probe]]`, docs/fields.md): each probe is the disc (2D)
// or ball (3D) of `radius` around its point, averaged over windows like the grid
// (analysis/field_accumulator.hpp, analysis/window_clock.hpp); one table row per probe per
// window. Probes may overlap: a particle counts in every probe it is inside.
#include <functional>
#include <optional>
#include <vector>

#include "macromd/analysis/field_accumulator.hpp"
#include "macromd/analysis/window_clock.hpp"
#include "macromd/observe/observer.hpp"
#include "macromd/observe/profile_window.hpp"

namespace macromd {

template <int D>
class ProbeSeries final : public Observer<D> {
 public:
  using Sink = std::function<void(const ProbeWindow&)>;
  // `done` is called when the run is over (the file of the series is completed).
  ProbeSeries(WindowClock clock, std::int64_t min_samples, std::vector<std::vector<double>> points,
              double radius, FieldSelection fields, Sink sink, std::function<void()> done = {});

  void observe(const System<D>& system, const StepInfo<D>& info) override;
  void write_state(StateWriter& out) const override;
  void read_state(StateReader& in, const System<D>& system) override;
  void finish(const System<D>&) override {
    if (done_) done_();
  }
  [[nodiscard]] const std::optional<ProbeWindow>& last_window() const { return last_; }

 private:
  WindowClock clock_;
  std::int64_t min_samples_;
  std::vector<Vec<D>> points_;
  double radius_, volume_;
  FieldSelection fields_;
  Sink sink_;
  std::function<void()> done_;
  std::optional<FieldAccumulator<D>> sums_;
  std::int64_t window_ = -1;
  std::optional<ProbeWindow> last_;
};

}  // namespace macromd
