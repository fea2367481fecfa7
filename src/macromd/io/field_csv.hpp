#pragma once
// The CSV file of one field window (docs/fields.md, the contract `macromd compare` reads):
//   # macromd field 1
//   # dimension = 2 / step / time / samples / lo / hi / cells / cell_size / min_samples
//   x,y[,z],samples,valid,<field columns>
//   one row per cell, x index fastest, then y, then z
// `# key = value` metadata lines, vectors space-separated; numbers in their shortest
// round-trip form (fmt `{}`), NaN as `nan`.
#include <string>

#include "macromd/observe/field_window.hpp"

namespace macromd {

[[nodiscard]] std::string format_field_csv(const FieldWindow& window);

// "window_000001000" for the window ending at step 1000 (9 digits); add .csv or .vti.
[[nodiscard]] std::string field_window_stem(std::int64_t step);

}  // namespace macromd
