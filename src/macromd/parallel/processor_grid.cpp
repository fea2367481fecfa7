#include "macromd/parallel/processor_grid.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "macromd/core/error.hpp"

namespace macromd {
namespace {

// Every way of writing `ranks` as an ordered product of D factors, in increasing lexicographic
// order.
template <int D>
void each_factorisation(int ranks, std::array<int, D>& dims, int axis, auto&& visit) {
  if (axis == D - 1) {
    dims[axis] = ranks;
    visit(dims);
    return;
  }
  for (int p = 1; p <= ranks; ++p) {
    if (ranks % p != 0) continue;
    dims[axis] = p;
    each_factorisation<D>(ranks / p, dims, axis + 1, visit);
  }
}

template <int D>
bool wide_enough(const Box<D>& box, const std::array<int, D>& dims, double range) {
  for (int d = 0; d < D; ++d)
    if (dims[d] > 1 && box.length(d) / dims[d] < range) return false;
  return true;
}

template <int D>
double halo_surface(const Box<D>& box, const std::array<int, D>& dims) {
  double surface = 0.0;
  for (int d = 0; d < D; ++d) {
    if (dims[d] == 1 && !box.periodic(d)) continue;
    double area = 2.0;
    for (int e = 0; e < D; ++e)
      if (e != d) area *= box.length(e) / dims[e];
    surface += area;
  }
  return surface;
}

// The largest number of ranks the box can be cut into with sub-domains at least `range` wide.
template <int D>
std::int64_t most_ranks(const Box<D>& box, double range) {
  std::int64_t n = 1;
  for (int d = 0; d < D; ++d)
    n *= std::max<std::int64_t>(1, static_cast<std::int64_t>(std::floor(box.length(d) / range)));
  return n;
}

}  // namespace

template <int D>
int ProcessorGrid<D>::ranks() const {
  int n = 1;
  for (int d = 0; d < D; ++d) n *= dims[d];
  return n;
}

template <int D>
int ProcessorGrid<D>::rank_of(const std::array<int, D>& c) const {
  int r = 0;
  for (int d = D - 1; d >= 0; --d) r = r * dims[d] + c[d];
  return r;
}

template <int D>
std::array<int, D> ProcessorGrid<D>::coords_of(int rank_index) const {
  std::array<int, D> c{};
  for (int d = 0; d < D; ++d) {
    c[d] = rank_index % dims[d];
    rank_index /= dims[d];
  }
  return c;
}

template <int D>
int ProcessorGrid<D>::owner_along(int axis, double x) const {
  if (dims[axis] == 1) return 0;
  if (const std::vector<double>& c = cuts[axis]; !c.empty()) {
    // The slab whose lower face is the last at or below x (clamped, as below).
    const auto inner = std::upper_bound(c.begin() + 1, c.end() - 1, x);
    return static_cast<int>(inner - (c.begin() + 1));
  }
  const double scaled = (x - box.lo[axis]) / box.length(axis) * dims[axis];
  if (!(scaled >= 0.0)) return 0;  // also NaN; the domain step refuses those first
  return std::min(dims[axis] - 1, static_cast<int>(scaled));
}

template <int D>
int ProcessorGrid<D>::owner_of(const Vec<D>& r) const {
  std::array<int, D> c{};
  for (int d = 0; d < D; ++d) c[d] = owner_along(d, r[d]);
  return rank_of(c);
}

template <int D>
int ProcessorGrid<D>::neighbor(int axis, int dir) const {
  std::array<int, D> c = coords;
  c[axis] += dir;
  if (c[axis] < 0 || c[axis] >= dims[axis]) {
    if (!box.periodic(axis)) return -1;
    c[axis] = (c[axis] + dims[axis]) % dims[axis];
  }
  return rank_of(c);
}

template <int D>
double ProcessorGrid<D>::face(int axis, int c) const {
  if (!cuts[axis].empty()) return cuts[axis][c];
  if (c == dims[axis]) return box.hi[axis];
  return box.lo[axis] + box.length(axis) * c / dims[axis];
}

template <int D>
void ProcessorGrid<D>::set_cuts(const std::array<std::vector<double>, D>& faces) {
  cuts = faces;
  for (int d = 0; d < D; ++d) {
    lo[d] = face(d, coords[d]);
    hi[d] = face(d, coords[d] + 1);
  }
}

template <int D>
ProcessorGrid<D> make_processor_grid(const Box<D>& box, const std::array<int, D>& dims, int rank,
                                     double range) {
  ProcessorGrid<D> g;
  g.box = box;
  g.dims = dims;
  for (int d = 0; d < D; ++d)
    if (dims[d] < 1)
      throw InputError(
          fmt::format("processor grid {} has an axis with no rank", format_dims<D>(dims)));
  if (!wide_enough<D>(box, dims, range))
    throw InputError(
        fmt::format("processor grid {} cuts the box into sub-domains narrower than cutoff + skin "
                    "({}); this box takes at most {} ranks",
                    format_dims<D>(dims), range, most_ranks(box, range)),
        {}, "use fewer ranks, another --processors grid, or a larger box");
  g.rank = rank;
  g.coords = g.coords_of(rank);
  for (int d = 0; d < D; ++d) {
    g.lo[d] = g.face(d, g.coords[d]);
    g.hi[d] = g.face(d, g.coords[d] + 1);
  }
  return g;
}

template <int D>
std::array<int, D> choose_processor_dims(int ranks, const Box<D>& box, double range) {
  std::optional<std::array<int, D>> best;
  double best_surface = std::numeric_limits<double>::infinity();
  std::array<int, D> dims{};
  each_factorisation<D>(ranks, dims, 0, [&](const std::array<int, D>& candidate) {
    if (!wide_enough<D>(box, candidate, range)) return;
    const double s = halo_surface<D>(box, candidate);
    if (s < best_surface) {
      best_surface = s;
      best = candidate;
    }
  });
  if (!best)
    throw InputError(
        fmt::format("{} ranks cannot cut this box into sub-domains at least cutoff + skin ({}) "
                    "wide; it takes at most {} ranks",
                    ranks, range, most_ranks(box, range)),
        {}, "run on fewer ranks, or make the box larger");
  return *best;
}

template <int D>
std::array<int, D> parse_processor_dims(const std::string& text) {
  std::vector<std::string> parts(1);
  for (const char ch : text) {
    if (ch == 'x')
      parts.emplace_back();
    else
      parts.back() += ch;
  }
  std::array<int, D> dims{};
  bool ok = parts.size() == static_cast<std::size_t>(D);
  for (std::size_t d = 0; ok && d < parts.size(); ++d) {
    const std::string& part = parts[d];
    ok = !part.empty() && part.size() < 7 &&
         std::all_of(part.begin(), part.end(), [](char ch) { return ch >= '0' && ch <= '9'; });
    if (ok) dims[d] = std::stoi(part);
    ok = ok && dims[d] >= 1;
  }
  if (!ok)
    throw InputError(fmt::format("--processors '{}' is not a {}D processor grid", text, D), {},
                     D == 2 ? "write it as PxQ, e.g. 2x1" : "write it as PxQxR, e.g. 2x2x1");
  return dims;
}

template <int D>
std::string format_dims(const std::array<int, D>& dims) {
  std::string s;
  for (int d = 0; d < D; ++d) s += fmt::format("{}{}", d ? "x" : "", dims[d]);
  return s;
}

template struct ProcessorGrid<2>;
template struct ProcessorGrid<3>;
template ProcessorGrid<2> make_processor_grid<2>(const Box<2>&, const std::array<int, 2>&, int,
                                                 double);
template ProcessorGrid<3> make_processor_grid<3>(const Box<3>&, const std::array<int, 3>&, int,
                                                 double);
template std::array<int, 2> choose_processor_dims<2>(int, const Box<2>&, double);
template std::array<int, 3> choose_processor_dims<3>(int, const Box<3>&, double);
template std::array<int, 2> parse_processor_dims<2>(const std::string&);
template std::array<int, 3> parse_processor_dims<3>(const std::string&);
template std::string format_dims<2>(const std::array<int, 2>&);
template std::string format_dims<3>(const std::array<int, 3>&);

}  // namespace macromd
