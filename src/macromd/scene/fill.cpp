#include "macromd/scene/fill.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <unordered_map>

#include "macromd/core/error.hpp"
#include "macromd/core/random.hpp"
#include "macromd/scene/lattice.hpp"
#include "macromd/scene/shape_spec.hpp"

namespace macromd {
namespace {

std::optional<LatticeKind> crystal_kind(const std::string& type) {
  if (type == "hex") return LatticeKind::kHex;
  if (type == "square") return LatticeKind::kSquare;
  if (type == "sc") return LatticeKind::kSimpleCubic;
  if (type == "bcc") return LatticeKind::kBcc;
  if (type == "fcc") return LatticeKind::kFcc;
  return std::nullopt;
}

bool planar(LatticeKind kind) { return kind == LatticeKind::kHex || kind == LatticeKind::kSquare; }

// Lattice constant a from the nearest-neighbour distance s: the nearest neighbours are along
// the cell edge (square, sc), at (a/2, sqrt3 a/2) (hex), along the body diagonal at sqrt3 a/2
// (bcc) and along the face diagonal at a/sqrt2 (fcc).
double constant_for_spacing(LatticeKind kind, double s) {
  switch (kind) {
    case LatticeKind::kSquare:
    case LatticeKind::kHex:
    case LatticeKind::kSimpleCubic:
      return s;
    case LatticeKind::kBcc:
      return 2.0 * s / std::sqrt(3.0);
    case LatticeKind::kFcc:
      return std::sqrt(2.0) * s;
  }
  return s;
}

void check_positive(double value, const LatticeSpec& lattice, const std::string& key) {
  if (!(value > 0.0) || !std::isfinite(value))
    throw InputError(fmt::format("lattice {} must be positive, got {}", key, value),
                     lattice.origin.of(key));
}

template <int D>
void require_bounded(const Bounds<D>& region, const LatticeSpec& lattice) {
  if (!is_finite(region))
    throw InputError("cannot fill an unbounded region", lattice.origin.table,
                     "bound the shape or the box on every axis");
}

template <int D>
std::vector<Vec<D>> fill_crystal(const Shape<D>& shape, const LatticeSpec& spec, LatticeKind kind,
                                 const Bounds<D>& clip, const Bounds<D>& region) {
  Lattice<D> lattice;
  lattice.kind = kind;
  if (spec.spacing) {
    lattice.a = constant_for_spacing(kind, *spec.spacing);
  } else if (spec.density) {
    lattice = Lattice<D>::with_density(kind, *spec.density);
  } else {
    const double volume = shape_volume(shape, clip);
    if (!(volume > 0.0))
      throw InputError(fmt::format("lattice count = {}, but the shape has no volume inside the box",
                                   *spec.count),
                       spec.origin.of("count"));
    if (!std::isfinite(volume))
      throw InputError(fmt::format("lattice count = {} needs a bounded shape", *spec.count),
                       spec.origin.of("count"), "use spacing or density for an unbounded shape");
    lattice = Lattice<D>::with_density(kind, static_cast<double>(*spec.count) / volume);
  }
  lattice.rows_along_y = spec.rows == "y";
  if (is_empty(region)) return {};
  require_bounded(region, spec);

  Vec<D> origin = region.lo;
  if (!spec.origin_point.empty()) {
    if (spec.origin_point.size() != static_cast<std::size_t>(D))
      throw InputError(fmt::format("lattice origin needs {} components in {}D, got {}", D, D,
                                   spec.origin_point.size()),
                       spec.origin.of("origin"));
    for (int d = 0; d < D; ++d) origin[d] = spec.origin_point[d];
  }

  // A block is its own bounds: Lattice::points gives its points with the box's rule on every
  // face, round-off tolerance included.
  if (dynamic_cast<const Block<D>*>(&shape) != nullptr)
    return lattice.points(region.lo, region.hi, origin);

  // Other shapes: generate one cell beyond their bounds so that points on a closed bound (a
  // half-space's plane) are not lost to Lattice::points' half-open range; the box faces keep
  // that range and its tolerance.
  const Vec<D> cell = lattice.cell();
  Vec<D> lo, hi;
  for (int d = 0; d < D; ++d) {
    lo[d] = std::max(clip.lo[d], region.lo[d] - cell[d]);
    hi[d] = std::min(clip.hi[d], region.hi[d] + cell[d]);
  }
  std::vector<Vec<D>> out;
  for (const Vec<D>& p : lattice.points(lo, hi, origin))
    if (shape.contains(p)) out.push_back(p);
  return out;
}

// Cells of side >= min_distance, so that any accepted point closer than min_distance to a
// candidate lies in the candidate's cell or one of its neighbours.
template <int D>
class CellHash {
 public:
  CellHash(const Vec<D>& lo, double side) : lo_(lo), side_(side) {}

