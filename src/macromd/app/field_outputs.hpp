#pragma once
// The observers of a scenario's field, profile and probe outputs (docs/fields.md), their
// options checked (app/field_settings.hpp), writing into the run directory.
#include <memory>
#include <string>
#include <vector>

#include "macromd/observe/observer.hpp"
#include "macromd/scenario/scenario.hpp"

namespace macromd {

// Checks every field, profile and probe output of the scenario (InputError at the key), and
// that no two of a kind share a name (they would write the same files).
void validate_field_outputs(const Scenario& scenario);

template <int D>
[[nodiscard]] std::vector<std::unique_ptr<Observer<D>>> make_field_outputs(
    const Scenario& scenario, const std::string& run_dir);

}  // namespace macromd
