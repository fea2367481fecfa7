#pragma once
// Where an analytic [[wall]] stands after `step` steps, from the scenario alone (for drawing it
// over a frame: `macromd render`, `macromd view`). A wall moves by velocity x timestep in each
// step that starts inside its [start, stop) of a stage that moves tools
// (integrate/wall_motion.cpp), counted here stage by stage:
//   X(step) = position + velocity dt #{k < step : k in a tools_move stage, start <= k dt < stop}
#include <cstdint>

#include "macromd/scenario/scenario.hpp"

namespace macromd {

[[nodiscard]] double wall_position_after(const Scenario& scenario, const WallSection& wall,
                                         std::int64_t step);

}  // namespace macromd
