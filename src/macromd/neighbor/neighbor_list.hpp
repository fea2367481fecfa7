#pragma once
// Verlet neighbour list with a skin, built from the linked cells (paper ref. [25, 26]).
//
// The list is *full*: every owned particle i lists all partners j (owned or ghost) closer than
// cutoff + skin, in a fixed order (cells in stencil order, particles in index order). A force
// loop over it sums each particle's force in that fixed order on a single thread, which is what
// makes results bitwise identical for any number of threads, and it needs no scatter of forces
// to j. The price is that each pair is evaluated twice (see docs/performance.md).
//
// Layout: owned particles are taken in blocks of kLanes consecutive indices, and the m-th
// neighbour of lane k of block b is at table[(b * stride + m) * kLanes + k]. A force loop then
// handles kLanes particles per SIMD vector, lane k reading particle k's m-th neighbour. Rows
// shorter than their block's longest are padded with a far-away ghost (far_index()), whose
// distance fails every cutoff test, so the loop needs no per-lane length mask.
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

namespace macromd {

inline constexpr std::size_t kLanes = 8;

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
    std::uint64_t stride = 0;
    std::int64_t exclusion_changes_at_build = 0;
    std::array<std::vector<double>, D> x_at_build;  // in the owned particles' order
  };
  [[nodiscard]] SavedState saved_state() const;
  static void write_state(StateWriter& out, const SavedState& state);
  [[nodiscard]] static SavedState read_state(StateReader& in);
  void restore(SavedState state, System<D>& system, const std::function<void()>& make_ghosts);

  // Number of neighbours of owned particle i, and the m-th of them.
  [[nodiscard]] std::uint32_t count(std::size_t i) const { return count_[i]; }
  [[nodiscard]] std::uint32_t neighbor(std::size_t i, std::size_t m) const {
    return table_[((i / kLanes) * stride_ + m) * kLanes + i % kLanes];
  }
  [[nodiscard]] std::vector<std::uint32_t> neighbors_of(std::size_t i) const;
  [[nodiscard]] std::size_t total_pairs() const;

  // The raw table for force loops (see the layout above).
  [[nodiscard]] const std::uint32_t* table() const { return table_.data(); }
  [[nodiscard]] std::size_t stride() const { return stride_; }
  [[nodiscard]] std::size_t blocks() const { return block_length_.size(); }
  [[nodiscard]] std::uint32_t block_length(std::size_t b) const { return block_length_[b]; }
  [[nodiscard]] std::uint32_t far_index() const { return far_index_; }

 private:
  [[nodiscard]] double max_displacement2(const System<D>& system) const;
  void require_no_missed_pairs(const System<D>& system) const;
  void add_far_ghost(System<D>& system);
  // Fills the table, leaving out excluded pairs when kExclude (a run with bonds that exclude
  // their pair: runs without keep the plain loop); returns false (and raises stride_) if a row
  // overflowed.
  template <bool kExclude>
  bool fill(const System<D>& system);
  void pad_rows();

  double cutoff_ = 0.0;
  double skin_ = 0.3;
  std::int64_t rebuilds_ = 0;
  CellGrid<D> grid_;
  std::size_t stride_ = 0;
  std::uint32_t far_index_ = 0;
  std::vector<std::uint32_t> table_;
  std::vector<std::uint32_t> count_;
  std::vector<std::uint32_t> block_length_;
  std::array<std::vector<double>, D> x_at_build_;
  Exclusions exclusions_;
  std::int64_t exclusion_changes_at_build_ = 0;
};

}  // namespace macromd
