#pragma once
// Reading back the LAMMPS text dumps macromd writes (io/lammps_dump.hpp): frames of
//   ITEM: TIMESTEP / NUMBER OF ATOMS / BOX BOUNDS <codes> (three lo hi lines) / ATOMS <columns>
// followed by one line of numbers per atom. Only the orthogonal-box `dump custom` layout;
// every value is read as a number (macromd writes no string columns).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace macromd {

struct DumpFrame {
  std::int64_t step = 0;
  std::size_t n = 0;
  std::array<std::array<double, 2>, 3> bounds{};  // lo, hi per axis
  std::vector<std::string> columns;               // the names after ITEM: ATOMS
  std::vector<double> values;                     // n x columns.size(), atom-major
  // Index of the column called `name`, or -1.
  [[nodiscard]] int column(const std::string& name) const;
  [[nodiscard]] double at(std::size_t atom, int column) const {
    return values[atom * columns.size() + static_cast<std::size_t>(column)];
  }
};

// Every frame of the file. Throws InputError at file:line for a missing or unexpected ITEM
// line, a count or number that does not parse, an atom line with the wrong number of values,
// a repeated column name, or a file that ends inside a frame.
[[nodiscard]] std::vector<DumpFrame> read_lammps_dump(const std::string& path);

}  // namespace macromd
