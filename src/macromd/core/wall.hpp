#pragma once
// An analytic wall: a plane normal to one axis, at a position that may move with a prescribed
// velocity along its normal (a piston), and its books. It is part of the state (System::walls)
// because it moves: the force term (force/wall_force.hpp) reads its position and writes the
// force the material exerts on it; the motion rule (integrate/wall_motion.hpp) moves it,
// reflects particles off reflecting walls and adds up the work it does. What kind of wall it is
// (its law) comes from the registry of kinds, force/wall_kinds.hpp.
//
// Side. `kLo`: the wall bounds the material from below along its axis (a floor): it acts on
// particles at x > position and pushes them towards +axis. `kHi`: from above (a ceiling), on
// particles at x < position. `kBoth`: on particles on either side, each pushed away from the
// plane (a membrane that nothing crosses).
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace macromd {

enum class WallSide { kLo, kHi, kBoth };

// What a soft wall does to a particle at distance r > 0 on its side: the force along the
// normal, positive away from the plane (epsilon / sigma), and the unshifted energy (epsilon).
struct WallTerm {
  double force;
  double energy;
};
// A soft wall's law, of the wall's own coefficients; the kinds are force/wall_kinds.hpp.
using WallLaw = WallTerm (*)(double epsilon, double sigma, double cutoff, double r);

struct Wall {
  std::string name;
  int axis = 0;
  double position = 0.0;  // current position of the plane, sigma
  WallSide side = WallSide::kBoth;
  WallLaw law = nullptr;  // null: a reflecting wall, a motion rule (integrate/wall_motion.hpp)
  double epsilon = 1.0, sigma = 1.0, cutoff = 2.5;  // soft kinds only
  // Prescribed velocity along +axis between start and stop (simulated time); at rest outside
  // that window, or in a stage that holds tools still (moving = false).
  double velocity = 0.0;
  double start_time = 0.0;
  double stop_time = std::numeric_limits<double>::infinity();
  bool moving = true;
  std::vector<char> species;  // acts on species s when species[s] (empty: every species)

  // Books, in reduced units. `force` is the component along +axis of the force the material
  // exerts on the wall at the current step; `work` is what the wall has done on the material
  // since the start (moving walls only).
  double force = 0.0;
  double work = 0.0;
  // Of the step being taken: the wall's velocity, its force before the step, and (reflecting
  // walls) the momentum along +axis the reflections gave the particles.
  double step_velocity = 0.0;
  double force_before = 0.0;
  double impulse = 0.0;

  [[nodiscard]] double velocity_at(double t) const {
    return (moving && t >= start_time && t < stop_time) ? velocity : 0.0;
  }
  [[nodiscard]] bool reflects() const { return law == nullptr; }
  [[nodiscard]] bool acts_on(int s) const {
    return species.empty() || (s < static_cast<int>(species.size()) && species[s]);
  }
};

}  // namespace macromd
