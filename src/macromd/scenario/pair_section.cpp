#include "macromd/scenario/pair_section.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "macromd/core/species.hpp"
#include "macromd/force/potentials.hpp"
#include "macromd/scenario/suggest.hpp"

namespace macromd {
namespace {

std::vector<std::string> parameter_names(std::string_view potential) {
  std::vector<std::string> names;
  for (const ParameterSpec& spec : potential_parameters(potential)) names.emplace_back(spec.name);
  return names;
}

// The pair's mixed epsilon and sigma (core/species.hpp's rules), which the potential's
// defaults refer to.
PairParams mixed_pair(const std::string& a, const std::string& b, const Scenario& scenario) {
  std::vector<Species> species;
  for (const SpeciesSection& s : scenario.species)
    species.push_back(Species{s.name, s.mass, s.epsilon, s.sigma});
  const PairTable table(species, scenario.simulation.cutoff);
  return table(table.find(a), table.find(b));
}

}  // namespace

const std::vector<std::string>& pair_common_keys() {
  static const std::vector<std::string> keys = {"species", "potential", "allow_short_cutoff"};
  return keys;
}

PairSection read_pair_section(const TableReader& r, const std::string& a, const std::string& b,
                              const Scenario& scenario) {
  static const std::vector<std::string> potentials = potential_names();
  PairSection p;
  p.potential = r.choice("potential", potentials, "potential").value_or(p.potential);
  const std::vector<std::string> own = parameter_names(p.potential);
  std::vector<std::string> allowed = pair_common_keys();
  allowed.insert(allowed.end(), own.begin(), own.end());

  // A parameter of another potential is a mistake worth naming as such.
  for (const std::string& key : r.keys()) {
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    for (const std::string& other : potentials) {
      const std::vector<std::string> theirs = parameter_names(other);
      if (std::find(theirs.begin(), theirs.end(), key) == theirs.end()) continue;
      r.fail_key(key, fmt::format("'{}' is not a parameter of potential '{}'", key, p.potential),
                 own.empty() ? fmt::format("potential '{}' takes no parameters", p.potential)
                             : fmt::format("potential '{}' takes {}", p.potential, join(own)));
    }
  }
  r.allow_only(allowed);

  for (const ParameterSpec& spec : potential_parameters(p.potential)) {
    if (spec.fallback == ParameterDefault::kRequired)
      r.require(std::string(spec.name), fmt::format("potential '{}' needs {} ({}: {})", p.potential,
                                                    join(own), spec.name, spec.meaning));
    if (const auto value = r.number(spec.name)) p.parameters.emplace_back(spec.name, *value);
  }
  p.allow_short_cutoff = r.boolean("allow_short_cutoff").value_or(false);

  // Resolve now, so that a value the potential refuses stops the parse at its key.
  try {
    (void)resolve_pair(p.potential, p.parameters, mixed_pair(a, b, scenario),
                       scenario.simulation.cutoff, p.allow_short_cutoff);
  } catch (const ParameterError& e) {
    if (e.key.empty()) r.fail_table(e.what(), e.hint);
    r.fail(e.key, e.what(), e.hint);
  }
  return p;
}

}  // namespace macromd
