#include "macromd/app/wall_position.hpp"

#include <algorithm>
#include <cmath>

namespace macromd {

double wall_position_after(const Scenario& scenario, const WallSection& wall, std::int64_t step) {
  const double dt = scenario.simulation.timestep;
  const auto first_step_at = [dt](double t) {  // the first k with k dt >= t
    return static_cast<std::int64_t>(std::ceil(t / dt - 1e-9));
  };
  double position = wall.position;
  std::int64_t stage_start = 0;
  for (const StageSection& stage : scenario.stages) {
    if (stage_start >= step) break;
    const std::int64_t stage_end = std::min(stage_start + stage.steps, step);
    if (stage.tools_move) {
      const std::int64_t from = std::max(stage_start, first_step_at(wall.start));
      const std::int64_t to =
          wall.stop ? std::min(stage_end, first_step_at(*wall.stop)) : stage_end;
      if (to > from) position += wall.velocity * dt * static_cast<double>(to - from);
    }
    stage_start += stage.steps;
  }
  return position;
}

}  // namespace macromd
