#pragma once
// Particle storage as a structure of arrays: one contiguous column per coordinate, so that the
// force and integration loops read unit-stride memory the compiler can vectorise.
//
// Indices [0, n_local) are the particles this process owns; [n_local, size()) are ghosts,
// copies of owned particles shifted across periodic faces (and, later, of neighbouring MPI
// domains' particles). Positions, velocities, species, ids and groups exist for ghosts too;
// forces and per-particle tallies exist only for owned particles.
#include <array>
#include <cstdint>
#include <span>
#include <type_traits>
#include <vector>

#include "macromd/core/state_stream.hpp"
#include "macromd/core/vec.hpp"

namespace macromd {

// Number of independent components of a symmetric D x D tensor (the per-particle virial):
// 2D: xx, yy, xy; 3D: xx, yy, zz, xy, xz, yz.
template <int D>
inline constexpr int kSymComponents = D*(D + 1) / 2;

// D columns of doubles, one per axis (positions, velocities, forces of many particles). Taken
// by functions as NoDeduce<Columns<D>> because std::array's size is not an int, so D must be
// deduced from another argument.
template <int D>
using Columns = std::array<std::vector<double>, D>;
template <typename T>
using NoDeduce = std::type_identity_t<T>;

template <int D>
class Particles {
 public:
  std::array<std::vector<double>, D> x;  // position at whole step n
  std::array<std::vector<double>, D> v;  // leap-frog velocity at half step n - 1/2
  std::array<std::vector<double>, D> f;  // force at step n (owned particles only)
  std::vector<int> species;
  std::vector<std::int64_t> id;  // global, stable over the whole run
  std::vector<int> group;        // index into the model's group table
  std::vector<double> pe;        // potential energy per owned particle (on tally steps)
  std::array<std::vector<double>, kSymComponents<D>> virial;  // per owned particle, energy units
  // Periodic images crossed, per owned particle: the unwrapped position is x + image * length
  // (LAMMPS's image flags). Counted by the wrap (core/boundary_rules.hpp); 0 for a new particle.
  std::array<std::vector<int>, D> image;

  [[nodiscard]] std::size_t size() const { return id.size(); }
  [[nodiscard]] std::size_t n_local() const { return n_local_; }
  [[nodiscard]] std::size_t n_ghost() const { return size() - n_local_; }

  [[nodiscard]] Vec<D> position(std::size_t i) const {
    Vec<D> r;
    for (int d = 0; d < D; ++d) r[d] = x[d][i];
    return r;
  }
  [[nodiscard]] Vec<D> velocity(std::size_t i) const {
    Vec<D> u;
    for (int d = 0; d < D; ++d) u[d] = v[d][i];
    return u;
  }
  [[nodiscard]] Vec<D> force(std::size_t i) const {
    Vec<D> u;
    for (int d = 0; d < D; ++d) u[d] = f[d][i];
    return u;
  }

  // Appends an owned particle. Only valid while there are no ghosts.
  void add(const Vec<D>& r, const Vec<D>& u, int species_index, std::int64_t global_id,
           int group_index = 0);

  // Ghost management, used by the halo exchange.
  void clear_ghosts();
  // Appends a ghost copy of particle `source` (owned or ghost) displaced by `shift`.
  void add_ghost(std::size_t source, const Vec<D>& shift);
  // Appends a ghost received from another rank (parallel/rank_halo.hpp).
  void add_ghost(const Vec<D>& r, const Vec<D>& u, int species_index, std::int64_t global_id,
                 int group_index);
  // Appends a ghost that is no particle's copy, placed at `r` far outside the box: neighbour
  // tables pad their rows with it, so that padded entries fail the cutoff test.
  void add_far_ghost(const Vec<D>& r);

  // Reorders the owned particles so that new index k holds old particle order[k]. No ghosts.
  void permute(std::span<const std::uint32_t> order);
  // Removes the owned particles whose flag is set, keeping the order of the rest. No ghosts.
  void remove_flagged(std::span<const char> remove);

  // Sizes the force and tally columns to the owned particles.
  void resize_owned_columns();

  // The owned particles in their order, with positions, half-step velocities and forces: what
  // a checkpoint keeps. read_state replaces every particle (ghosts are dropped) and starts a
  // new layout. Throws RunError when the bytes do not hold particles of this dimension.
  void write_state(StateWriter& out) const;
  void read_state(StateReader& in);

  // The sort epoch: a number that changes whenever an index stops meaning the particle it meant
  // (owned particles added, reordered or removed; ghosts made anew). A cache of particle indices
  // (bonds' slots, tools' members) remembers the epoch it was built at and rebuilds when the
  // epoch differs, so that it needs to know nothing of who reorders. Epochs come from one
  // process-wide counter, so two Particles never share one unless one is a copy of the other
  // (with the same layout).
  [[nodiscard]] std::uint64_t layout_epoch() const { return layout_epoch_; }

 private:
  void new_layout();

  std::size_t n_local_ = 0;
  std::uint64_t layout_epoch_ = 0;
};

}  // namespace macromd