  [[nodiscard]] bool has_point_closer_than(const Vec<D>& r, double distance,
                                           const std::vector<Vec<D>>& points) const {
    const Key c = key(r);
    Key k;
    std::array<int, D> offset;
    offset.fill(-1);
    while (true) {
      for (int d = 0; d < D; ++d) k[d] = c[d] + offset[d];
      if (const auto it = cells_.find(k); it != cells_.end())
        for (const std::size_t i : it->second) {
          const Vec<D> delta = points[i] - r;
          if (dot(delta, delta) < distance * distance) return true;
        }
      int d = 0;
      while (d < D && ++offset[d] > 1) offset[d++] = -1;
      if (d == D) return false;
    }
  }

  void insert(const Vec<D>& r, std::size_t index) { cells_[key(r)].push_back(index); }

 private:
  using Key = std::array<std::int64_t, D>;
  struct KeyHash {
    std::size_t operator()(const Key& k) const {
      std::uint64_t h = 0x9e3779b97f4a7c15ULL;
      for (const std::int64_t v : k)
        h = (h ^ static_cast<std::uint64_t>(v)) * 0xff51afd7ed558ccdULL;
      return static_cast<std::size_t>(h ^ (h >> 32));
    }
  };

  [[nodiscard]] Key key(const Vec<D>& r) const {
    Key k;
    for (int d = 0; d < D; ++d)
      k[d] = static_cast<std::int64_t>(std::floor((r[d] - lo_[d]) / side_));
    return k;
  }

