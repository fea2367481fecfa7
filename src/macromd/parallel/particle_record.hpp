#pragma once
// One particle in flight between ranks: what a rank needs to own it (migration) or to see it
// as a ghost (halo build). Sent as raw bytes between processes of the same binary.
#include <cstdint>

#include "macromd/core/particles.hpp"

namespace macromd {

template <int D>
struct ParticleRecord {
  double x[D];
  double v[D];
  std::int32_t image[D];  // periodic images crossed (owned particles; 0 for a ghost's record)
  std::int64_t id;
  std::int32_t species;
  std::int32_t group;
};

// Particle i, its position moved by `shift` along `axis` (a periodic image).
template <int D>
[[nodiscard]] ParticleRecord<D> record_of(const Particles<D>& p, std::size_t i, int axis = 0,
                                          double shift = 0.0) {
  ParticleRecord<D> r;
  for (int d = 0; d < D; ++d) {
    r.x[d] = p.x[d][i];
    r.v[d] = p.v[d][i];
  }
  r.x[axis] += shift;
  for (int d = 0; d < D; ++d) r.image[d] = i < p.n_local() ? p.image[d][i] : 0;
  r.id = p.id[i];
  r.species = p.species[i];
  r.group = p.group[i];
  return r;
}

template <int D>
[[nodiscard]] Vec<D> position_of(const ParticleRecord<D>& r) {
  Vec<D> x;
  for (int d = 0; d < D; ++d) x[d] = r.x[d];
  return x;
}
template <int D>
[[nodiscard]] Vec<D> velocity_of(const ParticleRecord<D>& r) {
  Vec<D> v;
  for (int d = 0; d < D; ++d) v[d] = r.v[d];
  return v;
}

}  // namespace macromd
