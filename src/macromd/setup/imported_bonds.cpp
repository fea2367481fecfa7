#include "macromd/setup/imported_bonds.hpp"

#include <fmt/format.h>

#include "macromd/core/error.hpp"

namespace macromd {

std::vector<Bond> imported_bonds(const Scenario& scenario, const LammpsData& data,
                                 const std::unordered_map<std::int64_t, ImportedAtom>& atoms,
                                 std::vector<std::size_t>& counts) {
  std::vector<Bond> out;
  out.reserve(data.bonds.size());
  for (const LammpsBond& lb : data.bonds) {
    const auto a = atoms.find(lb.a), b = atoms.find(lb.b);
    if (a == atoms.end() && b == atoms.end()) continue;
    const auto& present = a != atoms.end() ? a : b;
    const BodySection& body = scenario.bodies[static_cast<std::size_t>(present->second.body)];
    const ImportSpec& import = *body.import;
    if (a == atoms.end() || b == atoms.end()) {
      const std::int64_t missing = a == atoms.end() ? lb.a : lb.b;
      throw InputError(
          fmt::format("{}:{}: bond {} joins atom {}, which body '{}' takes, to atom {}, which no "
                      "body imports",
                      import.file, lb.line, lb.id, present->first, body.name, missing),
          import.origin.of(import.ids.empty() && import.types.empty()
                               ? "file"
                               : (import.ids.empty() ? "types" : "ids")),
          "select both atoms of every bond (import.ids, import.types), in this body or another");
    }
    const BondTypeSpec* spec = nullptr;
    if (const auto it = import.bond_types.find(lb.type); it != import.bond_types.end())
      spec = &it->second;
    const LammpsBondCoeff* coeff = data.bond_coeffs.empty()
                                       ? nullptr
                                       : &data.bond_coeffs[static_cast<std::size_t>(lb.type - 1)];
    if (coeff && coeff->line == 0) coeff = nullptr;
    Bond bond;
    bond.a = a->second.particle_id;
    bond.b = b->second.particle_id;
    const auto missing = [&](const char* what) {
      return InputError(
          fmt::format("{}:{}: bond {} is of bond type {}, which has no {} (neither "
                      "import.bond_types nor a Bond Coeffs section of the file gives it)",
                      import.file, lb.line, lb.id, lb.type, what),
          import.origin.of(import.bond_types.empty() ? "file" : "bond_types"),
          fmt::format("add bond_types = {{ \"{}\" = {{ stiffness = K, rest_length = R }} }} to "
                      "the import (k is the spring constant of E = 1/2 k (r - r0)^2, twice "
                      "LAMMPS's K)",
                      lb.type));
    };
    if (spec && spec->stiffness) {
      bond.stiffness = *spec->stiffness;
    } else if (coeff) {
      bond.stiffness = 2.0 * coeff->k_lammps;  // LAMMPS E = K (r - r0)^2
    } else {
      throw missing("stiffness");
    }
    if (spec && spec->rest_length) {
      bond.rest_length = *spec->rest_length;
    } else if (coeff) {
      bond.rest_length = coeff->r0;
    } else {
      throw missing("rest_length");
    }
    if (spec) {
      bond.damping = spec->damping;
      if (spec->break_strain) bond.break_strain = *spec->break_strain;
      bond.exclude_lj = spec->exclude_lj;
    }
    ++counts[static_cast<std::size_t>(a->second.body)];
    out.push_back(bond);
  }
  return out;
}

}  // namespace macromd
