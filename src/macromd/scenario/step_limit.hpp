#pragma once
#include <cstdint>

namespace macromd {

// The longest run a scenario may ask for, over all its stages: step numbers stay far from the
// 64-bit limit (2^63 ~ 9.2e18) whatever a stage adds, and 1e15 steps is decades of any run.
inline constexpr std::int64_t kMaxTotalSteps = 1'000'000'000'000'000;

}  // namespace macromd
