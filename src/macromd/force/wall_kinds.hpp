#pragma once
// The kinds of analytic wall a scenario can choose (`[[wall]] kind = "..."`), in one table:
// each kind's name, formula, parameters, LAMMPS counterpart and law (core/wall.hpp). Everything
// else that needs to know the kinds asks this table: the schema's choices and the parser's
// checks, the model builder, `macromd from-lammps`, and the tests that run over every kind
// (closed forms and finite differences, energy conservation, agreement with LAMMPS).
//
// Adding a kind: its law and one entry in kWallKinds (wall_kinds.cpp), its row in the table of
// docs/scenario.md (a test holds the two together) and its closed-form value in the tests.
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "macromd/core/wall.hpp"

namespace macromd {

struct WallKindSpec {
  std::string_view name;
  // E(r) as docs/scenario.md writes it, for `check` and the docs test.
  std::string_view energy;
  // The LAMMPS fix style of the same wall, with arguments FACE COORD EPSILON SIGMA CUTOFF
  // (`fix ID GROUP wall/lj93 zlo 0.0 1.0 1.0 2.5`); empty when LAMMPS has none.
  std::string_view lammps_fix;
  WallLaw law = nullptr;  // null: reflecting, the one kind without a force
  // Soft kinds take `epsilon` and `cutoff`; `sigma` only where the law reads it.
  bool has_sigma = false;
  // The law diverges at the plane, so free particles must start away from it.
  bool singular = false;

  [[nodiscard]] bool reflects() const { return law == nullptr; }
  [[nodiscard]] bool takes(std::string_view parameter) const;
};

[[nodiscard]] std::span<const WallKindSpec> wall_kinds();
// Null for an unknown name (the parser has refused it by then).
[[nodiscard]] const WallKindSpec* find_wall_kind(std::string_view name);
[[nodiscard]] std::vector<std::string> wall_kind_names();
// The kinds whose LAMMPS counterpart is `fix_style` ("wall/lj93"), or null.
[[nodiscard]] const WallKindSpec* wall_kind_of_lammps_fix(std::string_view fix_style);

}  // namespace macromd
