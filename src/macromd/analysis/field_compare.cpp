#include "macromd/analysis/field_compare.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "macromd/core/error.hpp"

namespace macromd {
namespace {

// Cell coordinates of flat index k, x fastest.
[[nodiscard]] std::array<int, 3> coords_of(std::size_t k, const std::vector<int>& cells) {
  std::array<int, 3> c{0, 0, 0};
  for (std::size_t a = 0; a < cells.size(); ++a) {
    c[a] = static_cast<int>(k % static_cast<std::size_t>(cells[a]));
    k /= static_cast<std::size_t>(cells[a]);
  }
  return c;
}

[[nodiscard]] std::size_t index_of(const std::array<int, 3>& c, const std::vector<int>& cells) {
  std::size_t k = 0;
  for (int a = static_cast<int>(cells.size()) - 1; a >= 0; --a)
    k = k * static_cast<std::size_t>(cells[a]) + static_cast<std::size_t>(c[a]);
  return k;
}

// The two cells and weights along one axis for scaled coordinate s on m cells whose centres are
// at (i + 1/2) / m; beyond the outermost centres the nearest one takes all the weight.
struct Bracket {
  int lo, hi;
  double w_hi;  // weight of `hi`; `lo` has 1 - w_hi
};
[[nodiscard]] Bracket bracket(double s, int m) {
  const double u = s * m - 0.5;
  if (u <= 0.0) return {0, 0, 0.0};
  if (u >= m - 1) return {m - 1, m - 1, 0.0};
  // A point on a centre (to rounding: (i + 1/2) / m * m need not be exactly i + 1/2) takes that
  // cell alone, so that a grid resampled onto itself is itself, invalid neighbours and all.
  constexpr double kSnap = 1e-9;
  const double nearest = std::round(u);
  if (std::abs(u - nearest) < kSnap) {
    const int k = static_cast<int>(nearest);
    return {k, k, 0.0};
  }
  const int k = static_cast<int>(std::floor(u));
  return {k, k + 1, u - k};
}

}  // namespace

int coarser_grid(const FieldData& a, const FieldData& b) {
  return b.cell_count() < a.cell_count() ? 1 : 0;
}

std::vector<double> resample(const FieldData& from, const std::string& name,
                             const FieldData& onto) {
  const std::vector<double>& values = from.column(name);
  const int dim = from.dimension;
  std::vector<double> out(onto.cell_count(), std::nan(""));
  for (std::size_t k = 0; k < onto.cell_count(); ++k) {
    const std::array<int, 3> c = coords_of(k, onto.cells);
    std::array<Bracket, 3> br{};
    for (int a = 0; a < dim; ++a) br[a] = bracket((c[a] + 0.5) / onto.cells[a], from.cells[a]);
    double sum = 0.0;
    bool ok = true;
    for (int corner = 0; corner < (1 << dim) && ok; ++corner) {
      double w = 1.0;
      std::array<int, 3> at{0, 0, 0};
      for (int a = 0; a < dim; ++a) {
        const bool upper = (corner >> a) & 1;
        at[a] = upper ? br[a].hi : br[a].lo;
        w *= upper ? br[a].w_hi : 1.0 - br[a].w_hi;
      }
      if (w == 0.0) continue;
      const std::size_t j = index_of(at, from.cells);
      const double v = values[j];
      if (!from.valid(j) || !std::isfinite(v)) {
        ok = false;
        break;
      }
      sum += w * v;
    }
    if (ok) out[k] = sum;
  }
  return out;
}

std::vector<FieldDifference> compare_fields(const FieldData& a, const FieldData& b,
                                            std::vector<std::string> fields) {
  if (a.dimension != b.dimension)
    throw InputError(fmt::format("cannot compare a {}D field ({}) with a {}D one ({})", a.dimension,
                                 a.source, b.dimension, b.source),
                     {}, "compare runs of the same dimension");
  if (fields.empty()) {
    for (const std::string& f : a.field_names())
      if (b.column_index(f) >= 0) fields.push_back(f);
    if (fields.empty())
      throw InputError(fmt::format("{} and {} have no field in common", a.source, b.source));
  }
  for (const std::string& f : fields)
    for (const FieldData* g : {&a, &b})
      if (g->column_index(f) < 0) {
        std::string have;
        for (const std::string& n : g->field_names())
          have += fmt::format("{}{}", have.empty() ? "" : ", ", n);
        throw InputError(fmt::format("{} has no field '{}'", g->source, f), {},
                         fmt::format("its fields: {}", have));
      }

  const FieldData& common = coarser_grid(a, b) == 0 ? a : b;
  std::vector<FieldDifference> out;
  for (const std::string& f : fields) {
    const std::vector<double> va = resample(a, f, common), vb = resample(b, f, common);
    FieldDifference d;
    d.field = f;
    double sum1 = 0.0, sum2 = 0.0;
    for (std::size_t k = 0; k < common.cell_count(); ++k) {
      if (!common.valid(k) || !std::isfinite(va[k]) || !std::isfinite(vb[k])) continue;
      const double diff = std::abs(va[k] - vb[k]);
      sum1 += diff;
      sum2 += diff * diff;
      d.linf = std::max(d.linf, diff);
      ++d.cells;
    }
    if (d.cells > 0) {
      d.l1 = sum1 / static_cast<double>(d.cells);
      d.l2 = std::sqrt(sum2 / static_cast<double>(d.cells));
    } else {
      d.l1 = d.l2 = d.linf = std::nan("");
    }
    out.push_back(d);
  }
  return out;
}

}  // namespace macromd
