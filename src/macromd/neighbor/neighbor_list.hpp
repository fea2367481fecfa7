#pragma once
// Verlet neighbour list with a skin, built from the linked cells (paper ref. [25, 26]).
//
// The list is *full*: every owned particle i lists all partners j (owned or ghost) closer than
// cutoff + skin, in a fixed order (cells in stencil order, particles in index order). A force
// loop over it sums each particle's force in that fixed order on a single thread, which is what
// makes results bitwise identical for any number of threads; it also needs no scatter, so the
// loop vectorises. The price is that each pair is evaluated twice (see docs/performance.md).
//
// The list is rebuilt when any particle has moved more than skin/2 since the last build (so no
// pair can have come from beyond cutoff + skin into the cutoff), or a particle has left through
// an open face. A rebuild also removes escaped particles, wraps periodic coordinates, sorts the
// owned particles in cell order (for cache locality) and makes the ghosts anew.
#include <cstdint>
#include <span>
#include <vector>

#include "macromd/core/system.hpp"
#include "macromd/neighbor/cell_grid.hpp"
#include "macromd/neighbor/halo.hpp"

namespace macromd {

template <int D>
class NeighborList {
 public:
  NeighborList() = default;
  NeighborList(double cutoff, double skin) : cutoff_(cutoff), skin_(skin) {}

  // Rebuilds if needed, otherwise moves the ghosts along. Returns whether it rebuilt.
  bool update_if_needed(System<D>& system);
  void rebuild(System<D>& system);

  [[nodiscard]] double cutoff() const { return cutoff_; }
  [[nodiscard]] double skin() const { return skin_; }
  [[nodiscard]] std::int64_t rebuilds() const { return rebuilds_; }
  // Particles removed through open faces by the last rebuild.
  [[nodiscard]] std::int64_t last_removed() const { return last_removed_; }

  // Neighbours of owned particle i: a row of the padded (ELLPACK) table.
  [[nodiscard]] std::span<const std::uint32_t> of(std::size_t i) const {
    return {table_.data() + i * stride_, count_[i]};
  }
  [[nodiscard]] const std::uint32_t* table() const { return table_.data(); }
  [[nodiscard]] const std::uint32_t* counts() const { return count_.data(); }
  [[nodiscard]] std::size_t stride() const { return stride_; }
  [[nodiscard]] std::size_t total_pairs() const;
  [[nodiscard]] const Halo<D>& halo() const { return halo_; }

 private:
  [[nodiscard]] bool needs_rebuild(const System<D>& system) const;
  void sort_in_cell_order(System<D>& system);
  // Fills the table; returns false (and raises stride_) if a row overflowed.
  bool fill(const System<D>& system);

  double cutoff_ = 0.0;
  double skin_ = 0.3;
  std::int64_t rebuilds_ = 0;
  std::int64_t last_removed_ = 0;
  CellGrid<D> grid_;
  Halo<D> halo_;
  std::size_t stride_ = 0;
  std::vector<std::uint32_t> table_;
  std::vector<std::uint32_t> count_;
  std::array<std::vector<double>, D> x_at_build_;
};

}  // namespace macromd
