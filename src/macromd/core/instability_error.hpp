#pragma once
// A run whose state can no longer be trusted (a coordinate not finite, a particle that moved
// further in one step than the neighbour list allows, a bond across the box): `macromd run`
// ends it as "unstable" with exit status 3 and writes the last good state it kept
// (engine/last_good_state.hpp).
#include "macromd/core/error.hpp"

namespace macromd {

class InstabilityError : public RunError {
 public:
  using RunError::RunError;
};

}  // namespace macromd
