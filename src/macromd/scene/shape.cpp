#include "macromd/scene/shape.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>

#include "macromd/core/error.hpp"
#include "macromd/core/random.hpp"
#include "macromd/scene/shape_spec.hpp"

namespace macromd {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::uint64_t kVolumeSeed = 0x766f6c756d65;  // "volume": fixed, so estimates repeat

template <int D>
double block_volume(const Bounds<D>& b) {
  if (is_empty(b)) return 0.0;
  double v = 1.0;
  for (int d = 0; d < D; ++d) v *= b.hi[d] - b.lo[d];
  return v;
}

// Volume of a D-ball of radius r.
template <int D>
double ball_volume(double r) {
  return D == 2 ? std::numbers::pi * r * r : 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

template <int D>
Bounds<D> cube_around(const Vec<D>& c, double r) {
  Bounds<D> b;
  for (int d = 0; d < D; ++d) {
    b.lo[d] = c[d] - r;
    b.hi[d] = c[d] + r;
  }
  return b;
}

// The closed-form volume `whole` of a shape with bounds `b`, when clipping does not cut it.
template <int D>
std::optional<double> unless_cut(const Bounds<D>& b, const Bounds<D>& clip, double whole) {
  if (encloses(clip, b)) return whole;
  if (is_empty(intersection(b, clip))) return 0.0;
  return std::nullopt;
}

// Orientation of c relative to the line a -> b: > 0 left (counter-clockwise), < 0 right.
double orient(const Vec<2>& a, const Vec<2>& b, const Vec<2>& c) {
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

// For c collinear with a-b: whether it lies on the closed segment.
bool within(const Vec<2>& a, const Vec<2>& b, const Vec<2>& c) {
  return std::min(a[0], b[0]) <= c[0] && c[0] <= std::max(a[0], b[0]) &&
         std::min(a[1], b[1]) <= c[1] && c[1] <= std::max(a[1], b[1]);
}

// Whether closed segments p1-p2 and p3-p4 share a point.
bool segments_meet(const Vec<2>& p1, const Vec<2>& p2, const Vec<2>& p3, const Vec<2>& p4) {
  const double d1 = orient(p3, p4, p1), d2 = orient(p3, p4, p2);
  const double d3 = orient(p1, p2, p3), d4 = orient(p1, p2, p4);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return true;
  return (d1 == 0 && within(p3, p4, p1)) || (d2 == 0 && within(p3, p4, p2)) ||
         (d3 == 0 && within(p1, p2, p3)) || (d4 == 0 && within(p1, p2, p4));
}

std::string point_text(const std::vector<double>& v) {
  return fmt::format("[{}]", fmt::join(v, ", "));
}

template <int D>
Vec<D> to_vec(const std::vector<double>& values, const ShapeSpec& spec, const std::string& key) {
  if (values.size() != static_cast<std::size_t>(D))
    throw InputError(fmt::format("{} '{}' needs {} components in {}D, got {}", spec.type, key, D, D,
                                 values.size()),
                     spec.origin.of(key));
  Vec<D> v;
  for (int d = 0; d < D; ++d) {
    if (!std::isfinite(values[d]))
      throw InputError(
          fmt::format("{} '{}' must be finite, got {}", spec.type, key, point_text(values)),
          spec.origin.of(key));
    v[d] = values[d];
  }
  return v;
}

double positive(double value, const ShapeSpec& spec, const std::string& key) {
  if (!(value > 0.0) || !std::isfinite(value))
    throw InputError(fmt::format("{} '{}' must be positive, got {}", spec.type, key, value),
                     spec.origin.of(key));
  return value;
}

// A shape type that exists in the other dimension only.
[[noreturn]] void wrong_dimension(const ShapeSpec& spec, int dim, const std::string& instead) {
  throw InputError(fmt::format("shape '{}' does not exist in {}D", spec.type, dim),
                   spec.origin.of("type"), instead);
}

std::unique_ptr<Polygon> make_polygon(const ShapeSpec& spec) {
  const auto& in = spec.vertices;
  const SourcePosition where = spec.origin.of("vertices");
  if (in.size() < 3)
    throw InputError(fmt::format("polygon needs at least 3 vertices, got {}", in.size()), where);
  std::vector<Vec<2>> v;
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (in[i].size() != 2 || !std::isfinite(in[i][0]) || !std::isfinite(in[i][1]))
      throw InputError(
          fmt::format("polygon vertex {} must be two finite numbers, got {}", i, point_text(in[i])),
          where);
    v.push_back({{in[i][0], in[i][1]}});
  }
  const std::size_t n = v.size();
  for (std::size_t i = 0; i < n; ++i)
    if (v[i] == v[(i + 1) % n])
      throw InputError(fmt::format("polygon vertices {} and {} coincide", i, (i + 1) % n), where);
  // Simple: edges that do not share a vertex must not meet.
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through the closing edge
      if (segments_meet(v[i], v[i + 1], v[j], v[(j + 1) % n]))
        throw InputError(fmt::format("polygon edges {}-{} and {}-{} cross or touch: the polygon "
                                     "must be simple",
                                     i, i + 1, j, (j + 1) % n),
                         where, "list the vertices in order around the boundary");
    }
  if (Polygon::signed_area(v) == 0.0) throw InputError("polygon has zero area", where);
  return std::make_unique<Polygon>(std::move(v));
}

template <int D>
std::vector<std::unique_ptr<Shape<D>>> make_parts(const ShapeSpec& spec) {
  if (spec.parts.empty())
    throw InputError(fmt::format("{} needs at least one part", spec.type), spec.origin.of("parts"));
  std::vector<std::unique_ptr<Shape<D>>> parts;
  for (const ShapeSpec& part : spec.parts) parts.push_back(make_shape<D>(part));
  return parts;
}

}  // namespace

