#include "macromd/scene/bonds.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>

namespace macromd {
namespace {

// Particles [first, last) hashed into cells at least `cell` wide; periodic axes are cut into
// a whole number of cells and wrap. Visiting the 3^D cells around a point finds every particle
// closer than `cell` (by nearest image).
template <int D>
class CellHash {
 public:
  using Key = std::array<std::int64_t, D>;

  CellHash(const Particles<D>& p, std::size_t first, std::size_t last, const Box<D>& box,
           double cell)
      : p_(p), box_(box) {
    for (int d = 0; d < D; ++d) {
      if (box.periodic(d)) {
        count_[d] = std::max<std::int64_t>(1, static_cast<std::int64_t>(box.length(d) / cell));
        width_[d] = box.length(d) / static_cast<double>(count_[d]);
      } else {
        count_[d] = 0;  // unbounded
        width_[d] = cell;
      }
    }
    for (std::size_t i = first; i < last; ++i) cells_[key_of(i)].push_back(i);
  }

  // Calls visit(j) for every particle j in the cells around particle i, each once.
  template <class Visit>
  void around(std::size_t i, Visit&& visit) const {
    const Key centre = key_of(i);
    std::array<std::vector<std::int64_t>, D> axis;
    for (int d = 0; d < D; ++d) {
      for (std::int64_t o = -1; o <= 1; ++o) {
        std::int64_t k = centre[d] + o;
        if (count_[d] > 0) k = ((k % count_[d]) + count_[d]) % count_[d];
        if (std::find(axis[d].begin(), axis[d].end(), k) == axis[d].end()) axis[d].push_back(k);
      }
    }
    Key key{};
    visit_cells(axis, key, 0, visit);
  }

  // r_i - r_j, along periodic axes to the nearest image.
  [[nodiscard]] Vec<D> separation(std::size_t i, std::size_t j) const {
    Vec<D> dx;
    for (int d = 0; d < D; ++d) {
      dx[d] = p_.x[d][i] - p_.x[d][j];
      if (box_.periodic(d)) dx[d] -= box_.length(d) * std::round(dx[d] / box_.length(d));
    }
    return dx;
  }

 private:
  struct Hash {
    std::size_t operator()(const Key& k) const {
      std::uint64_t h = 1469598103934665603ull;
      for (const std::int64_t c : k) h = (h ^ static_cast<std::uint64_t>(c)) * 1099511628211ull;
      return static_cast<std::size_t>(h);
    }
  };

  [[nodiscard]] Key key_of(std::size_t i) const {
    Key k;
    for (int d = 0; d < D; ++d) {
      k[d] = static_cast<std::int64_t>(std::floor((p_.x[d][i] - box_.lo[d]) / width_[d]));
      if (count_[d] > 0) k[d] = std::clamp<std::int64_t>(k[d], 0, count_[d] - 1);
    }
    return k;
  }

  template <class Visit>
  void visit_cells(const std::array<std::vector<std::int64_t>, D>& axis, Key& key, int d,
                   Visit& visit) const {
    if (d == D) {
      const auto it = cells_.find(key);
      if (it != cells_.end())
        for (const std::size_t j : it->second) visit(j);
      return;
    }
    for (const std::int64_t k : axis[d]) {
      key[d] = k;
      visit_cells(axis, key, d + 1, visit);
    }
  }

