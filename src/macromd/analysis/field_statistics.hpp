#pragma once
// Mean and standard deviation, cell by cell, of the same field window over K replica runs
// (different seeds): the run-to-run fluctuation the paper shows in Fig. 3, as a map.
//   mean = sum v_k / K,   std = sqrt(sum (v_k - mean)^2 / (K - 1))   (the sample deviation)
// A cell is valid in the result only if it is valid in every replica; its `samples` is the sum.
#include <span>

#include "macromd/observe/field_data.hpp"

namespace macromd {

struct FieldSpread {
  FieldData mean;
  FieldData std;
};

// Throws InputError unless there are at least two replicas with the same dimension, box and
// cells; the fields are those of the first replica that every replica has.
[[nodiscard]] FieldSpread field_spread(std::span<const FieldData> replicas);

}  // namespace macromd