// ---- Block ----------------------------------------------------------------------------------

template <int D>
Block<D>::Block(const Vec<D>& lo, const Vec<D>& hi) : lo_(lo), hi_(hi) {
  for (int d = 0; d < D; ++d) assert(lo[d] < hi[d]);
}

template <int D>
bool Block<D>::contains(const Vec<D>& r) const {
  for (int d = 0; d < D; ++d)
    if (!(lo_[d] <= r[d] && r[d] < hi_[d])) return false;
  return true;
}

template <int D>
std::optional<double> Block<D>::exact_volume(const Bounds<D>& clip) const {
  return block_volume(intersection(bounds(), clip));
}

// ---- Ball -----------------------------------------------------------------------------------

template <int D>
Ball<D>::Ball(const Vec<D>& center, double radius) : center_(center), radius_(radius) {
  assert(radius > 0.0);
}

template <int D>
bool Ball<D>::contains(const Vec<D>& r) const {
  const Vec<D> d = r - center_;
  return dot(d, d) < radius_ * radius_;
}

template <int D>
Bounds<D> Ball<D>::bounds() const {
  return cube_around(center_, radius_);
}

template <int D>
std::optional<double> Ball<D>::exact_volume(const Bounds<D>& clip) const {
  return unless_cut(bounds(), clip, ball_volume<D>(radius_));
}

// ---- Ring -----------------------------------------------------------------------------------

Ring::Ring(const Vec<2>& center, double inner_radius, double radius)
    : center_(center), inner_radius_(inner_radius), radius_(radius) {
  assert(0.0 <= inner_radius && inner_radius < radius);
}

bool Ring::contains(const Vec<2>& r) const {
  const Vec<2> d = r - center_;
  const double r2 = dot(d, d);
  return inner_radius_ * inner_radius_ <= r2 && r2 < radius_ * radius_;
}

Bounds<2> Ring::bounds() const { return cube_around(center_, radius_); }

std::optional<double> Ring::exact_volume(const Bounds<2>& clip) const {
  return unless_cut(bounds(), clip, ball_volume<2>(radius_) - ball_volume<2>(inner_radius_));
}

// ---- Polygon --------------------------------------------------------------------------------

Polygon::Polygon(std::vector<Vec<2>> vertices) : vertices_(std::move(vertices)) {
  assert(vertices_.size() >= 3);
  bounds_.lo = bounds_.hi = vertices_.front();
  for (const Vec<2>& v : vertices_)
    for (int d = 0; d < 2; ++d) {
      bounds_.lo[d] = std::min(bounds_.lo[d], v[d]);
      bounds_.hi[d] = std::max(bounds_.hi[d], v[d]);
    }
}

// Even-odd rule: count the edges crossed by the ray from r towards +x. An edge counts when it
// spans r.y half-open (one end above r.y, the other at or below) and crosses the ray strictly
// right of r. The crossing x is computed from the lower end of the edge whatever the polygon's
// orientation, so that two polygons sharing an edge agree bitwise on which side a point is.
bool Polygon::contains(const Vec<2>& r) const {
  bool inside = false;
  const std::size_t n = vertices_.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec<2>* a = &vertices_[i];
    const Vec<2>* b = &vertices_[j];
    if (((*a)[1] > r[1]) == ((*b)[1] > r[1])) continue;
    if ((*a)[1] > (*b)[1]) std::swap(a, b);
    const double x = (*a)[0] + (r[1] - (*a)[1]) * ((*b)[0] - (*a)[0]) / ((*b)[1] - (*a)[1]);
    if (r[0] < x) inside = !inside;
  }
  return inside;
}

