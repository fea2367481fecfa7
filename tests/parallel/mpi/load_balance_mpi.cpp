// Run under mpirun with 2, 3 or 4 ranks, in the same binary as halo_migration_mpi.cpp: the load
// balance's faces on a slab that fills a fifth of the box, and the migration to them.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <map>
#include <random>

#include "macromd/domain/domain.hpp"
#include "macromd/parallel/communicator.hpp"
#include "macromd/parallel/load_balance.hpp"
#include "macromd/parallel/processor_grid.hpp"
#include "macromd/parallel/rank_migration.hpp"

namespace macromd {
namespace {

const Communicator& comm() { return Communicator::world(); }

// Particles of a slab x in [4, 12) of a 2D box 60 x 30 (periodic x, open y), 2000 of them, the
// same on every rank; each rank then keeps those of its equal sub-domain.
System<2> slab_system() {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  System<2> s;
  s.box.lo = {0.0, 0.0};
  s.box.hi = {60.0, 30.0};
  s.box.boundary = {Boundary::kPeriodic, Boundary::kOpen};
  for (int i = 0; i < 2000; ++i) s.particles.add({4.0 + 8.0 * u(rng), 30.0 * u(rng)}, {}, 0, i, 0);
  return s;
}

TEST(LoadBalanceMpi, FacesShareASlabEvenlyAndMigrationFollowsThem) {
  const double range = 2.8;
  System<2> s = slab_system();
  const std::array<int, 2> dims = {comm().size(), 1};  // slabs along x
  ProcessorGrid<2> grid = make_processor_grid<2>(s.box, dims, comm().rank(), range);
  keep_owned(s.particles, grid);
  const std::vector<std::int64_t> cost(s.particles.n_local(), 1);
  const auto faces = balanced_faces<2>(comm(), grid, s.particles, cost, range);
  ASSERT_EQ(faces[0].size(), static_cast<std::size_t>(comm().size() + 1));
  EXPECT_TRUE(faces[1].empty()) << "an axis with one slab keeps equal slabs";
  EXPECT_EQ(faces[0].front(), 0.0);
  EXPECT_EQ(faces[0].back(), 60.0);
  for (std::size_t c = 1; c < faces[0].size(); ++c)
    EXPECT_GE(faces[0][c] - faces[0][c - 1], range - 1e-12) << "slab " << c << " too narrow";

  // Every rank found the same faces.
  std::vector<std::int64_t> bits;
  for (const double f : faces[0]) bits.push_back(std::bit_cast<std::int64_t>(f));
  std::vector<std::int64_t> low = bits, high = bits;
  for (auto& b : low) b = -b;
  comm().max_in_place(high);
  comm().max_in_place(low);
  for (std::size_t k = 0; k < bits.size(); ++k) {
    EXPECT_EQ(high[k], bits[k]);
    EXPECT_EQ(-low[k], bits[k]);
  }

  // Moved there, with particles as many sub-domains away as the faces moved them.
  grid.set_cuts(faces);
  Domain<2> domain(range);
  auto migration = std::make_unique<RankMigration<2>>(
      comm(), make_processor_grid<2>(s.box, dims, comm().rank(), range));
  migration->set_grid(grid);
  domain.set_migration(std::move(migration));
  (void)domain.update(s);
  std::int64_t mine = static_cast<std::int64_t>(s.particles.n_local());
  for (std::size_t i = 0; i < s.particles.n_local(); ++i)
    EXPECT_EQ(grid.owner_of(s.particles.position(i)), comm().rank())
        << "particle " << s.particles.id[i] << " not on its owner";
  EXPECT_EQ(comm().sum(mine), 2000) << "no particle lost or doubled";
  // Equal slabs would leave the whole slab to rank 0. Balanced, with faces at least 2.8
  // apart inside the 8 wide slab, the busiest rank holds about half (2 ranks) or a third plus
  // what the width limit pushes onto it (3, 4 ranks).
  std::int64_t most[1] = {mine};
  comm().max_in_place(most);
  EXPECT_LE(most[0], 2000 * (comm().size() == 2 ? 0.55 : 0.40))
      << "the busiest rank holds " << most[0];
}

}  // namespace
}  // namespace macromd
