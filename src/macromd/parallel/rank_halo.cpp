#include "macromd/parallel/rank_halo.hpp"

#include <cassert>
#include <span>

#include "macromd/parallel/particle_record.hpp"

namespace macromd {

template <int D>
void RankHalo<D>::add_swap(Particles<D>& particles, int axis, int dir, std::size_t n_before,
                           double width) {
  const int n = grid_.dims[axis];
  const int c = grid_.coords[axis];
  Swap s;
  s.axis = axis;
  // dir -1: our particles near the lower face go down; those of the rank above arrive.
  s.dest = grid_.neighbor(axis, dir);
  s.source = grid_.neighbor(axis, -dir);
  const bool wraps = dir < 0 ? c == 0 : c == n - 1;
  if (wraps) s.shift = -dir * grid_.box.length(axis);
  if (s.dest >= 0) {
    const double near_lo = grid_.lo[axis] + width;
    const double near_hi = grid_.hi[axis] - width;
    const std::vector<double>& x = particles.x[axis];
    for (std::size_t i = 0; i < n_before; ++i)
      if (dir < 0 ? x[i] < near_lo : x[i] >= near_hi)
        s.send.push_back(static_cast<std::uint32_t>(i));
  }
  std::vector<ParticleRecord<D>> out;
  out.reserve(s.send.size());
  for (const std::uint32_t i : s.send) out.push_back(record_of(particles, i, axis, s.shift));
  std::vector<std::byte> in;
  comm_.exchange(as_bytes_of(out), s.dest, in, s.source);
  s.first = particles.size();
  for (const ParticleRecord<D>& r : records_of<ParticleRecord<D>>(in))
    particles.add_ghost(position_of(r), velocity_of(r), r.species, r.id, r.group);
  s.received = particles.size() - s.first;
  ghosts_ += s.received;
  swaps_.push_back(std::move(s));
}

template <int D>
void RankHalo<D>::build(Particles<D>& particles, const Box<D>& box, double width) {
  (void)box;  // the grid's own copy, the same box
  particles.clear_ghosts();
  swaps_.clear();
  ghosts_ = 0;
  for (int d = 0; d < D; ++d) {
    if (grid_.dims[d] == 1 && !grid_.box.periodic(d)) continue;
    // Both directions send from the same particles: ghosts that arrive along this axis are not
    // sent on along it.
    const std::size_t n_before = particles.size();
    add_swap(particles, d, -1, n_before, width);
    add_swap(particles, d, +1, n_before, width);
  }
}

template <int D>
void RankHalo<D>::update(Particles<D>& particles) const {
  constexpr std::size_t kPer = 2 * D;  // x and v of one particle
  for (const Swap& s : swaps_) {
    out_.resize(s.send.size() * kPer);
    for (std::size_t k = 0; k < s.send.size(); ++k) {
      const std::uint32_t i = s.send[k];
      for (int d = 0; d < D; ++d) {
        out_[k * kPer + d] = particles.x[d][i] + (d == s.axis ? s.shift : 0.0);
        out_[k * kPer + D + d] = particles.v[d][i];
      }
    }
    in_.resize(s.received * kPer);
    comm_.exchange_sized(std::as_bytes(std::span<const double>(out_)), s.dest,
                         std::as_writable_bytes(std::span<double>(in_)), s.source);
    for (std::size_t k = 0; k < s.received; ++k)
      for (int d = 0; d < D; ++d) {
        particles.x[d][s.first + k] = in_[k * kPer + d];
        particles.v[d][s.first + k] = in_[k * kPer + D + d];
      }
  }
}

template class RankHalo<2>;
template class RankHalo<3>;

}  // namespace macromd
