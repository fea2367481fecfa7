#pragma once
// Differences between two runs' cell-averaged fields, so that runs of different N, resolution or
// machine are compared by number (the paper's Fig. 2 and 3, section 2.2).
//
// Both grids are mapped to scaled coordinates s = (x - lo) / (hi - lo) per axis, which is what
// makes a run of a box twice as large comparable with a small one. The common grid is the
// coarser of the two (fewer cells; the first on a tie): its cell centres s_k are the points
// compared. Each run's value at s_k is the multilinear interpolation of its own cell-centre
// values (constant beyond its outermost centres); a point counts only if the common grid's
// cell is valid and every cell an interpolation draws on (with non-zero weight) is valid in its
// run, and both values are finite. Then per field, over the n points compared,
//   L1 = sum |a - b| / n,   L2 = sqrt(sum (a - b)^2 / n),   Linf = max |a - b|.
// A grid compared with itself therefore gives exactly 0.
#include <string>
#include <vector>

#include "macromd/observe/field_data.hpp"

namespace macromd {

struct FieldDifference {
  std::string field;
  std::size_t cells = 0;  // points compared
  double l1 = 0.0;
  double l2 = 0.0;
  double linf = 0.0;
};

// Which grid is the common one: 0 for a, 1 for b.
[[nodiscard]] int coarser_grid(const FieldData& a, const FieldData& b);

// Throws InputError when the grids have different dimensions or a field of `fields` is missing
// from either; `fields` empty: every field the two have in common, in a's order.
[[nodiscard]] std::vector<FieldDifference> compare_fields(const FieldData& a, const FieldData& b,
                                                          std::vector<std::string> fields = {});

// The values of field `name` of `from` interpolated at the cell centres of `onto` (scaled
// coordinates), nan where not valid as above; `onto` only lends its geometry.
[[nodiscard]] std::vector<double> resample(const FieldData& from, const std::string& name,
                                           const FieldData& onto);

}  // namespace macromd
