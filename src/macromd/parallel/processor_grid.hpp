#pragma once
// The processor grid of a distributed run: the box is cut into P_x x P_y (x P_z) equal
// sub-domains, one per rank, rank = c_x + P_x (c_y + P_y c_z). A particle belongs to the rank
// whose sub-domain holds its position (owner_along, clamped into the grid), and every
// sub-domain that is cut must be at least `range` (cutoff + skin) wide, so that the halo and
// the migration only ever talk to the next rank along an axis.
//
// The grid is chosen to minimise the halo surface per rank: the area of the faces that have
// ghosts (those between ranks and the periodic ones), summed over the axes,
//   S = sum_d [P_d > 1 or periodic_d] * 2 * prod_{e != d} L_e / P_e,
// ties going to the first in the order P_x = 1, 2, ... (then P_y, P_z). `--processors PxQ[xR]`
// overrides the choice.
#include <array>
#include <string>
#include <vector>

#include "macromd/core/box.hpp"

namespace macromd {

template <int D>
struct ProcessorGrid {
  Box<D> box;                 // the whole box
  std::array<int, D> dims{};  // ranks along each axis
  int rank = 0;
  std::array<int, D> coords{};  // of this rank
  Vec<D> lo{}, hi{};            // this rank's sub-domain
  // Where the slabs along each axis begin: dims[d] + 1 faces from box.lo to box.hi, set by the
  // load balance (parallel/load_balance.hpp); empty along an axis cut into equal slabs.
  std::array<std::vector<double>, D> cuts{};

  // Moves the faces along every axis to `faces` (dims[d] + 1 each, increasing, from box.lo to
  // box.hi; an empty one: equal slabs) and this rank's sub-domain with them.
  void set_cuts(const std::array<std::vector<double>, D>& faces);

  [[nodiscard]] int ranks() const;
  [[nodiscard]] int rank_of(const std::array<int, D>& c) const;
  [[nodiscard]] std::array<int, D> coords_of(int rank_index) const;
  // The grid coordinate along `axis` that owns coordinate x (clamped into [0, P - 1]).
  [[nodiscard]] int owner_along(int axis, double x) const;
  [[nodiscard]] int owner_of(const Vec<D>& r) const;
  // The rank next to this one along `axis` in direction `dir` (+1 or -1), across a periodic
  // face if there is one; -1 at a non-periodic face of the box.
  [[nodiscard]] int neighbor(int axis, int dir) const;
  // Lower face of grid slab `c` along `axis` (c = P gives the upper face of the box).
  [[nodiscard]] double face(int axis, int c) const;
};

// The grid of `dims` for rank `rank`. Throws InputError when the product is not `ranks` or a
// cut sub-domain is narrower than `range`.
template <int D>
[[nodiscard]] ProcessorGrid<D> make_processor_grid(const Box<D>& box,
                                                   const std::array<int, D>& dims, int rank,
                                                   double range);

// The dims of least halo surface for `ranks` ranks (see above). Throws InputError, saying how
// many ranks the box could take, when no grid keeps sub-domains at least `range` wide.
template <int D>
[[nodiscard]] std::array<int, D> choose_processor_dims(int ranks, const Box<D>& box, double range);

// Reads "PxQ" or "PxQxR" (as many factors as the dimension); throws InputError otherwise.
template <int D>
[[nodiscard]] std::array<int, D> parse_processor_dims(const std::string& text);

// "2x2x1".
template <int D>
[[nodiscard]] std::string format_dims(const std::array<int, D>& dims);

}  // namespace macromd