Bounds<2> Polygon::bounds() const { return bounds_; }

std::optional<double> Polygon::exact_volume(const Bounds<2>& clip) const {
  return unless_cut(bounds_, clip, std::abs(signed_area(vertices_)));
}

double Polygon::signed_area(const std::vector<Vec<2>>& vertices) {
  double twice = 0.0;
  const std::size_t n = vertices.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++)
    twice += vertices[j][0] * vertices[i][1] - vertices[i][0] * vertices[j][1];
  return 0.5 * twice;
}

// ---- HalfSpace ------------------------------------------------------------------------------

template <int D>
HalfSpace<D>::HalfSpace(const Vec<D>& point, const Vec<D>& normal)
    : point_(point), normal_(normal) {
  int nonzero = 0;
  for (int d = 0; d < D; ++d)
    if (normal[d] != 0.0) {
      ++nonzero;
      axis_ = d;
    }
  assert(nonzero > 0);
  if (nonzero != 1) axis_ = -1;
}

template <int D>
bool HalfSpace<D>::contains(const Vec<D>& r) const {
  return dot(r - point_, normal_) <= 0.0;
}

template <int D>
Bounds<D> HalfSpace<D>::bounds() const {
  Bounds<D> b = unbounded<D>();
  if (axis_ >= 0) {
    if (normal_[axis_] > 0.0)
      b.hi[axis_] = point_[axis_];
    else
      b.lo[axis_] = point_[axis_];
  }
  return b;
}

template <int D>
std::optional<double> HalfSpace<D>::exact_volume(const Bounds<D>& clip) const {
  if (axis_ < 0) return std::nullopt;
  const Bounds<D> b = intersection(bounds(), clip);
  if (is_empty(b)) return 0.0;
  return is_finite(b) ? block_volume(b) : kInf;
}

// ---- Union and difference -------------------------------------------------------------------

template <int D>
ShapeUnion<D>::ShapeUnion(std::vector<std::unique_ptr<Shape<D>>> parts) : parts_(std::move(parts)) {
  assert(!parts_.empty());
}

template <int D>
bool ShapeUnion<D>::contains(const Vec<D>& r) const {
  return std::any_of(parts_.begin(), parts_.end(), [&](const auto& p) { return p->contains(r); });
}

template <int D>
Bounds<D> ShapeUnion<D>::bounds() const {
  Bounds<D> b = parts_.front()->bounds();
  for (const auto& p : parts_) {
    const Bounds<D> pb = p->bounds();
    for (int d = 0; d < D; ++d) {
      b.lo[d] = std::min(b.lo[d], pb.lo[d]);
      b.hi[d] = std::max(b.hi[d], pb.hi[d]);
    }
  }
  return b;
}

template <int D>
ShapeDifference<D>::ShapeDifference(std::vector<std::unique_ptr<Shape<D>>> parts)
    : parts_(std::move(parts)) {
  assert(!parts_.empty());
}

template <int D>
bool ShapeDifference<D>::contains(const Vec<D>& r) const {
  if (!parts_.front()->contains(r)) return false;
  return std::none_of(parts_.begin() + 1, parts_.end(),
                      [&](const auto& p) { return p->contains(r); });
}

// ---- From a scenario ------------------------------------------------------------------------

