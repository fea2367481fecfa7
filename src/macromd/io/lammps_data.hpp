#pragma once
// LAMMPS data files (the `read_data` / `write_data` format): an orthogonal box, per-type masses,
// atom positions with optional image flags, optional velocities, and harmonic bonds. Atom styles
// atomic, bond, molecular and full (their molecule-id and charge columns are kept, not used).
// Lets a configuration move between macromd and LAMMPS without loss of precision.
//
// Bond Coeffs are LAMMPS's bond_style harmonic, E = K (r - r0)^2: K is half macromd's spring
// constant k (core/bond.hpp, E = 1/2 k (r - r0)^2), so k = 2 K.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace macromd {

struct LammpsAtom {
  std::int64_t id;
  int type;  // 1-based, as in LAMMPS
  std::array<double, 3> x;
  std::array<int, 3> image{};  // periodic images crossed; 0 0 0 when the file gives none
  int line = 0;                // where the reader found it (1-based); 0 for atoms not read
  std::int64_t molecule = 0;   // styles bond, molecular, full; 0 otherwise
  double charge = 0.0;         // style full; 0 otherwise
};

struct LammpsBond {
  std::int64_t id;
  int type;           // 1-based bond type
  std::int64_t a, b;  // atom ids
  int line = 0;       // where the reader found it; 0 for bonds not read
};

// One bond type's `Bond Coeffs` line (bond_style harmonic): E = K (r - r0)^2.
struct LammpsBondCoeff {
  double k_lammps;  // K, energy / distance^2 (half macromd's k)
  double r0;
  int line = 0;
};

struct LammpsData {
  std::string title;                 // first line of the file
  std::array<double, 3> lo{}, hi{};  // xlo xhi, ylo yhi, zlo zhi
  int n_types = 0;
  std::vector<double> masses;   // size n_types, index type-1; 0 where the Masses section gives none
  std::vector<int> mass_lines;  // read only: line of each type's mass (0 where none is given)
  std::vector<LammpsAtom> atoms;                  // in file order
  std::vector<std::array<double, 3>> velocities;  // empty, or one per atom in the order of `atoms`
  // "atomic", "bond", "molecular" or "full": the Atoms section's columns (its "# style" comment,
  // else inferred from the number of columns: 5, 6 or 7 before the image flags).
  std::string atom_style = "atomic";
  int n_bond_types = 0;
  std::vector<LammpsBond> bonds;  // in file order
  // Size n_bond_types when the file has a Bond Coeffs section (index type-1), else empty.
  std::vector<LammpsBondCoeff> bond_coeffs;
};

// Reads a data file. Box bounds that the header omits take LAMMPS's default [-0.5, 0.5].
// Positions are kept as written (not wrapped into the box). "Pair Coeffs" and "PairIJ Coeffs"
// sections are skipped; "extra ... per atom" header lines (allocation hints) are ignored. Unlike
// LAMMPS, a Masses section may list fewer types than the header (the others get mass 0), so that
// files from write_lammps_data read back. Throws InputError at the offending file:line for
// anything LAMMPS would refuse (counts that disagree with their sections, a bond to an atom the
// file does not have), and for what this reader does not support (triclinic boxes, angles and
// higher topology, other atom styles, bond styles other than harmonic).
[[nodiscard]] LammpsData read_lammps_data(const std::string& path);

// Writes `data` so that read_lammps_data (and LAMMPS's read_data) give back every bit: numbers in
// "{:.17g}", "Atoms # <atom_style>" with image flags, Masses for each type with mass > 0,
// Velocities when present, and Bond Coeffs and Bonds when there are bond types and bonds. LAMMPS
// needs a mass for every type, so give all of them to read the file there. The file is written to
// `path + ".tmp"` and renamed, so a reader never sees half a file. Throws RunError if the file
// cannot be written, std::invalid_argument if `data` is inconsistent (velocities not one per atom,
// a bond type outside 1..n_bond_types, bonds in atomic style).
void write_lammps_data(const std::string& path, const LammpsData& data);

}  // namespace macromd
