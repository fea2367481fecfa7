#pragma once
// What every subcommand does first: read the scenario with its --set overrides, pick the
// engine's dimension, and apply the thread count.
#include <omp.h>

#include <iostream>
#include <utility>

#include "macromd/app/commands.hpp"
#include "macromd/scenario/parse.hpp"

namespace macromd {

[[nodiscard]] inline Scenario load_with_overrides(const CommonOptions& options) {
  std::vector<Override> overrides;
  for (const std::string& s : options.sets) overrides.push_back(parse_override(s));
  if (options.threads > 0) omp_set_num_threads(options.threads);
  Scenario scenario = load_scenario(options.scenario, overrides);
  for (const std::string& warning : scenario.warnings) std::cerr << warning << '\n';
  return scenario;
}

// Calls f.template operator()<D>() with D = scenario.simulation.dimension.
template <typename F>
decltype(auto) with_dimension(const Scenario& scenario, F&& f) {
  if (scenario.simulation.dimension == 3) return std::forward<F>(f).template operator()<3>();
  return std::forward<F>(f).template operator()<2>();
}

}  // namespace macromd
