#include "macromd/domain/domain.hpp"

#include <fmt/format.h>

#include <cmath>

#include "macromd/core/boundary_rules.hpp"
#include "macromd/core/error.hpp"
#include "macromd/core/instability_error.hpp"

namespace macromd {

template <int D>
void require_finite_positions(const System<D>& system) {
  const auto& p = system.particles;
  for (std::size_t i = 0; i < p.n_local(); ++i)
    for (int d = 0; d < D; ++d)
      if (!std::isfinite(p.x[d][i]))
        throw InstabilityError(fmt::format(
            "the run went unstable at step {}: particle {} has a non-finite {} coordinate "
            "(reduce the timestep or check for overlapping particles)",
            system.step, p.id[i], kAxisName[d]));
}

template <int D>
bool Domain<D>::needs_update(const System<D>& system) const {
  return any_escaped(system);
}

template <int D>
std::int64_t Domain<D>::update(System<D>& system, CellGrid<D>* grid) {
  system.particles.clear_ghosts();
  require_finite_positions(system);
  last_removed_ = remove_escaped(system);
  wrap_periodic_axes(system);
  if (migration_) {
    const std::int64_t all = migration_->total(last_removed_);  // remove_escaped added ours
    system.lost += all - last_removed_;
    last_removed_ = all;
    migration_->migrate(system.particles, system.box);
  }
  sort_in_cell_order(system, grid ? *grid : own_grid_);
  return last_removed_;
}

template <int D>
void Domain<D>::sort_in_cell_order(System<D>& system, CellGrid<D>& grid) {
  auto& p = system.particles;
  grid.define_for(system.box, range_);
  grid.bin(p.x, p.n_local());
  p.permute(grid.members_in_cell_order());
}

template class Domain<2>;
template class Domain<3>;

template void require_finite_positions<2>(const System<2>&);
template void require_finite_positions<3>(const System<3>&);

}  // namespace macromd
