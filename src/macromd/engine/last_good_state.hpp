#pragma once
// The last state of a run known to be good, kept so that a run that goes unstable can leave it
// beside its message (`macromd run` writes it as last_good.extxyz). Taken after each neighbour
// list rebuild, whose positions the rebuild has just checked finite, when every velocity is
// finite too: a copy of the owned particles' columns, O(N) next to the rebuild's own O(N) sort.
// Velocities are leap-frog's half-step v(n - 1/2) at the whole step n of the positions.
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "macromd/core/system.hpp"

namespace macromd {

template <int D>
struct LastGoodState {
  std::int64_t step = -1;  // -1: none taken yet
  double time = 0.0;
  std::array<std::vector<double>, D> x, v;
  std::vector<std::int64_t> id;
  std::vector<int> species, group;

  [[nodiscard]] bool empty() const { return step < 0; }

  // Copies the owned particles when all their positions and velocities are finite; returns
  // whether it did.
  bool take(const System<D>& system) {
    const Particles<D>& p = system.particles;
    const std::size_t n = p.n_local();
    for (int d = 0; d < D; ++d)
      for (std::size_t i = 0; i < n; ++i)
        if (!std::isfinite(p.x[d][i]) || !std::isfinite(p.v[d][i])) return false;
    for (int d = 0; d < D; ++d) {
      x[d].assign(p.x[d].begin(), p.x[d].begin() + static_cast<std::ptrdiff_t>(n));
      v[d].assign(p.v[d].begin(), p.v[d].begin() + static_cast<std::ptrdiff_t>(n));
    }
    id.assign(p.id.begin(), p.id.begin() + static_cast<std::ptrdiff_t>(n));
    species.assign(p.species.begin(), p.species.begin() + static_cast<std::ptrdiff_t>(n));
    group.assign(p.group.begin(), p.group.begin() + static_cast<std::ptrdiff_t>(n));
    step = system.step;
    time = system.time;
    return true;
  }
};

}  // namespace macromd
