// The lean neighbour table (neighbor/neighbor_table.hpp): rows stored as 16-bit offsets where a
// block's partners allow and as 32-bit indices where they do not, both read back as the same
// partners as brute force finds; and the table's size follows the pairs it holds, not the
// longest row.
#include "macromd/neighbor/neighbor_table.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>

#include "macromd/neighbor/neighbor_list.hpp"
#include "support/test_systems.hpp"

namespace macromd {
namespace {

// A 2D liquid on a square lattice of number density 0.8, jittered, in [0, lx) x [0, ly),
// periodic along y only when asked.
System<2> lattice_liquid(double lx, double ly, bool periodic_y, unsigned seed) {
  System<2> s;
  s.box = {{{0.0, 0.0}},
           {{lx, ly}},
           {Boundary::kReflecting, periodic_y ? Boundary::kPeriodic : Boundary::kReflecting}};
  s.pairs = PairTable({Species{"a"}}, 2.5);
  const double a = 1.0 / std::sqrt(0.8);
  std::mt19937_64 gen(seed);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  std::int64_t id = 1;
  for (double y = 0.5 * a; y < ly - 0.3; y += a)
    for (double x = 0.5 * a; x < lx - 0.3; x += a)
      s.particles.add(Vec<2>{{x + jitter(gen), y + jitter(gen)}}, Vec<2>{}, 0, id++);
  return s;
}

// The partners of owned particle i by brute force, as (id, image along y).
std::set<std::pair<std::int64_t, int>> brute_partners(const System<2>& s, std::size_t i,
                                                      double range) {
  std::set<std::pair<std::int64_t, int>> out;
  const auto& p = s.particles;
  for (std::size_t j = 0; j < p.n_local(); ++j)
    for (int image = -1; image <= 1; ++image) {
      if ((image != 0 && !s.box.periodic(1)) || (image == 0 && j == i)) continue;
      const double dx = p.x[0][j] - p.x[0][i];
      const double dy = p.x[1][j] + image * s.box.length(1) - p.x[1][i];
      if (dx * dx + dy * dy < range * range) out.insert({p.id[j], image});
    }
  return out;
}

// The listed partners of owned particle i, as (id, image along y of the ghost against its
// source, the owned particle of the same id).
std::set<std::pair<std::int64_t, int>> listed(const System<2>& s, const NeighborList<2>& list,
                                              std::size_t i) {
  std::set<std::pair<std::int64_t, int>> out;
  const auto& p = s.particles;
  std::map<std::int64_t, std::size_t> owned;
  for (std::size_t k = 0; k < p.n_local(); ++k) owned[p.id[k]] = k;
  for (const std::uint32_t j : list.neighbors_of(i)) {
    const double shift = p.x[1][j] - p.x[1][owned.at(p.id[j])];
    const int image = static_cast<int>(std::lround(shift / s.box.length(1)));
    EXPECT_TRUE(out.insert({p.id[j], image}).second) << "partner listed twice";
  }
  return out;
}

std::size_t wide_blocks(const NeighborTable& table) {
  std::size_t wide = 0;
  for (std::size_t b = 0; b < table.blocks(); ++b) wide += table.block(b).wide;
  return wide;
}

TEST(NeighborTable, WideBlocksWhenRowsOfCellsLieFurtherApartThan16Bits) {
  // 26000 x 7.8: about 10000 cells in a row of the grid, 73000 particles between one row and the
  // next, so that no block's partners fit 16-bit offsets.
  System<2> s = lattice_liquid(26000.0, 7.8, true, 5);
  NeighborList<2> list(2.5, 0.3);
  testing::rebuild(s, list);
  const NeighborTable& table = list.table();
  EXPECT_GT(wide_blocks(table), table.blocks() / 2);
  std::mt19937_64 gen(11);
  std::uniform_int_distribution<std::size_t> pick(0, s.particles.n_local() - 1);
  for (int sample = 0; sample < 40; ++sample) {
    const std::size_t i = pick(gen);
    EXPECT_EQ(listed(s, list, i), brute_partners(s, i, 2.8)) << "particle " << s.particles.id[i];
  }
}

TEST(NeighborTable, CompactBlocksInAnOrdinaryLiquidAndSizeFollowsThePairs) {
  System<2> s = lattice_liquid(120.0, 120.0, true, 7);
  NeighborList<2> list(2.5, 0.3);
  testing::rebuild(s, list);
  const NeighborTable& table = list.table();
  // Only blocks beside the periodic faces (partners among the ghosts) need 32-bit entries.
  EXPECT_LT(wide_blocks(table), table.blocks() / 4);
  EXPECT_GT(table.blocks(), 0u);
  for (std::size_t i = 0; i < s.particles.n_local(); i += 97)
    EXPECT_EQ(listed(s, list, i), brute_partners(s, i, 2.8)) << "particle " << s.particles.id[i];
  // 2 bytes an entry, blocks padded to their own longest row: well under the 4 bytes a pair of
  // 32-bit entries would take, let alone a table as wide as its longest row.
  const double n = static_cast<double>(s.particles.n_local());
  const double pairs = static_cast<double>(list.total_pairs());
  EXPECT_LT(static_cast<double>(table.bytes()), 3.0 * pairs + 8.0 * n);
  EXPECT_LT(static_cast<double>(table.bytes()), 4.0 * list.longest_row() * n);
}

TEST(NeighborTable, NeighborReadsCompactAndWideEntries) {
  // 72000 particles: the ghosts come more than 65536 indices after the blocks beside the lower
  // periodic face, which are wide; the others are compact. Both kinds read back the same
  // through the table's raw rows as through neighbor().
  System<2> s = lattice_liquid(300.0, 300.0, true, 3);
  NeighborList<2> list(2.5, 0.3);
  testing::rebuild(s, list);
  const NeighborTable& table = list.table();
  ASSERT_GT(wide_blocks(table), 0u);
  ASSERT_LT(wide_blocks(table), table.blocks());
  for (std::size_t b = 0; b < table.blocks(); ++b) {
    const RowBlock& block = table.block(b);
    for (std::size_t k = 0; k < kLanes && b * kLanes + k < table.size(); ++k) {
      const std::size_t i = b * kLanes + k;
      ASSERT_LE(table.count(i), block.length);
      for (std::size_t m = 0; m < table.count(i); ++m) {
        const std::size_t at = m * kLanes + k;
        const std::uint32_t j =
            block.wide ? table.wide_rows(b)[at] : block.base + table.compact_rows(b)[at];
        ASSERT_EQ(j, table.neighbor(i, m));
        ASSERT_NE(j, i);
        ASSERT_LT(j, s.particles.size());
      }
    }
  }
}

}  // namespace
}  // namespace macromd
