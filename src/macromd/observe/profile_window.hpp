#pragma once
// One finished window of a line profile (analysis/line_profile.hpp) and of a probe series
// (analysis/probe_series.hpp), as handed to their files (io/profile_csv.hpp): value types shared
// by analysis and io, so neither includes the other.
#include <cstdint>
#include <vector>

#include "macromd/observe/field_window.hpp"

namespace macromd {

struct ProfileWindow {
  std::int64_t step = 0;
  double time = 0.0;
  std::int64_t samples = 0;
  std::int64_t min_samples = 0;
  int dimension = 2;
  std::vector<double> distance;               // of each bin centre from start, sigma
  std::vector<std::vector<double>> position;  // each bin centre
  FieldTable table;
};

struct ProbeWindow {
  std::int64_t step = 0;
  double time = 0.0;
  std::int64_t samples = 0;
  FieldTable table;  // row k: probe k
};

}  // namespace macromd
