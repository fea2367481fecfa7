#pragma once
// The simulation box: an axis-aligned region [lo, hi) with a boundary rule per axis.
//   periodic   - a particle leaving through one face re-enters through the opposite one;
//                interactions across the face go through ghost (halo) copies, never through
//                the minimum-image convention, so that MPI domains can reuse the same path.
//   reflecting - a particle crossing a face is mirrored back: x -> 2 lo - x, v_normal -> -v_normal.
//   open       - a particle that leaves is removed from the system and counted as lost.
#include <array>
#include <string_view>

#include "macromd/core/vec.hpp"

namespace macromd {

enum class Boundary { kPeriodic, kReflecting, kOpen };

[[nodiscard]] std::string_view to_string(Boundary b);

template <int D>
struct Box {
  Vec<D> lo{};
  Vec<D> hi{};
  std::array<Boundary, D> boundary{};

  [[nodiscard]] double length(int axis) const { return hi[axis] - lo[axis]; }
  [[nodiscard]] Vec<D> lengths() const { return hi - lo; }
  [[nodiscard]] double volume() const {
    double v = 1.0;
    for (int d = 0; d < D; ++d) v *= length(d);
    return v;
  }
  [[nodiscard]] bool periodic(int axis) const { return boundary[axis] == Boundary::kPeriodic; }
  [[nodiscard]] bool contains(const Vec<D>& r) const {
    for (int d = 0; d < D; ++d)
      if (r[d] < lo[d] || r[d] > hi[d]) return false;
    return true;
  }
};

// Throws InputError unless lo < hi on every axis and the values are finite.
template <int D>
void validate(const Box<D>& box);

}  // namespace macromd
