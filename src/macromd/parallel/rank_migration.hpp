#pragma once
// Migration between ranks (the seam of domain/migration.hpp): axis by axis, the owned particles
// whose position lies in the next sub-domain up or down are sent there, and those arriving are
// appended; a particle that crossed a corner moves once per axis, as in LAMMPS's exchange. The
// neighbour list is rebuilt before any particle can have moved more than half the skin, and
// sub-domains are at least cutoff + skin wide, so one neighbour per direction suffices: a
// particle further away is a RunError.
#include "macromd/domain/migration.hpp"
#include "macromd/parallel/communicator.hpp"
#include "macromd/parallel/processor_grid.hpp"

namespace macromd {

template <int D>
class RankMigration final : public Migration<D> {
 public:
  RankMigration(const Communicator& comm, ProcessorGrid<D> grid)
      : comm_(comm), grid_(std::move(grid)) {}

  void migrate(Particles<D>& particles, const Box<D>& box) override;
  [[nodiscard]] std::int64_t total(std::int64_t local) const override { return comm_.sum(local); }

  // The grid's faces moved (the load balance): the next migrate() takes particles as many
  // sub-domains along an axis as they now are from their owner, one step per pass, until
  // every rank owns only its own.
  void set_grid(const ProcessorGrid<D>& grid) {
    grid_ = grid;
    regridded_ = true;
  }

 private:
  // One pass along axis d: sends each particle not owned here one sub-domain towards its owner.
  // Returns whether any rank had such a particle more than one step away (another pass).
  bool pass(Particles<D>& particles, int d, bool far);
  bool regridded_ = false;
  const Communicator& comm_;
  ProcessorGrid<D> grid_;
};

// Keeps only the particles this rank owns (the start of a run, when every rank has built the
// whole system). No ghosts may exist.
template <int D>
void keep_owned(Particles<D>& particles, const ProcessorGrid<D>& grid);

}  // namespace macromd
