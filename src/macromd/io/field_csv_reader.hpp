#pragma once
// The field CSV file of one averaging window (docs/fields.md, written by the field averager):
//
//   # macromd field 1
//   # dimension = 2
//   # step = 1000
//   # time = 5
//   # samples = 10
//   # lo = 0 0
//   # hi = 50 40
//   # cells = 25 20
//   # cell_size = 2 2
//   # min_samples = 5
//   x,y,samples,valid,number_density,...
//   1,1,37,1,0.81,...
//
// One row per cell, x index fastest, then y, then z; `valid` 0 marks a cell with too few samples,
// whose field values are `nan`. Columns are looked up by name, never by position. This module
// reads and writes that file; it knows nothing of how the values were averaged.
//
// A run's field output `<name>` puts its windows in `<run>/fields/<name>/window_<step>.csv`.
#include <cstdint>
#include <string>
#include <vector>

#include "macromd/observe/field_data.hpp"

namespace macromd {

// Reads a field CSV file; throws InputError at `path:line` on anything that does not follow the
// layout above (missing metadata, a row of the wrong length, a number that is not one, a cell
// count that does not match `cells`).
[[nodiscard]] FieldData read_field_csv(const std::string& path);

// The file text of `grid` (metadata from its members, then `meta` keys not among them), numbers
// in their shortest round-trip form.
[[nodiscard]] std::string format_field_data_csv(const FieldData& grid);

// One window of a field output, found by file name.
struct FieldWindowFile {
  std::int64_t step = 0;
  std::string path;
};

// The windows of field output `name` of a run directory, by increasing step. Throws InputError
// when the run has no such field output (naming the ones it has).
[[nodiscard]] std::vector<FieldWindowFile> list_field_windows(const std::string& run_dir,
                                                              const std::string& name);

// `window_<step, 9 digits>.csv`.
[[nodiscard]] std::string field_window_file_name(std::int64_t step);

}  // namespace macromd
