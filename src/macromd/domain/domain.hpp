#pragma once
// The domain step of a rebuild: it makes the owned particles ready for new ghosts and a new
// neighbour list, in this order:
//   1. every position must be finite (this is where an unstable run is caught, InstabilityError);
//   2. particles that have left through an open face are removed (and counted in System::lost);
//   3. coordinates along periodic axes are wrapped into [lo, hi);
//   4. the owned particles are sorted into the order of the cells of the neighbour grid
//      (domain/cell_grid.hpp), so that neighbours lie close in memory.
// Steps 2 and 4 change indices; Particles::layout_epoch announces it to every cache of indices.
// On several ranks, particles migrate to the rank that owns their new position between 3 and 4
// (domain/migration.hpp), and the count of removed particles is the total over the ranks.
#include <cstdint>
#include <memory>

#include "macromd/core/system.hpp"
#include "macromd/domain/cell_grid.hpp"
#include "macromd/domain/migration.hpp"

namespace macromd {

// Throws InstabilityError naming the first owned particle with a coordinate that is not finite
// (the first thing Domain::update does; a distributed run checks it first on every rank).
template <int D>
void require_finite_positions(const System<D>& system);

template <int D>
class Domain {
 public:
  // `range`: the reach of the neighbour list (cutoff + skin), the width of the sort's cells.
  explicit Domain(double range = 0.0) : range_(range) {}

  // Whether particles must be removed before the next step can be trusted: one has left
  // through an open face.
  [[nodiscard]] bool needs_update(const System<D>& system) const;
  // Runs the four jobs above on the owned particles (ghosts are dropped first). Returns how many
  // particles were removed. The sort bins into `grid` when given, else into a grid of its own:
  // the engine lends the neighbour list's, which bins all the particles again right after, so
  // that the two never hold one each.
  std::int64_t update(System<D>& system, CellGrid<D>* grid = nullptr);

  // Makes the domain step one of a run over several ranks (none: the serial step).
  void set_migration(std::unique_ptr<Migration<D>> migration) { migration_ = std::move(migration); }

  // Bytes held between updates (the sort's cell grid).
  [[nodiscard]] std::size_t bytes() const { return own_grid_.bytes(); }

  // Particles removed through open faces by the last update (on all ranks).
  [[nodiscard]] std::int64_t last_removed() const { return last_removed_; }

 private:
  void sort_in_cell_order(System<D>& system, CellGrid<D>& grid);

  double range_;
  std::int64_t last_removed_ = 0;
  CellGrid<D> own_grid_;
  std::unique_ptr<Migration<D>> migration_;
};

}  // namespace macromd
