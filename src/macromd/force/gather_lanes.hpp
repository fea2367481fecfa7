#pragma once
// Gathers the coordinates of one row of a neighbour block (kLanes partners, one per lane) into
// contiguous lane arrays, before the vectorised pair loop reads them as plain vectors.
//
// Why a separate step: left to itself, GCC 12 vectorises `x[d][base + js[k]]` over 16-bit rows by
// widening the row in a vector, storing it and reloading each index, which made the pair loop
// about 1.4x slower than over the 32-bit rows the compact table replaced. Scalar loads into
// xj[d][k] first bring it back to the old loop's speed (bench_lj_liquid 2D 1e5, pair-loop CPU
// samples, 9 interleaved runs: 1575 against 1629 for the 32-bit table, 2255 before this step).
// AVX-512's hardware gather (vgatherdpd) was tried too: 1.8x slower again on this Zen 5 machine.
#include <array>
#include <cstddef>
#include <cstdint>

#include "macromd/neighbor/neighbor_table.hpp"

namespace macromd {

// j[k] = base + row[k] and xj[d][k] = x[d][j[k]] for the kLanes lanes of `row`.
template <int D, typename Index>
inline void gather_lanes(const Index* __restrict row, std::uint32_t base,
                         const std::array<const double*, D>& x, double (&xj)[D][kLanes],
                         std::uint32_t (&j)[kLanes]) {
  for (std::size_t k = 0; k < kLanes; ++k) {
    j[k] = base + row[k];
    for (int d = 0; d < D; ++d) xj[d][k] = x[d][j[k]];
  }
}

}  // namespace macromd
