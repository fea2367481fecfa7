#pragma once
// The last state of a run known to be good, kept so that a run that goes unstable can leave it
// beside its message (`macromd run` writes it as last_good.extxyz). Taken after each neighbour
// list rebuild, whose positions the rebuild has just checked finite, when every velocity is
// finite too: a copy of the owned particles' columns, O(N) next to the rebuild's own O(N) sort.
// Velocities are leap-frog's half-step v(n - 1/2) at the whole step n of the positions.
//
// The positions taken right after a rebuild are, bit for bit, the neighbour list's positions at
// that build (NeighborList::positions_at_build), which the list keeps until its next build
// anyway: take_at_build() refers to those instead of copying them (D doubles a particle less),
// and keep_own_positions() copies them before a build that could not be followed by a take.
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
  std::array<std::vector<double>, D> x, v;  // x: empty while the positions are shared
  std::vector<std::int64_t> id;
  std::vector<int> species, group;
  const std::array<std::vector<double>, D>* shared_x = nullptr;  // see take_at_build()

  [[nodiscard]] bool empty() const { return step < 0; }
  // The positions of the state (of its id.size() particles; shared columns may hold more).
  [[nodiscard]] const std::array<std::vector<double>, D>& positions() const {
    return shared_x ? *shared_x : x;
  }

  // Copies the owned particles when all their positions and velocities are finite; returns
  // whether it did.
  bool take(const System<D>& system) { return take_with(system, nullptr); }

  // As take(), with the positions `at_build` referred to instead of copied: they must equal the
  // owned positions, as the neighbour list's positions at a build just made do, and stay
  // unchanged while referred to (keep_own_positions() before they change).
  bool take_at_build(const System<D>& system, const std::array<std::vector<double>, D>& at_build) {
    for (int d = 0; d < D; ++d)
      if (at_build[d].size() != system.particles.n_local()) return take(system);
    return take_with(system, &at_build);
  }

  // Copies shared positions in, so that the state survives a change of the columns it shared.
  void keep_own_positions() {
    if (!shared_x) return;
    for (int d = 0; d < D; ++d)
      x[d].assign(shared_x->at(d).begin(), shared_x->at(d).begin() + id.size());
    shared_x = nullptr;
  }

 private:
  bool take_with(const System<D>& system, const std::array<std::vector<double>, D>* at_build) {
    const Particles<D>& p = system.particles;
    const std::size_t n = p.n_local();
    for (int d = 0; d < D; ++d)
      for (std::size_t i = 0; i < n; ++i)
        if (!std::isfinite(p.x[d][i]) || !std::isfinite(p.v[d][i])) return false;
    for (int d = 0; d < D; ++d) {
      if (at_build)
        std::vector<double>().swap(x[d]);  // frees (x[d] = {} would keep the capacity)
      else
        x[d].assign(p.x[d].begin(), p.x[d].begin() + static_cast<std::ptrdiff_t>(n));
      v[d].assign(p.v[d].begin(), p.v[d].begin() + static_cast<std::ptrdiff_t>(n));
    }
    id.assign(p.id.begin(), p.id.begin() + static_cast<std::ptrdiff_t>(n));
    species.assign(p.species.begin(), p.species.begin() + static_cast<std::ptrdiff_t>(n));
    group.assign(p.group.begin(), p.group.begin() + static_cast<std::ptrdiff_t>(n));
    shared_x = at_build;
    step = system.step;
    time = system.time;
    return true;
  }
};

}  // namespace macromd
