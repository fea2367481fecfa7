#pragma once
// A small fixed-size vector of doubles: positions, velocities and forces of one particle in
// D = 2 or 3 dimensions. Hot loops do not use it (they work on structure-of-arrays columns);
// it is for set-up code, boundaries and analysis.
#include <array>
#include <cmath>
#include <cstddef>

namespace macromd {

template <int D>
struct Vec {
  static_assert(D == 2 || D == 3, "macromd supports two and three dimensions");
  std::array<double, D> c{};

  constexpr double& operator[](std::size_t i) { return c[i]; }
  constexpr const double& operator[](std::size_t i) const { return c[i]; }

  constexpr Vec& operator+=(const Vec& o) {
    for (int d = 0; d < D; ++d) c[d] += o.c[d];
    return *this;
  }
  constexpr Vec& operator-=(const Vec& o) {
    for (int d = 0; d < D; ++d) c[d] -= o.c[d];
    return *this;
  }
  constexpr Vec& operator*=(double s) {
    for (int d = 0; d < D; ++d) c[d] *= s;
    return *this;
  }
  friend constexpr Vec operator+(Vec a, const Vec& b) { return a += b; }
  friend constexpr Vec operator-(Vec a, const Vec& b) { return a -= b; }
  friend constexpr Vec operator*(Vec a, double s) { return a *= s; }
  friend constexpr Vec operator*(double s, Vec a) { return a *= s; }
  friend constexpr bool operator==(const Vec&, const Vec&) = default;
};

template <int D>
[[nodiscard]] constexpr double dot(const Vec<D>& a, const Vec<D>& b) {
  double s = 0.0;
  for (int d = 0; d < D; ++d) s += a[d] * b[d];
  return s;
}

template <int D>
[[nodiscard]] inline double norm(const Vec<D>& a) {
  return std::sqrt(dot(a, a));
}

inline constexpr const char* kAxisName[3] = {"x", "y", "z"};

}  // namespace macromd
