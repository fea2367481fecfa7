#pragma once
// Groups of particles and the rule that moves each of them:
//   free      - Newton's equations (leap-frog);
//   fixed     - never moves (a holder, a base); its velocity is zero;
//   kinematic - moves with a prescribed velocity whatever the forces (a tool), between an
//               optional start and stop time; at rest outside that window, or in a stage
//               that holds tools still.
#include <limits>
#include <string>

#include "macromd/core/vec.hpp"

namespace macromd {

enum class Motion { kFree, kFixed, kKinematic };

template <int D>
struct Group {
  std::string name = "all";
  Motion motion = Motion::kFree;
  Vec<D> velocity{};  // kinematic only
  double start_time = 0.0;
  double stop_time = std::numeric_limits<double>::infinity();
  bool moving = true;  // a stage may hold tools still

  // Velocity a kinematic group has at simulated time t.
  [[nodiscard]] Vec<D> velocity_at(double t) const {
    return (moving && t >= start_time && t < stop_time) ? velocity : Vec<D>{};
  }
};

}  // namespace macromd
