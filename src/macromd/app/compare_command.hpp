#pragma once
// `macromd compare` and the pieces `macromd sweep` reuses: pick a window of a run's field output
// and print or write the table of differences (analysis/field_compare.hpp).
#include <optional>
#include <string>
#include <vector>

#include "macromd/analysis/field_compare.hpp"
#include "macromd/io/field_csv_reader.hpp"

namespace macromd {

struct CompareOptions {
  std::string run_a, run_b;
  std::vector<std::string> fields;  // empty: every field the two runs share
  std::optional<double> time;       // window nearest this time in each run; default the last
  std::string name = "fields";      // the field output ([[output.field]] name)
  std::string csv;                  // also write the table here
};

// The window of run `run_dir`'s field output `name` nearest `time` (the last when unset; the
// earlier on a tie).
[[nodiscard]] FieldData pick_field_window(const std::string& run_dir, const std::string& name,
                                          std::optional<double> time);

// `field,cells,l1,l2,linf` rows, numbers in shortest round-trip form.
[[nodiscard]] std::string difference_csv(const std::vector<FieldDifference>& rows);

int compare_command(const CompareOptions& options);

}  // namespace macromd
