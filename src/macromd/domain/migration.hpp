#pragma once
// The migration seam of the domain step (domain/domain.hpp): in a run over several ranks, the
// owned particles that have crossed into another rank's sub-domain move there, and counts the
// domain step keeps (particles lost through open faces) become totals over all ranks. The
// implementation is parallel/rank_migration.hpp; a run on one rank has none, and its domain
// step is exactly the serial one.
#include <cstdint>

#include "macromd/core/box.hpp"
#include "macromd/core/particles.hpp"

namespace macromd {

template <int D>
class Migration {
 public:
  virtual ~Migration() = default;
  // Sends every owned particle outside this rank's sub-domain to the rank that owns its
  // position and appends the ones that arrive. No ghosts may exist; positions are wrapped.
  virtual void migrate(Particles<D>& particles, const Box<D>& box) = 0;
  // The sum over all ranks of a count each rank has.
  [[nodiscard]] virtual std::int64_t total(std::int64_t local) const = 0;
};

}  // namespace macromd
