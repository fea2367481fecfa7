#include "macromd/parallel/rank_migration.hpp"

#include <fmt/format.h>

#include "macromd/core/error.hpp"
#include "macromd/parallel/particle_record.hpp"

namespace macromd {
namespace {

template <int D>
void append_owned(Particles<D>& p, const std::vector<std::byte>& bytes) {
  for (const ParticleRecord<D>& r : records_of<ParticleRecord<D>>(bytes)) {
    p.add(position_of(r), velocity_of(r), r.species, r.id, r.group);
    for (int d = 0; d < D; ++d) p.image[d].back() = r.image[d];
  }
}

}  // namespace

template <int D>
bool RankMigration<D>::pass(Particles<D>& particles, int d, bool far) {
  const int n = grid_.dims[d];
  const int mine = grid_.coords[d];
  std::vector<ParticleRecord<D>> up, down;
  std::vector<char> leaving(particles.n_local(), 0);
  bool further = false;
  for (std::size_t i = 0; i < particles.n_local(); ++i) {
    const int c = grid_.owner_along(d, particles.x[d][i]);
    if (c == mine) continue;
    // Steps along the axis to the owner, across the periodic face when that is shorter.
    int step = c - mine;
    if (grid_.box.periodic(d)) {
      if (step > n / 2) step -= n;
      if (step < -(n - 1) / 2) step += n;
      if (n == 2) step = 1;  // both neighbours are the same rank
    }
    if (step != 1 && step != -1) {
      if (!far)
        throw RunError(
            fmt::format("particle {} moved across more than one sub-domain along {} between two "
                        "neighbour-list builds (the run is unstable: reduce the timestep)",
                        particles.id[i], kAxisName[d]));
      further = true;  // one step now, the rest in the next passes
    }
    (step > 0 ? up : down).push_back(record_of(particles, i));
    leaving[i] = 1;
  }
  particles.remove_flagged(leaving);
  std::vector<std::byte> from_below, from_above;
  comm_.exchange(as_bytes_of(up), grid_.neighbor(d, +1), from_below, grid_.neighbor(d, -1));
  comm_.exchange(as_bytes_of(down), grid_.neighbor(d, -1), from_above, grid_.neighbor(d, +1));
  append_owned(particles, from_below);
  append_owned(particles, from_above);
  return further;
}

template <int D>
void RankMigration<D>::migrate(Particles<D>& particles, const Box<D>& /*box*/) {
  const bool far = regridded_;
  regridded_ = false;
  for (int d = 0; d < D; ++d) {
    if (grid_.dims[d] == 1) continue;
    if (!far) {
      (void)pass(particles, d, false);  // every particle is at most one step away
      continue;
    }
    // After a new grid: passes until no rank has sent a particle that is still on its way.
    for (int k = 0; k < grid_.dims[d]; ++k)
      if (!comm_.any(pass(particles, d, true))) break;
  }
}

template <int D>
void keep_owned(Particles<D>& particles, const ProcessorGrid<D>& grid) {
  std::vector<char> others(particles.n_local(), 0);
  for (std::size_t i = 0; i < particles.n_local(); ++i)
    others[i] = grid.owner_of(particles.position(i)) != grid.rank;
  particles.remove_flagged(others);
}

template class RankMigration<2>;
template class RankMigration<3>;
template void keep_owned<2>(Particles<2>&, const ProcessorGrid<2>&);
template void keep_owned<3>(Particles<3>&, const ProcessorGrid<3>&);

}  // namespace macromd
