#pragma once
// One window of a field output as a plain table: what io/field_csv_reader.hpp reads back from a
// field CSV file (docs/fields.md) and what analysis/field_compare.hpp and
// analysis/field_statistics.hpp work on. A value type shared by io and analysis, so neither
// includes the other.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace macromd {

// One window of a field output as read back from its CSV file (the averager has its own types for
// what it accumulates; this one is only the file's content).
struct FieldData {
  int dimension = 2;
  std::int64_t step = 0;
  double time = 0.0;
  std::int64_t samples = 0;
  std::vector<double> lo, hi;  // the box
  std::vector<int> cells;      // per axis
  std::vector<double> cell_size;
  double min_samples = 0.0;
  // Every metadata line as written (key -> value text), including the ones above.
  std::map<std::string, std::string> meta;
  std::vector<std::string> columns;         // header names, in file order
  std::vector<std::vector<double>> values;  // per column, per cell (x fastest)
  std::string source;                       // file it was read from (for messages)

  [[nodiscard]] std::size_t cell_count() const;
  // Index of column `name`, or -1.
  [[nodiscard]] int column_index(const std::string& name) const;
  [[nodiscard]] const std::vector<double>& column(const std::string& name) const;
  // Whether cell k is valid (the `valid` column; every cell when there is none).
  [[nodiscard]] bool valid(std::size_t k) const;
  // The field columns: every column but the cell centre, `samples` and `valid`.
  [[nodiscard]] std::vector<std::string> field_names() const;
};

}  // namespace macromd
