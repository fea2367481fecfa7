#pragma once
// Filling a shape with particle positions: the points of a crystal lattice (scene/lattice.hpp,
// as LAMMPS defines them) or random points with a minimum separation, inside shape ∩ clip,
// where clip is the simulation box and every point satisfies clip.lo <= p < clip.hi.
//
// The lattice spec (scene/shape_spec.hpp) gives its type and exactly one of
//   spacing  the nearest-neighbour distance s: the lattice constant is a = s for hex, square
//            and sc, a = 2 s / sqrt3 for bcc, a = sqrt2 s for fcc;
//   density  the number density;
//   count    the number of points wanted. Random fills place exactly `count` points. Crystals
//            take the density count / volume(shape ∩ clip) and return whatever that lattice
//            puts inside, so their count is approximate: it differs from `count` by the
//            points the surface cuts, of the order of the number of surface cells.
// A random fill with a density places round(density * volume(shape ∩ clip)) points.
//
// The lattice origin is `origin_point` when given, else the lower corner of the bounds of
// shape ∩ clip: a rectangle [0, 10a) x [0, 10 sqrt3 a) holds 200 hex points, as in LAMMPS.
//
// Points on a shape's boundary are decided by Shape::contains, exactly, except on the faces of
// a block (rectangle, box) and of the box, which follow Lattice::points: a point within 1e-9
// cell edges of a face counts as on it (kept at lo, dropped at hi). So a block n cells wide
// holds exactly n cells' points even when its corners were written with round-off (17.3205080757
// for 10 sqrt3).
//
// Random points are drawn uniformly in the bounds of shape ∩ clip and rejected when outside the
// shape or closer than min_distance to an accepted point (checked in a cell hash with cells of
// side min_distance). Attempt k uses CounterRandom(seed).uniform(stream, k, kRandomPlacement),
// so the result is a pure function of (seed, stream, spec, shape, clip). After
// kMaxBaseAttempts + kMaxAttemptsPerPoint * count attempts the fill gives up with an InputError:
// random sequential placement jams near 55% (2D) / 38% (3D) coverage by discs / balls of
// diameter min_distance, so a shape too small for the count never finishes otherwise.
#include <array>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "macromd/core/vec.hpp"
#include "macromd/scene/shape.hpp"

namespace macromd {

struct LatticeSpec;

inline constexpr std::int64_t kMaxBaseAttempts = 1'000'000;
inline constexpr std::int64_t kMaxAttemptsPerPoint = 1'000;

// Throws InputError at the lattice's position when its type does not exist in D dimensions
// (hex in 3D, fcc in 2D), when not exactly one of spacing, density and count is given or a
// value is out of range, and when a random fill cannot place its points.
// `periodic` marks the axes along which the clip (the box) is periodic: a random fill then
// keeps min_distance across those faces too.
template <int D>
[[nodiscard]] std::vector<Vec<D>> fill_shape(
    const Shape<D>& shape, const LatticeSpec& lattice, const Bounds<D>& clip, std::uint64_t seed,
    std::uint64_t stream, const std::type_identity_t<std::array<bool, D>>& periodic = {});

}  // namespace macromd
