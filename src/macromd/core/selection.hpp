#pragma once
// Which particles an external field (gravity, drag) acts on: those whose species and whose
// group are both selected. An empty species list selects every species; an empty group list
// selects every *free* group. Fixed and kinematic groups ignore forces, so by default a field
// leaves them alone: a holder's or a tool's energy in the field would only add a constant or
// the tool's work to the total energy. Naming such a group explicitly applies the field to it
// too (its particles then carry the field's force, e.g. a holder's load).
#include <cstddef>
#include <vector>

#include "macromd/core/system.hpp"

namespace macromd {

struct Selection {
  std::vector<int> species;  // species indices; empty: every species
  std::vector<int> groups;   // group (body) indices; empty: every free group
};

// A value per (species, group) pair: `value(species)` where the selection holds, 0 elsewhere.
// Passes over the particles read it as table[species * n_groups + group], a few cache lines.
struct SelectionTable {
  std::vector<double> values;
  int n_groups = 0;
};

template <int D, class Value>
[[nodiscard]] SelectionTable selection_table(const Selection& selection, const System<D>& system,
                                             Value value) {
  const auto n_species = static_cast<std::size_t>(system.pairs.size());
  const std::size_t n_groups = system.groups.size();
  std::vector<char> species(n_species, selection.species.empty());
  for (const int s : selection.species) species.at(static_cast<std::size_t>(s)) = 1;
  std::vector<char> groups(n_groups, 0);
  for (std::size_t g = 0; g < n_groups; ++g)
    groups[g] = selection.groups.empty() && system.groups[g].motion == Motion::kFree;
  for (const int g : selection.groups) groups.at(static_cast<std::size_t>(g)) = 1;
  SelectionTable table{std::vector<double>(n_species * n_groups, 0.0), static_cast<int>(n_groups)};
  for (std::size_t s = 0; s < n_species; ++s)
    for (std::size_t g = 0; g < n_groups; ++g)
      if (species[s] && groups[g]) table.values[s * n_groups + g] = value(static_cast<int>(s));
  return table;
}

}  // namespace macromd
