#pragma once
// Builds what the engine runs from a scenario: the box, the pair table, one group per body
// (with its motion rule) and the particles of every body (filled shapes or imported files),
// with the bonds of bodies that have them, then the force terms (pairs, bonds, gravity, drag)
// and engine settings. Every check that needs particles is made here
// and reported at the scenario position of the key at fault: a body outside the box, bodies
// that overlap, a body with no particles, a cutoff too long for the box, a timestep that would
// move a particle too far in the first step.
// Also analytic walls (into the system, with their force term) and explosions (into the model).
#include <cstdint>
#include <string>
#include <vector>

#include "macromd/core/system.hpp"
#include "macromd/engine/simulation.hpp"
#include "macromd/force/force_term.hpp"
#include "macromd/integrate/explosion.hpp"
#include "macromd/scenario/scenario.hpp"

namespace macromd {

struct BodyReport {
  std::string name;
  std::string role;
  std::size_t particles = 0;
  std::size_t bonds = 0;  // springs between its particles (body.bonds)
};

template <int D>
struct Model {
  System<D> system;
  ForceField<D> forces;
  EngineSettings settings;
  std::vector<BodyReport> bodies;
  std::vector<Explosion<D>> explosions;  // for the Explosions step operation
};

template <int D>
[[nodiscard]] Model<D> build_model(const Scenario& scenario);

// The pair table of a scenario's species and [[pair]] overrides, as build_model makes it.
[[nodiscard]] PairTable make_pair_table(const Scenario& scenario);

// Simulation::prepare(), with particles that start too close reported at their body in the
// scenario file.
template <int D>
void prepare_from_scenario(Simulation<D>& sim, const Scenario& scenario);

// Per group of `system`, whether the stage's thermostat acts on it (VelocityRescale);
// empty when it acts on every free group.
template <int D>
[[nodiscard]] std::vector<char> thermostat_groups(const System<D>& system,
                                                  const StageSection& stage);

}  // namespace macromd
