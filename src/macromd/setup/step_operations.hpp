#pragma once
// The step operations of a scenario (integrate/step_operation.hpp), made by the registry in
// step_operations.cpp: each entry reads what it needs of the scenario (all its stages at once)
// and returns its operation, or none when the scenario does not use it. The engine calls them
// at their hooks in the registry's order and tells them when a stage begins; nothing else
// names them.
#include <memory>
#include <vector>

#include "macromd/engine/simulation.hpp"
#include "macromd/integrate/step_operation.hpp"
#include "macromd/scenario/scenario.hpp"
#include "macromd/setup/build_model.hpp"

namespace macromd {

// Every operation the scenario uses, in hook order. Takes what it hands on from the model (its
// explosions); throws InputError at the scenario key at fault.
template <int D>
[[nodiscard]] std::vector<std::unique_ptr<StepOperation<D>>> make_step_operations(
    const Scenario& scenario, Model<D>& model);

// The engine of a built model with the scenario's step operations (not yet prepared).
template <int D>
[[nodiscard]] Simulation<D> make_simulation(Model<D> model, const Scenario& scenario);

}  // namespace macromd
