#pragma once
// Extended XYZ (extxyz) trajectories, the text format of ASE and OVITO: per frame, a line with the
// atom count, a comment line of key=value pairs, then one line per atom with the columns that the
// `Properties` key declares:
//
//   50
//   Lattice="10 0 0 0 10 0 0 0 1" Properties=species:S:1:pos:R:3:velo:R:3:id:I:1 pbc="T T F"
//   Cu 0.5 1.25 0 0.01 -0.02 0 1
//   ...
//
// Conventions, checked against ASE 3.22.1 (Debian python3-ase, ase/io/extxyz.py) by
// tests/io/extxyz_test.cpp:
// - `Lattice` lists the cell vectors a, b, c one after the other; ASE's Atoms.cell has them as
//   rows, so `lattice` here equals ASE's cell row-major. Without `Lattice` the cell is zero.
// - `pbc` is three logicals ("T T F"). Absent, it defaults (as in ASE) to "T T T" when there is a
//   Lattice and to "F F F" when there is not. The writer always writes it.
// - `Properties` absent means "species:S:1:pos:R:3" (ASE's default). ASE maps `species` to the
//   chemical symbols, `pos` to the positions, `Z` to the atomic numbers, `charge` to the charges;
//   every other column (`velo`, `id`, `type_name`, ...) becomes an entry of Atoms.arrays under its
//   own name.
// - Species labels: ASE accepts only chemical symbols in `species` (compared after capitalising,
//   so "cu" reads as "Cu"; "X" is its dummy element, atomic number 0). Any other label, such as
//   "metal", makes ase.io.read fail with KeyError('Metal'). OVITO takes any label as a particle
//   type name. This module writes `species` exactly as given; a caller whose labels are not
//   elements and who wants ASE to read the file writes an element or "X" in `species` (see
//   is_chemical_symbol) and the label in a separate `type_name:S:1` column, which ASE keeps in
//   Atoms.arrays["type_name"].
// - Velocities: ASE does not read `velo` as velocities. It lands in Atoms.arrays["velo"], and
//   Atoms.get_velocities() returns zeros (ASE stores velocities as `momenta`, which is what its own
//   writer writes).
// - Integers: ASE reads `I` columns as 32-bit numpy integers; ids beyond 2^31 - 1 wrap around there
//   without a warning (2147483648 reads as -2147483648); here they are 64 bits.
// - Logicals are written as T / F; read as T, F, True, False, true, false, TRUE or FALSE. (ASE
//   3.22.1 knows only T, F, True and False in columns and silently reads anything else, "true"
//   included, as False.)
// - Reals are written as the shortest text that reads back to the same double, so a write followed
//   by a read gives every bit back. "nan" and "inf" are read and written as such.
// - Comment-line values may be quoted with "...", '...', {...} or [...] (as ASE accepts); inside
//   them a backslash escapes the next character. A key without '=' has the value "T" (ASE).
//   The writer quotes a value when it contains a space, a quote, a bracket, '=' or a backslash,
//   or is empty, and escapes '"' and '\' inside the quotes.
// - String (S) columns cannot hold whitespace: atom lines are split at whitespace (ASE and OVITO
//   do the same, without quoting).
#include <array>
#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace macromd {

// One property column of the atom lines, e.g. `pos:R:3`.
struct XyzColumn {
  std::string name;                   // e.g. "species", "pos", "velo", "id"
  char type;                          // 'S' string, 'R' real, 'I' integer, 'L' logical
  int width;                          // components per atom (1 or 3, any >= 1)
  std::vector<double> real;           // size n*width for 'R' (row-major per atom)
  std::vector<std::int64_t> integer;  // 'I' and 'L' (0/1)
  std::vector<std::string> text;      // 'S'
};

struct XyzFrame {
  std::size_t n = 0;
  std::array<double, 9> lattice{};  // three cell vectors a, b, c (row-major); zero if absent
  bool has_lattice = false;
  std::array<bool, 3> pbc{};
  // Other key=value pairs of the comment line (Time, Step, ...), raw text without the quotes.
  std::map<std::string, std::string> info;
  std::vector<XyzColumn> columns;  // in the order of `Properties`
  // The column called `name`, or nullptr.
  [[nodiscard]] const XyzColumn* find(const std::string& name) const;
};

// Appends one frame to an open stream and flushes it, so that a reader sees whole frames and a
// full disk shows up here. Columns are written in the order of `frame.columns`, `info` in key
// order. Throws RunError if the stream refuses the write, std::invalid_argument if the frame is
// inconsistent: no columns, a column's values not n*width, a type letter other than S R I L, a
// width < 1, an empty or whitespace-containing string value, a column or info key that is empty,
// repeated, holds whitespace, ':' '=' or quotes, an info key Lattice, Properties or pbc (those come
// from the other fields), or a value with a line break.
void write_extxyz_frame(std::FILE* out, const XyzFrame& frame);

// Writes one frame to `path` atomically: to `path + ".tmp"`, then renamed. Throws as
// write_extxyz_frame, and RunError if the file cannot be created or renamed.
void write_extxyz(const std::string& path, const XyzFrame& frame);

// Reads every frame of a file (none if it is empty). Blank lines at the end of the file are
// ignored. Throws InputError at file:line (and column where it helps) for malformed content: a
// count line that is not a non-negative integer, a malformed or repeated key, an unterminated
// quote, a Lattice that is not nine numbers, a pbc that is not one or three logicals, a malformed
// Properties (not name:type:count triplets, an unknown type letter, a count < 1, a repeated name),
// an atom line with the wrong number of columns or a value that does not parse as its type, a file
// that ends inside a frame, and a blank line followed by more content.
[[nodiscard]] std::vector<XyzFrame> read_extxyz(const std::string& path);

// The same from text already in memory (e.g. one frame cut out of a file that is still growing,
// as the viewer reads it); `source_name` is used in error positions, lines counted from the
// text's first line.
[[nodiscard]] std::vector<XyzFrame> read_extxyz_text(std::string text,
                                                     const std::string& source_name);

// Whether ASE accepts `label` in a `species` column: one of ase.data.chemical_symbols ("X" and
// the elements H to Og) after capitalising the first letter and lowering the others, as ASE does.
[[nodiscard]] bool is_chemical_symbol(std::string_view label);

}  // namespace macromd