  const Particles<D>& p_;
  const Box<D>& box_;
  std::array<std::int64_t, D> count_{};
  std::array<double, D> width_{};
  std::unordered_map<Key, std::vector<std::size_t>, Hash> cells_;
};

// A first guess of the spacing: the edge of the cube (square) each particle would fill in the
// body's bounding box, over the axes along which the body has an extent (a flat sheet in 3D
// is two-dimensional).
template <int D>
double typical_spacing(const Particles<D>& p, std::size_t first, std::size_t last) {
  double extent[D], largest = 0.0;
  for (int d = 0; d < D; ++d) {
    const auto [lo, hi] = std::minmax_element(p.x[d].begin() + static_cast<std::ptrdiff_t>(first),
                                              p.x[d].begin() + static_cast<std::ptrdiff_t>(last));
    extent[d] = *hi - *lo;
    largest = std::max(largest, extent[d]);
  }
  if (!(largest > 0.0)) return 1.0;
  double volume = 1.0;
  int dims = 0;
  for (int d = 0; d < D; ++d) {
    if (extent[d] > 1e-9 * largest) {
      volume *= extent[d];
      ++dims;
    }
  }
  return std::pow(volume / static_cast<double>(last - first), 1.0 / dims);
}

}  // namespace

template <int D>
double nearest_neighbour_spacing(const Particles<D>& p, std::size_t first, std::size_t last,
                                 const Box<D>& box) {
  if (last < first + 2) return 0.0;
  constexpr double kNone = std::numeric_limits<double>::infinity();
  // Within `cell` the search is exact; particles with no neighbour that close count as
  // infinitely far. Once fewer than half of them do, the median is exact.
  for (double cell = typical_spacing(p, first, last);; cell *= 2.0) {
    const CellHash<D> hash(p, first, last, box, cell);
    std::vector<double> nearest(last - first, kNone);
    for (std::size_t i = first; i < last; ++i) {
      hash.around(i, [&](std::size_t j) {
        if (j == i) return;
        const double r = norm(hash.separation(i, j));
        if (r <= cell) nearest[i - first] = std::min(nearest[i - first], r);
      });
    }
    const auto middle = nearest.begin() + static_cast<std::ptrdiff_t>(nearest.size() / 2);
    std::nth_element(nearest.begin(), middle, nearest.end());
    if (*middle < kNone) return *middle;
  }
}

template <int D>
std::vector<Bond> bond_neighbours(const Particles<D>& p, std::size_t first, std::size_t last,
                                  const Box<D>& box, double reach, const Bond& prototype) {
  std::vector<Bond> bonds;
  if (!(reach > 0.0) || last < first + 2) return bonds;
  const CellHash<D> hash(p, first, last, box, reach);
  std::vector<std::size_t> partners;
  for (std::size_t i = first; i < last; ++i) {
    partners.clear();
    hash.around(i, [&](std::size_t j) {
      if (j > i && norm(hash.separation(i, j)) < reach) partners.push_back(j);
    });
    std::sort(partners.begin(), partners.end());
    for (const std::size_t j : partners) {
      Bond b = prototype;
      b.a = p.id[i];
      b.b = p.id[j];
      b.rest_length = norm(hash.separation(i, j));
      b.broken = false;
      bonds.push_back(b);
    }
  }
  return bonds;
}

template <int D>
std::vector<Bond> bond_across(const Particles<D>& p, std::size_t first, std::size_t last,
                              std::size_t other_first, std::size_t other_last, const Box<D>& box,
                              double reach, const Bond& prototype) {
  std::vector<Bond> bonds;
  if (!(reach > 0.0) || other_last <= other_first) return bonds;
  const CellHash<D> other(p, other_first, other_last, box, reach);
  std::vector<std::size_t> partners;
  for (std::size_t i = first; i < last; ++i) {
    partners.clear();
    other.around(i, [&](std::size_t j) {
      if (norm(other.separation(i, j)) < reach) partners.push_back(j);
    });
    std::sort(partners.begin(), partners.end());
    for (const std::size_t j : partners) {
      Bond b = prototype;
      b.a = p.id[i];
      b.b = p.id[j];
      b.rest_length = norm(other.separation(i, j));
      b.broken = false;
      bonds.push_back(b);
    }
  }
  return bonds;
}

template double nearest_neighbour_spacing<2>(const Particles<2>&, std::size_t, std::size_t,
                                             const Box<2>&);
template double nearest_neighbour_spacing<3>(const Particles<3>&, std::size_t, std::size_t,
                                             const Box<3>&);
template std::vector<Bond> bond_neighbours<2>(const Particles<2>&, std::size_t, std::size_t,
                                              const Box<2>&, double, const Bond&);
template std::vector<Bond> bond_neighbours<3>(const Particles<3>&, std::size_t, std::size_t,
                                              const Box<3>&, double, const Bond&);
template std::vector<Bond> bond_across<2>(const Particles<2>&, std::size_t, std::size_t,
                                          std::size_t, std::size_t, const Box<2>&, double,
                                          const Bond&);
template std::vector<Bond> bond_across<3>(const Particles<3>&, std::size_t, std::size_t,
                                          std::size_t, std::size_t, const Box<3>&, double,
                                          const Bond&);

}  // namespace macromd
