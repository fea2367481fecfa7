#pragma once
// Shapes that bodies are cut from: point-in-shape tests on primitives (block, ball, ring,
// polygon, half-space) and their unions and differences.
//
// Boundaries are half-open where shapes can tile, so that two shapes sharing a face never both
// claim a lattice point on it:
//   block     lo <= r < hi on every axis (a rectangle in 2D, a box in 3D)
//   ball      |r - c| < R                (open: a disc of radius R and a ring with inner
//                                         radius R around the same centre tile)
//   ring      R_in <= |r - c| < R        (2D)
//   polygon   even-odd rule with a half-open crossing test: a point on an edge belongs to
//             exactly one of two polygons sharing that edge; an axis-aligned rectangular
//             polygon contains exactly the points of the block with the same corners
//   half-space (r - p) . n <= 0          (closed)
//   union     any part contains r;  difference: the first part contains r and no other does
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "macromd/core/vec.hpp"

namespace macromd {

struct ShapeSpec;

// An axis-aligned box that holds every point of a shape: lo <= r <= hi. Unbounded sides are
// +-infinity.
template <int D>
struct Bounds {
  Vec<D> lo, hi;
};

template <int D>
[[nodiscard]] constexpr Bounds<D> unbounded() {
  Bounds<D> b;
  for (int d = 0; d < D; ++d) {
    b.lo[d] = -std::numeric_limits<double>::infinity();
    b.hi[d] = std::numeric_limits<double>::infinity();
  }
  return b;
}

template <int D>
[[nodiscard]] constexpr Bounds<D> intersection(const Bounds<D>& a, const Bounds<D>& b) {
  Bounds<D> r;
  for (int d = 0; d < D; ++d) {
    r.lo[d] = a.lo[d] > b.lo[d] ? a.lo[d] : b.lo[d];
    r.hi[d] = a.hi[d] < b.hi[d] ? a.hi[d] : b.hi[d];
  }
  return r;
}

// True when the box has no volume (lo >= hi on some axis).
template <int D>
[[nodiscard]] constexpr bool is_empty(const Bounds<D>& b) {
  for (int d = 0; d < D; ++d)
    if (!(b.lo[d] < b.hi[d])) return true;
  return false;
}

template <int D>
[[nodiscard]] inline bool is_finite(const Bounds<D>& b) {
  for (int d = 0; d < D; ++d)
    if (!std::isfinite(b.lo[d]) || !std::isfinite(b.hi[d])) return false;
  return true;
}

// True when `inner` lies within `outer`.
template <int D>
[[nodiscard]] constexpr bool encloses(const Bounds<D>& outer, const Bounds<D>& inner) {
  for (int d = 0; d < D; ++d)
    if (inner.lo[d] < outer.lo[d] || inner.hi[d] > outer.hi[d]) return false;
  return true;
}

template <int D>
class Shape {
 public:
  virtual ~Shape() = default;
  [[nodiscard]] virtual bool contains(const Vec<D>& r) const = 0;
  [[nodiscard]] virtual Bounds<D> bounds() const = 0;
  // The volume (area in 2D) of shape ∩ clip when it has a closed form; nullopt otherwise, and
  // shape_volume estimates it.
  [[nodiscard]] virtual std::optional<double> exact_volume(const Bounds<D>& clip) const {
    (void)clip;
    return std::nullopt;
  }
};

// lo <= r < hi: a rectangle in 2D, a box in 3D.
template <int D>
class Block final : public Shape<D> {
 public:
  Block(const Vec<D>& lo, const Vec<D>& hi);
  [[nodiscard]] bool contains(const Vec<D>& r) const override;
  [[nodiscard]] Bounds<D> bounds() const override { return {lo_, hi_}; }
  [[nodiscard]] std::optional<double> exact_volume(const Bounds<D>& clip) const override;

