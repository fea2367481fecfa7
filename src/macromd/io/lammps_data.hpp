#pragma once
// LAMMPS data files (the `read_data` / `write_data` format), atomic style only: an orthogonal box,
// per-type masses, atom positions with optional image flags, and optional velocities. Lets a
// configuration move between macromd and LAMMPS without loss of precision.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace macromd {

struct LammpsAtom {
  std::int64_t id;
  int type;  // 1-based, as in LAMMPS
  std::array<double, 3> x;
  std::array<int, 3> image{};  // periodic images crossed; 0 0 0 when the file gives none
  int line = 0;                // where the reader found it (1-based); 0 for atoms not read
};

struct LammpsData {
  std::string title;                 // first line of the file
  std::array<double, 3> lo{}, hi{};  // xlo xhi, ylo yhi, zlo zhi
  int n_types = 0;
  std::vector<double> masses;   // size n_types, index type-1; 0 where the Masses section gives none
  std::vector<int> mass_lines;  // read only: line of each type's mass (0 where none is given)
  std::vector<LammpsAtom> atoms;                  // in file order
  std::vector<std::array<double, 3>> velocities;  // empty, or one per atom in the order of `atoms`
};

// Reads an atomic-style data file. Box bounds that the header omits take LAMMPS's default
// [-0.5, 0.5]. Positions are kept as written (not wrapped into the box). "Pair Coeffs" and
// "PairIJ Coeffs" sections are skipped. Unlike LAMMPS, a Masses section may list fewer types than
// the header (the others get mass 0), so that files from write_lammps_data read back. Throws
// InputError at the offending file:line for anything LAMMPS would refuse, and for what this reader
// does not support (triclinic boxes, bonds, other atom styles).
[[nodiscard]] LammpsData read_lammps_data(const std::string& path);

// Writes `data` so that read_lammps_data (and LAMMPS's read_data) give back every bit: numbers in
// "{:.17g}", "Atoms # atomic" with image flags, Masses for each type with mass > 0, and Velocities
// when present. LAMMPS needs a mass for every type, so give all of them to read the file there. The
// file is written to `path + ".tmp"` and renamed, so a reader never sees half a file. Throws
// RunError if the file cannot be written, std::invalid_argument if `data` is inconsistent
// (velocities not one per atom).
void write_lammps_data(const std::string& path, const LammpsData& data);

}  // namespace macromd
