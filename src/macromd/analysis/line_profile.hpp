#pragma once
// A field along a line (`[[output.profile]]`, docs/fields.md): the segment from `start` to `end`
// cut into `bins` equal pieces; bin k holds the particles whose projection on the line falls in
// piece k and whose distance from the line is at most width / 2 (a strip in 2D, a cylinder in
// 3D). Bin volume: (L / bins) * width in 2D, (L / bins) * pi (width / 2)^2 in 3D. Averaged over
// windows like the grid (analysis/field_accumulator.hpp, analysis/window_clock.hpp); periodic
// images are not folded in, so the strip should lie inside the box.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "macromd/analysis/field_accumulator.hpp"
#include "macromd/analysis/window_clock.hpp"
#include "macromd/observe/observer.hpp"
#include "macromd/observe/profile_window.hpp"

namespace macromd {

template <int D>
class LineProfile final : public Observer<D> {
 public:
  using Sink = std::function<void(const ProfileWindow&)>;
  LineProfile(WindowClock clock, std::int64_t min_samples, std::vector<double> start,
              std::vector<double> end, std::int64_t bins, double width, FieldSelection fields,
              Sink sink);

  void observe(const System<D>& system, const StepInfo<D>& info) override;
  void write_state(StateWriter& out) const override;
  void read_state(StateReader& in, const System<D>& system) override;
  [[nodiscard]] const std::optional<ProfileWindow>& last_window() const { return last_; }

 private:
  WindowClock clock_;
  std::int64_t min_samples_;
  Vec<D> start_{}, direction_{};  // unit vector from start to end
  double length_ = 0.0, half_width_ = 0.0, bin_volume_ = 0.0;
  std::int64_t bins_;
  FieldSelection fields_;
  Sink sink_;
  std::optional<FieldAccumulator<D>> sums_;
  std::int64_t window_ = -1;
  std::optional<ProfileWindow> last_;
};

}  // namespace macromd