  Vec<D> lo_;
  double side_;
  std::unordered_map<Key, std::vector<std::size_t>, KeyHash> cells_;
};

// Whether r, or one of its images across the periodic faces it is near, has an accepted
// point within `distance`.
template <int D>
bool too_close(const CellHash<D>& cells, const Vec<D>& r, double distance,
               const std::vector<Vec<D>>& points, const Bounds<D>& clip,
               const std::array<bool, D>& periodic) {
  // Image shifts per axis: none, or one box length towards the far face when r is near a face.
  std::array<double, D> shift{};
  for (int d = 0; d < D; ++d) {
    const double length = clip.hi[d] - clip.lo[d];
    if (!periodic[d] || !std::isfinite(length)) continue;
    if (r[d] - clip.lo[d] < distance) shift[d] = length;
    if (clip.hi[d] - r[d] < distance) shift[d] = -length;
  }
  for (int code = 0; code < (1 << D); ++code) {
    Vec<D> image = r;
    bool used = true;
    for (int d = 0; d < D; ++d)
      if (code & (1 << d)) {
        used = used && shift[d] != 0.0;
        image[d] += shift[d];
      }
    if (used && cells.has_point_closer_than(image, distance, points)) return true;
  }
  return false;
}

template <int D>
std::vector<Vec<D>> fill_random(const Shape<D>& shape, const LatticeSpec& spec,
                                const Bounds<D>& clip, const Bounds<D>& region, std::uint64_t seed,
                                std::uint64_t stream, const std::array<bool, D>& periodic) {
  const double min_distance = spec.min_distance;
  if (!(min_distance >= 0.0) || !std::isfinite(min_distance))
    throw InputError(fmt::format("lattice min_distance must be >= 0, got {}", min_distance),
                     spec.origin.of("min_distance"));
  std::int64_t count = 0;
  if (spec.count) {
    count = *spec.count;
  } else {
    const double volume = shape_volume(shape, clip);
    if (!std::isfinite(volume))
      throw InputError("a random fill by density needs a bounded shape", spec.origin.of("density"),
                       "use count, or bound the shape");
    count = std::llround(*spec.density * volume);
  }
  if (count == 0) return {};

  const std::string what =
      spec.count ? fmt::format("count = {}", count)
                 : fmt::format("count = {} (density {} x volume)", count, *spec.density);
  const SourcePosition where = spec.origin.of(spec.count ? "count" : "density");
  const std::string hint = "lower the count or min_distance, or enlarge the shape";
  if (is_empty(region))
    throw InputError(fmt::format("cannot place {} random points: the shape has no volume inside "
                                 "the box",
                                 what),
                     where, hint);
  require_bounded(region, spec);

  Vec<D> extent = region.hi - region.lo;
  double longest = 0.0;
  for (int d = 0; d < D; ++d) longest = std::max(longest, extent[d]);
  // A floor on the cell side keeps cell indices within range for a tiny min_distance.
  CellHash<D> cells(region.lo, std::max(min_distance, 1e-9 * longest));

  const CounterRandom random(seed);
  const std::int64_t max_attempts = kMaxBaseAttempts + kMaxAttemptsPerPoint * count;
  std::vector<Vec<D>> out;
  out.reserve(static_cast<std::size_t>(count));
  for (std::int64_t attempt = 0; attempt < max_attempts; ++attempt) {
    const auto u = random.uniform(stream, static_cast<std::uint64_t>(attempt),
                                  RandomPurpose::kRandomPlacement);
    Vec<D> r;
    bool inside = true;
    for (int d = 0; d < D; ++d) {
      r[d] = region.lo[d] + (1.0 - u[d]) * extent[d];  // u in (0, 1]: r in [lo, hi]
      inside = inside && clip.lo[d] <= r[d] && r[d] < clip.hi[d];
    }
    if (!inside || !shape.contains(r)) continue;
    if (min_distance > 0.0 && too_close<D>(cells, r, min_distance, out, clip, periodic)) continue;
    cells.insert(r, out.size());
    out.push_back(r);
    if (static_cast<std::int64_t>(out.size()) == count) return out;
  }
  throw InputError(fmt::format("cannot place {} random points at min_distance {}: the shape is "
                               "too small (placed {} in {} attempts)",
                               what, min_distance, out.size(), max_attempts),
                   where, hint);
}

}  // namespace

template <int D>
std::vector<Vec<D>> fill_shape(const Shape<D>& shape, const LatticeSpec& lattice,
                               const Bounds<D>& clip, std::uint64_t seed, std::uint64_t stream,
                               const std::type_identity_t<std::array<bool, D>>& periodic) {
  const bool random = lattice.type == "random";
  const auto kind = crystal_kind(lattice.type);
  if (!random && !kind)
    throw InputError(fmt::format("unknown lattice type '{}'", lattice.type),
                     lattice.origin.of("type"),
                     D == 2 ? "use hex, square or random" : "use fcc, bcc, sc or random");
  if (kind && planar(*kind) != (D == 2))
    throw InputError(fmt::format("lattice '{}' does not exist in {}D", lattice.type, D),
                     lattice.origin.of("type"),
                     D == 2 ? "use hex, square or random" : "use fcc, bcc, sc or random");

  const int given = (lattice.spacing ? 1 : 0) + (lattice.density ? 1 : 0) + (lattice.count ? 1 : 0);
  if (given != 1)
    throw InputError(
        fmt::format("lattice needs exactly one of spacing, density or count, got {}", given),
        lattice.origin.table);
  if (lattice.spacing) check_positive(*lattice.spacing, lattice, "spacing");
  if (lattice.density) check_positive(*lattice.density, lattice, "density");
  if (lattice.count && *lattice.count <= 0)
    throw InputError(fmt::format("lattice count must be positive, got {}", *lattice.count),
                     lattice.origin.of("count"));
  if (random && lattice.spacing)
    throw InputError("a random fill takes density or count, not spacing",
                     lattice.origin.of("spacing"), "min_distance sets the closest allowed pair");

  const Bounds<D> region = intersection(shape.bounds(), clip);
  if (random) return fill_random<D>(shape, lattice, clip, region, seed, stream, periodic);
  return fill_crystal(shape, lattice, *kind, clip, region);
}

template <int D>
double estimate_fill_count(const Shape<D>& shape, const LatticeSpec& lattice,
                           const Bounds<D>& clip) {
  if (lattice.count) return static_cast<double>(std::max<std::int64_t>(*lattice.count, 0));
  double density = 0.0;
  const auto kind = crystal_kind(lattice.type);
  if (lattice.density) {
    density = *lattice.density;
  } else if (lattice.spacing && kind && planar(*kind) == (D == 2) && *lattice.spacing > 0.0) {
    Lattice<D> l;
    l.kind = *kind;
    l.a = constant_for_spacing(*kind, *lattice.spacing);
    density = l.density();
  }
  if (!(density > 0.0)) return 0.0;
  const Bounds<D> region = intersection(shape.bounds(), clip);
  if (is_empty(region)) return 0.0;
  if (!is_finite(region)) return std::numeric_limits<double>::infinity();
  return density * shape_volume(shape, clip);
}

template std::vector<Vec<2>> fill_shape<2>(const Shape<2>&, const LatticeSpec&, const Bounds<2>&,
                                           std::uint64_t, std::uint64_t,
                                           const std::array<bool, 2>&);
template std::vector<Vec<3>> fill_shape<3>(const Shape<3>&, const LatticeSpec&, const Bounds<3>&,
                                           std::uint64_t, std::uint64_t,
                                           const std::array<bool, 3>&);
template double estimate_fill_count<2>(const Shape<2>&, const LatticeSpec&, const Bounds<2>&);
template double estimate_fill_count<3>(const Shape<3>&, const LatticeSpec&, const Bounds<3>&);
}  // namespace macromd
