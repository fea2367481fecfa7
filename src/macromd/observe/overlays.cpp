#include "macromd/observe/overlays.hpp"

#include <algorithm>

namespace macromd {

std::vector<std::array<double, 2>> convex_hull(std::vector<std::array<double, 2>> points) {
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return points;
  // cross > 0: o -> a -> b turns left.
  const auto cross = [](const std::array<double, 2>& o, const std::array<double, 2>& a,
                        const std::array<double, 2>& b) {
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  };
  std::vector<std::array<double, 2>> hull(2 * points.size());
  std::size_t k = 0;
  for (const auto& p : points) {  // lower chain
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0.0) --k;
    hull[k++] = p;
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {  // upper chain
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 0.0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);  // the last point is the first
  return hull;
}

template <int D>
Overlays collect_overlays(const System<D>& system, const std::vector<std::string>& bodies) {
  Overlays out;
  for (const Wall& w : system.walls) out.walls.push_back({w.axis, w.position, w.side});
  if constexpr (D == 2) {
    const auto& p = system.particles;
    for (std::size_t g = 0; g < system.groups.size(); ++g) {
      const Group<D>& group = system.groups[g];
      const bool tool = group.motion == Motion::kKinematic;
      if (!tool && std::find(bodies.begin(), bodies.end(), group.name) == bodies.end()) continue;
      std::vector<std::array<double, 2>> points;
      for (std::size_t i = 0; i < p.n_local(); ++i)
        if (static_cast<std::size_t>(p.group[i]) == g) points.push_back({p.x[0][i], p.x[1][i]});
      if (points.empty()) continue;
      out.outlines.push_back({group.name, tool, convex_hull(std::move(points))});
    }
  }
  return out;
}

template Overlays collect_overlays<2>(const System<2>&, const std::vector<std::string>&);
template Overlays collect_overlays<3>(const System<3>&, const std::vector<std::string>&);

}  // namespace macromd