 private:
  Vec<D> lo_, hi_;
};

// |r - c| < R: a disc in 2D, a sphere in 3D.
template <int D>
class Ball final : public Shape<D> {
 public:
  Ball(const Vec<D>& center, double radius);
  [[nodiscard]] bool contains(const Vec<D>& r) const override;
  [[nodiscard]] Bounds<D> bounds() const override;
  [[nodiscard]] std::optional<double> exact_volume(const Bounds<D>& clip) const override;

 private:
  Vec<D> center_;
  double radius_;
};

// R_in <= |r - c| < R, in 2D.
class Ring final : public Shape<2> {
 public:
  Ring(const Vec<2>& center, double inner_radius, double radius);
  [[nodiscard]] bool contains(const Vec<2>& r) const override;
  [[nodiscard]] Bounds<2> bounds() const override;
  [[nodiscard]] std::optional<double> exact_volume(const Bounds<2>& clip) const override;

 private:
  Vec<2> center_;
  double inner_radius_, radius_;
};

// A simple polygon in 2D, vertices in order (either orientation), the last joined to the first.
class Polygon final : public Shape<2> {
 public:
  explicit Polygon(std::vector<Vec<2>> vertices);
  [[nodiscard]] bool contains(const Vec<2>& r) const override;
  [[nodiscard]] Bounds<2> bounds() const override;
  [[nodiscard]] std::optional<double> exact_volume(const Bounds<2>& clip) const override;
  // Shoelace formula: positive for counter-clockwise vertices.
  [[nodiscard]] static double signed_area(const std::vector<Vec<2>>& vertices);

 private:
  std::vector<Vec<2>> vertices_;
  Bounds<2> bounds_;
};

// (r - p) . n <= 0. Its bounds are finite only on the side an axis-aligned normal faces.
template <int D>
class HalfSpace final : public Shape<D> {
 public:
  HalfSpace(const Vec<D>& point, const Vec<D>& normal);
  [[nodiscard]] bool contains(const Vec<D>& r) const override;
  [[nodiscard]] Bounds<D> bounds() const override;
  // Exact when the normal is axis-aligned (the clipped half-space is a block).
  [[nodiscard]] std::optional<double> exact_volume(const Bounds<D>& clip) const override;

 private:
  Vec<D> point_, normal_;
  int axis_ = -1;  // the axis of an axis-aligned normal, else -1
};

// Points in any part.
template <int D>
class ShapeUnion final : public Shape<D> {
 public:
  explicit ShapeUnion(std::vector<std::unique_ptr<Shape<D>>> parts);
  [[nodiscard]] bool contains(const Vec<D>& r) const override;
  [[nodiscard]] Bounds<D> bounds() const override;

 private:
  std::vector<std::unique_ptr<Shape<D>>> parts_;
};

// Points in the first part and in none of the others.
template <int D>
class ShapeDifference final : public Shape<D> {
 public:
  explicit ShapeDifference(std::vector<std::unique_ptr<Shape<D>>> parts);
  [[nodiscard]] bool contains(const Vec<D>& r) const override;
  [[nodiscard]] Bounds<D> bounds() const override { return parts_.front()->bounds(); }

 private:
  std::vector<std::unique_ptr<Shape<D>>> parts_;
};

// The shape a scenario describes (types: rectangle, box, disc, sphere, ring, polygon,
// half-space, union, difference). Throws InputError at the offending key when the spec does
// not make a shape in D dimensions: a rectangle in 3D, a zero normal, a self-intersecting
// polygon, a ring whose inner radius is not below its radius, ...
template <int D>
[[nodiscard]] std::unique_ptr<Shape<D>> make_shape(const ShapeSpec& spec);

// Volume (area in 2D) of shape ∩ clip: exact where Shape::exact_volume knows it, otherwise a
// deterministic estimate by stratified sampling, one point in each cell of a grid over the
// bounds of shape ∩ clip (about 1e6 cells in 2D, 2e6 in 3D; relative error ~1e-5 to 1e-4 for
// shapes that fill a good part of their bounds). Infinite when shape ∩ clip is unbounded.
template <int D>
[[nodiscard]] double shape_volume(const Shape<D>& shape, const Bounds<D>& clip);

}  // namespace macromd
