// The Verlet list against brute force on random configurations, for every combination of
// boundary rules in 2D and 3D, with particles crowded near the periodic faces.
#include "macromd/neighbor/neighbor_list.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include "macromd/core/boundary_rules.hpp"
#include "support/test_systems.hpp"

namespace macromd {
namespace {

// A partner as (global id, periodic image index per axis): what a correct list must contain.
template <int D>
using Partner = std::pair<std::int64_t, std::array<int, D>>;

template <int D>
std::set<Partner<D>> brute_force_partners(const System<D>& s, std::size_t i, double range) {
  std::set<Partner<D>> out;
  const auto& p = s.particles;
  for (std::size_t j = 0; j < p.n_local(); ++j) {
    // Every image in {-1, 0, 1}^D along periodic axes (boxes are wider than the range).
    for (int code = 0; code < (D == 2 ? 9 : 27); ++code) {
      std::array<int, D> image{};
      int rest = code;
      bool allowed = true;
      for (int d = 0; d < D; ++d) {
        image[d] = rest % 3 - 1;
        rest /= 3;
        allowed = allowed && (image[d] == 0 || s.box.periodic(d));
      }
      if (!allowed || (j == i && image == std::array<int, D>{})) continue;
      double r2 = 0.0;
      for (int d = 0; d < D; ++d) {
        const double dx = p.x[d][j] + image[d] * s.box.length(d) - p.x[d][i];
        r2 += dx * dx;
      }
      if (r2 < range * range) out.insert({p.id[j], image});
    }
  }
  return out;
}

template <int D>
std::set<Partner<D>> listed_partners(const System<D>& s, const NeighborList<D>& list,
                                     std::size_t i) {
  std::set<Partner<D>> out;
  const auto& p = s.particles;
  std::map<std::int64_t, std::size_t> owned_index;
  for (std::size_t k = 0; k < p.n_local(); ++k) owned_index[p.id[k]] = k;
  for (const std::uint32_t j : list.neighbors_of(i)) {
    const std::size_t source = owned_index.at(p.id[j]);
    std::array<int, D> image{};
    for (int d = 0; d < D; ++d)
      image[d] = static_cast<int>(std::lround((p.x[d][j] - p.x[d][source]) / s.box.length(d)));
    const bool inserted = out.insert({p.id[j], image}).second;
    EXPECT_TRUE(inserted) << "partner listed twice";
  }
  return out;
}

template <int D>
void check_all(std::array<Boundary, D> boundary, unsigned seed) {
  System<D> s;
  for (int d = 0; d < D; ++d) {
    s.box.lo[d] = 1.0;
    s.box.hi[d] = D == 2 ? 13.0 : 8.5;
    s.box.boundary[d] = boundary[d];
  }
  s.pairs = PairTable({Species{"a", 1.0, 1.0, 1.0}}, 2.5);
  testing::add_random_particles(s, D == 2 ? 80 : 150, 0.8, seed);
  // Crowd the faces: particles within a hair of lo and hi on every axis.
  std::int64_t id = 100000;
  for (int d = 0; d < D; ++d) {
    for (const double at : {s.box.lo[d], s.box.lo[d] + 1e-12, s.box.hi[d] - 1e-9}) {
      Vec<D> r;
      for (int e = 0; e < D; ++e) r[e] = s.box.lo[e] + 0.37 * s.box.length(e) + 0.91 * d;
      r[d] = at;
      s.particles.add(r, Vec<D>{}, 0, id++);
    }
  }
  const double skin = 0.4;
  NeighborList<D> list(2.5, skin);
  testing::rebuild(s, list);
  const double range = 2.5 + skin;
  std::size_t listed = 0;
  for (std::size_t i = 0; i < s.particles.n_local(); ++i) {
    EXPECT_EQ(listed_partners(s, list, i), brute_force_partners(s, i, range))
        << "particle " << s.particles.id[i];
    listed += list.count(i);
  }
  EXPECT_EQ(listed, list.total_pairs());
  EXPECT_GT(listed, 0u);
}

TEST(NeighborList, MatchesBruteForceForEveryBoundaryCombination2D) {
  const Boundary kinds[] = {Boundary::kPeriodic, Boundary::kReflecting, Boundary::kOpen};
  unsigned seed = 1;
  for (Boundary bx : kinds)
    for (Boundary by : kinds) check_all<2>({bx, by}, seed++);
}

TEST(NeighborList, MatchesBruteForceForEveryBoundaryCombination3D) {
  const Boundary kinds[] = {Boundary::kPeriodic, Boundary::kReflecting, Boundary::kOpen};
  unsigned seed = 100;
  for (Boundary bx : kinds)
    for (Boundary by : kinds)
      for (Boundary bz : kinds) check_all<3>({bx, by, bz}, seed++);
}

TEST(NeighborList, RebuildsOnlyAfterHalfSkinDisplacement) {
  System<2> s;
  s.box = {{{0.0, 0.0}}, {{20.0, 20.0}}, {Boundary::kPeriodic, Boundary::kPeriodic}};
  s.pairs = PairTable({Species{"a"}}, 2.5);
  testing::add_random_particles(s, 100, 1.0, 3);
  testing::NeighborPhases<2> phases(2.5, 0.4);
  const NeighborList<2>& list = phases.list;
  phases.rebuild(s);
  EXPECT_EQ(list.rebuilds(), 1);
  s.particles.x[0][5] += 0.19;  // less than skin / 2
  EXPECT_FALSE(list.stale(s));
  EXPECT_FALSE(phases.update(s));
  s.particles.x[1][7] += 0.21;  // more than skin / 2
  EXPECT_TRUE(list.stale(s));
  EXPECT_TRUE(phases.update(s));
  EXPECT_EQ(list.rebuilds(), 2);
}

TEST(NeighborList, GhostsFollowTheirSourcesBetweenRebuilds) {
  System<2> s;
  s.box = {{{0.0, 0.0}}, {{10.0, 10.0}}, {Boundary::kPeriodic, Boundary::kPeriodic}};
  s.pairs = PairTable({Species{"a"}}, 2.5);
  s.particles.add(Vec<2>{{0.5, 0.5}}, Vec<2>{}, 0, 1);  // near a corner: 3 images
  testing::NeighborPhases<2> phases(2.5, 0.4);
  phases.rebuild(s);
  ASSERT_EQ(phases.halo.size(), 3u);
  s.particles.x[0][0] += 0.1;
  EXPECT_FALSE(phases.update(s));
  for (std::size_t g = 0; g < 3; ++g) {
    const double gx = s.particles.x[0][1 + g];
    EXPECT_TRUE(std::abs(gx - 0.6) < 1e-12 || std::abs(gx - 10.6) < 1e-12) << gx;
  }
}

TEST(BoundaryRules, OpenFaceRemovesAndCountsEscapedParticles) {
  System<2> s;
  s.box = {{{0.0, 0.0}}, {{10.0, 10.0}}, {Boundary::kOpen, Boundary::kPeriodic}};
  s.pairs = PairTable({Species{"a"}}, 2.5);
  s.particles.add(Vec<2>{{5.0, 5.0}}, Vec<2>{}, 0, 1);
  s.particles.add(Vec<2>{{9.9, 5.0}}, Vec<2>{}, 0, 2);
  testing::NeighborPhases<2> phases(2.5, 0.3);
  phases.rebuild(s);
  s.particles.x[0][1] = 10.05;  // particle 2 leaves through x = hi
  EXPECT_TRUE(phases.domain.needs_update(s));
  EXPECT_TRUE(phases.update(s));
  EXPECT_EQ(s.particles.n_local(), 1u);
  EXPECT_EQ(s.particles.id[0], 1);
  EXPECT_EQ(s.lost, 1);
  EXPECT_EQ(phases.domain.last_removed(), 1);
}

TEST(BoundaryRules, WrapPeriodicMapsIntoHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(wrap_periodic(10.0, 0.0, 10.0), 0.0);
  EXPECT_DOUBLE_EQ(wrap_periodic(-0.5, 0.0, 10.0), 9.5);
  EXPECT_DOUBLE_EQ(wrap_periodic(23.0, 0.0, 10.0), 3.0);
  EXPECT_LT(wrap_periodic(-1e-17, 0.0, 10.0), 10.0);
}

}  // namespace
}  // namespace macromd