template <int D>
std::unique_ptr<Shape<D>> make_shape(const ShapeSpec& spec) {
  const std::string& type = spec.type;
  if (type == "rectangle" || type == "box") {
    if (type == "rectangle" && D != 2) wrong_dimension(spec, D, "a 3D block is a 'box'");
    if (type == "box" && D != 3) wrong_dimension(spec, D, "a 2D block is a 'rectangle'");
    const Vec<D> lo = to_vec<D>(spec.lo, spec, "lo");
    const Vec<D> hi = to_vec<D>(spec.hi, spec, "hi");
    for (int d = 0; d < D; ++d)
      if (!(lo[d] < hi[d]))
        throw InputError(
            fmt::format("{} needs lo < hi on every axis, but on {} lo = {} and hi = {}", type,
                        kAxisName[d], lo[d], hi[d]),
            spec.origin.of("hi"));
    return std::make_unique<Block<D>>(lo, hi);
  }
  if (type == "disc" || type == "sphere") {
    if (type == "disc" && D != 2) wrong_dimension(spec, D, "use 'sphere' in 3D");
    if (type == "sphere" && D != 3) wrong_dimension(spec, D, "use 'disc' in 2D");
    return std::make_unique<Ball<D>>(to_vec<D>(spec.center, spec, "center"),
                                     positive(spec.radius, spec, "radius"));
  }
  if (type == "ring") {
    if constexpr (D == 2) {
      const double radius = positive(spec.radius, spec, "radius");
      if (!(spec.inner_radius >= 0.0 && spec.inner_radius < radius))
        throw InputError(fmt::format("ring needs 0 <= inner_radius < radius, got inner_radius = "
                                     "{} and radius = {}",
                                     spec.inner_radius, radius),
                         spec.origin.of("inner_radius"));
      return std::make_unique<Ring>(to_vec<2>(spec.center, spec, "center"), spec.inner_radius,
                                    radius);
    } else {
      wrong_dimension(spec, D, "use a 'difference' of two spheres for a shell");
    }
  }
  if (type == "polygon") {
    if constexpr (D == 2)
      return make_polygon(spec);
    else
      wrong_dimension(spec, D,
                      "polygons are 2D; build 3D bodies from boxes, spheres and "
                      "half-spaces");
  }
  if (type == "half-space") {
    const Vec<D> point = to_vec<D>(spec.point, spec, "point");
    const Vec<D> normal = to_vec<D>(spec.normal, spec, "normal");
    if (dot(normal, normal) == 0.0)
      throw InputError("half-space normal must not be zero", spec.origin.of("normal"),
                       "the normal points out of the half-space: {x : (x - point) . normal <= 0}");
    return std::make_unique<HalfSpace<D>>(point, normal);
  }
  if (type == "union") return std::make_unique<ShapeUnion<D>>(make_parts<D>(spec));
  if (type == "difference") return std::make_unique<ShapeDifference<D>>(make_parts<D>(spec));
  throw InputError(fmt::format("unknown shape type '{}'", type), spec.origin.of("type"),
                   "rectangle, box, disc, sphere, ring, polygon, half-space, union or difference");
}

// ---- Volume ---------------------------------------------------------------------------------

template <int D>
double shape_volume(const Shape<D>& shape, const Bounds<D>& clip) {
  const Bounds<D> region = intersection(shape.bounds(), clip);
  if (is_empty(region)) return 0.0;
  if (const auto v = shape.exact_volume(clip)) return *v;
  if (!is_finite(region)) return kInf;
  // Stratified (jittered) sampling: one point per cell of a grid of near-cubic cells, about
  // kCells of them, at a random place in its cell drawn from a fixed key. Unbiased, unlike a
  // midpoint grid, whose error is of the order of one cell layer along faces aligned with the
  // grid (a half-space's diagonal); the statistical error is ~ h^((D+1)/2) x surface.
  const CounterRandom random(kVolumeSeed);
  constexpr double kCells = D == 2 ? 1 << 20 : 1 << 21;
  const double h = std::pow(block_volume(region) / kCells, 1.0 / D);
  std::array<std::int64_t, D> n;
  Vec<D> step;
  for (int d = 0; d < D; ++d) {
    const double length = region.hi[d] - region.lo[d];
    n[d] = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(length / h)));
    step[d] = length / static_cast<double>(n[d]);
  }
  std::int64_t inside = 0;
  std::array<std::int64_t, D> k{};
  for (std::uint64_t cell = 0;; ++cell) {
    const auto u = random.uniform(cell, 0, RandomPurpose::kRandomPlacement);
    Vec<D> r;
    for (int d = 0; d < D; ++d)
      r[d] = region.lo[d] + (static_cast<double>(k[d]) + 1.0 - u[d]) * step[d];
    inside += shape.contains(r) ? 1 : 0;
    int d = 0;  // odometer, lowest axis fastest
    while (d < D && ++k[d] == n[d]) k[d++] = 0;
    if (d == D) break;
  }
  double cell_volume = 1.0;
  for (int d = 0; d < D; ++d) cell_volume *= step[d];
  return static_cast<double>(inside) * cell_volume;
}

template class Block<2>;
template class Block<3>;
template class Ball<2>;
template class Ball<3>;
template class HalfSpace<2>;
template class HalfSpace<3>;
template class ShapeUnion<2>;
template class ShapeUnion<3>;
template class ShapeDifference<2>;
template class ShapeDifference<3>;
template std::unique_ptr<Shape<2>> make_shape<2>(const ShapeSpec&);
template std::unique_ptr<Shape<3>> make_shape<3>(const ShapeSpec&);
template double shape_volume<2>(const Shape<2>&, const Bounds<2>&);
template double shape_volume<3>(const Shape<3>&, const Bounds<3>&);

}  // namespace macromd
