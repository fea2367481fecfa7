#pragma once
// Verlet neighbour list with a skin, built from the linked cells (paper ref. [25, 26]).
//
// The list is *full*: every owned particle i lists all partners j (owned or ghost) closer than
// cutoff + skin, in a fixed order (cells in stencil order, particles in index order). A force
// loop over it sums each particle's force in that fixed order on a single thread, which is what
// makes results bitwise identical for any number of threads, and it needs no scatter of forces
// to j. The price is that each pair is evaluated twice (see docs/performance.md).
//
// Layout: the rows are a NeighborTable (neighbor/neighbor_table.hpp): blocks of kLanes
// consecutive owned particles, lane k of a block holding particle k's row, each block as long as
// its longest row, its entries 16-bit offsets from the block's base index where its partners
// allow. Rows shorter than their block's are padded with entries a loop masks by count().
//
// The list must be rebuilt when any particle has moved more than skin/2 since the last build
// (so no pair can have come from beyond cutoff + skin into the cutoff); stale() says so. A
// particle that moved more than the whole skin did so in a single step, and the run stops as
// unstable (RunError) rather than go on with missed pairs. The build itself is only the list:
// removing escaped particles, wrapping and sorting are the domain step (domain/domain.hpp) and
// the ghosts the halo step (domain/halo_exchange.hpp), which the engine runs before it.
// Pairs of bonded partners whose bond excludes them (neighbor/exclusions.hpp) are left out of
// the rows; a change of those exclusions (a bond that broke, System::exclusion_changes) also
// makes the list stale.
#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "macromd/core/state_stream.hpp"
#include "macromd/core/system.hpp"
#include "macromd/domain/cell_grid.hpp"
#include "macromd/neighbor/exclusions.hpp"
#include "macromd/neighbor/neighbor_table.hpp"

namespace macromd {

template <int D>
class NeighborList {
 public:
  NeighborList() = default;
  NeighborList(double cutoff, double skin) : cutoff_(cutoff), skin_(skin) {}

  // Whether the list no longer covers every pair within the cutoff: particles were added or
  // removed since the build, or one moved more than skin/2. Throws RunError when one moved more
  // than the whole skin (pairs may have been missed).
  [[nodiscard]] bool stale(const System<D>& system) const;
  // Builds the list of the owned particles over them and their ghosts: appends the far ghost,
  // bins every particle into cells, fills the table. Owned particles must be wrapped (domain
  // step) and the ghosts made (halo step).
  void build(System<D>& system);

  [[nodiscard]] double cutoff() const { return cutoff_; }
  [[nodiscard]] double skin() const { return skin_; }
  [[nodiscard]] std::int64_t rebuilds() const { return rebuilds_; }

  // What a checkpoint keeps of the list: the owned particles' positions at the last build (in
  // today's order, which is the build's), the build count, row width and exclusion count. The
  // rows themselves are not kept: restore() builds them again from those positions, exactly as
  // they were, so that a resumed run rebuilds at the same steps and sums forces in the same
  // order. restore() needs the particles read back and the ghosts of the saved positions made:
  // `make_ghosts` is called with the owned positions set to them.
  void write_state(StateWriter& out) const;
  void restore(StateReader& in, System<D>& system, const std::function<void()>& make_ghosts);
  // The same, in parts, for a distributed run, whose checkpoint holds the list of every rank's
  // particles in id order (parallel/, engine/simulation.cpp): each rank reads it whole, keeps
  // its own particles' entries and restores from them.
  struct SavedState {
    std::int64_t rebuilds = 0;
    std::uint64_t longest_row = 0;  // of the last build: a hint, the restore builds again
    std::int64_t exclusion_changes_at_build = 0;
    std::array<std::vector<double>, D> x_at_build;  // in the owned particles' order
  };
  [[nodiscard]] SavedState saved_state() const;
  static void write_state(StateWriter& out, const SavedState& state);
  [[nodiscard]] static SavedState read_state(StateReader& in);
  void restore(SavedState state, System<D>& system, const std::function<void()>& make_ghosts);

  // Number of neighbours of owned particle i, and the m-th of them.
  [[nodiscard]] std::uint32_t count(std::size_t i) const { return table_.count(i); }
  [[nodiscard]] std::uint32_t neighbor(std::size_t i, std::size_t m) const {
    return table_.neighbor(i, m);
  }
  [[nodiscard]] std::vector<std::uint32_t> neighbors_of(std::size_t i) const;
  [[nodiscard]] std::size_t total_pairs() const;
  // The longest row of the last build.
  [[nodiscard]] std::size_t longest_row() const { return longest_row_; }

  // The rows for force loops (see the layout above).
  [[nodiscard]] const NeighborTable& table() const { return table_; }
  [[nodiscard]] std::size_t blocks() const { return table_.blocks(); }
  // The ghost far outside the box that wide rows are padded with.
  [[nodiscard]] std::uint32_t far_index() const { return far_index_; }
  // Bytes held between builds: the table, the positions at the last build, the cell grid.
  [[nodiscard]] std::size_t bytes() const {
    return table_.bytes() + positions_at_build_bytes() + grid_bytes();
  }
  [[nodiscard]] std::size_t positions_at_build_bytes() const {
    return D * x_at_build_[0].capacity() * sizeof(double);
  }
  [[nodiscard]] std::size_t grid_bytes() const { return grid_.bytes(); }
  // The cell grid, which the list needs only inside build(): between builds others may bin
  // into it (the domain's sort, Domain::share_grid).
  [[nodiscard]] CellGrid<D>& cell_grid() { return grid_; }
  // The owned particles' positions at the last build (in their order then, which stays theirs
  // until the next build).
  [[nodiscard]] const std::array<std::vector<double>, D>& positions_at_build() const {
    return x_at_build_;
  }

 private:
  [[nodiscard]] double max_displacement2(const System<D>& system) const;
  void require_no_missed_pairs(const System<D>& system) const;
  void add_far_ghost(System<D>& system);
  void gather_candidates(std::size_t cell, const Particles<D>& p, std::vector<std::uint32_t>& cand,
                         std::array<std::vector<double>, D>& cx) const;
  // Fills the table, leaving out excluded pairs when kExclude (a run with bonds that exclude
  // their pair: runs without keep the plain loop).
  template <bool kExclude>
  void fill(const System<D>& system);

  double cutoff_ = 0.0;
  double skin_ = 0.3;
  std::int64_t rebuilds_ = 0;
  CellGrid<D> grid_;
  std::size_t longest_row_ = 0;
  std::uint32_t far_index_ = 0;
  NeighborTable table_;
  std::array<std::vector<double>, D> x_at_build_;
  Exclusions exclusions_;
  std::int64_t exclusion_changes_at_build_ = 0;
};

}  // namespace macromd
