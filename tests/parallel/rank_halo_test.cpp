// On one rank the rank halo must give exactly the serial periodic ghosts (as a set), for every
// boundary combination, and update them as the serial halo does.
#include "macromd/parallel/rank_halo.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <tuple>

#include "macromd/domain/periodic_halo.hpp"

namespace macromd {
namespace {

template <int D>
Particles<D> random_particles(const Box<D>& box, int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Particles<D> p;
  for (int i = 0; i < n; ++i) {
    Vec<D> r, v;
    for (int d = 0; d < D; ++d) {
      r[d] = box.lo[d] + u(rng) * box.length(d);
      v[d] = u(rng) - 0.5;
    }
    p.add(r, v, i % 2, 1000 + i, i % 3);
  }
  return p;
}

// (id, rounded position) of every ghost.
template <int D>
std::vector<std::tuple<std::int64_t, std::array<long long, D>>> ghost_set(const Particles<D>& p) {
  std::vector<std::tuple<std::int64_t, std::array<long long, D>>> out;
  for (std::size_t i = p.n_local(); i < p.size(); ++i) {
    std::array<long long, D> key{};
    for (int d = 0; d < D; ++d) key[d] = std::llround(p.x[d][i] * 1e9);
    out.emplace_back(p.id[i], key);
  }
  std::sort(out.begin(), out.end());
  return out;
}

template <int D>
void check_all_boundaries() {
  constexpr Boundary kAll[] = {Boundary::kPeriodic, Boundary::kReflecting, Boundary::kOpen};
  int combos = 1;
  for (int d = 0; d < D; ++d) combos *= 3;
  for (int c = 0; c < combos; ++c) {
    Box<D> box;
    for (int d = 0, k = c; d < D; ++d, k /= 3) {
      box.lo[d] = -1.0 * d;
      box.hi[d] = 7.0 + 2.0 * d;
      box.boundary[d] = kAll[k % 3];
    }
    const double width = 2.3;
    Particles<D> serial = random_particles(box, 300, 17 + c);
    Particles<D> ranked = serial;
    PeriodicHalo<D> periodic;
    periodic.build(serial, box, width);
    std::array<int, D> ones;
    ones.fill(1);
    RankHalo<D> halo(Communicator::world(), make_processor_grid<D>(box, ones, 0, width));
    halo.build(ranked, box, width);
    ASSERT_EQ(halo.size(), periodic.size()) << "combination " << c;
    EXPECT_EQ(ghost_set(ranked), ghost_set(serial)) << "combination " << c;

    // Both move their ghosts with the owned particles.
    for (Particles<D>* p : {&serial, &ranked})
      for (std::size_t i = 0; i < p->n_local(); ++i)
        for (int d = 0; d < D; ++d) {
          p->x[d][i] += 0.01 * (d + 1);
          p->v[d][i] *= 2.0;
        }
    periodic.update(serial);
    halo.update(ranked);
    EXPECT_EQ(ghost_set(ranked), ghost_set(serial)) << "combination " << c << " after update";
  }
}

TEST(RankHalo, OneRankGivesTheSerialGhostsForEveryBoundaryIn2D) { check_all_boundaries<2>(); }
TEST(RankHalo, OneRankGivesTheSerialGhostsForEveryBoundaryIn3D) { check_all_boundaries<3>(); }

}  // namespace
}  // namespace macromd
