#pragma once
// The series a scenario declares for `macromd sweep FILE --series NAME` (docs/fields.md):
//
//   [[sweep]]
//   name = "sizes"
//   x = [5.6e3, 2.5e4, 1.1e5]     # optional: where each run sits on the plots' axis
//   x_label = "particles"         # optional: that axis' name
//   [sweep.set]                   # zipped lists, one value per run, as `--set key=value`
//   "box.hi" = [[134.4, 90.0], [268.8, 180.0], [577.9, 387.0]]
//   "body.tool.velocity" = [[0.0, -1.0], [0.0, -2.0], [0.0, -4.3]]
//
// The parser checks only the shape of the table (names, list lengths); each value is checked
// when its run is read with the overrides, before any run starts. A plain `macromd run` ignores
// the sweeps.
#include <string>
#include <vector>

#include "macromd/scenario/scenario.hpp"

namespace macromd {

class TableReader;

// Reads every [[sweep]] of the document root; throws InputError at the offending key.
[[nodiscard]] std::vector<SweepSection> read_sweep_sections(const TableReader& root);

}  // namespace macromd
