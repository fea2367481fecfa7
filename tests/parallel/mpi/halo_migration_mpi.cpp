// Run under mpirun with 2, 3 or 4 ranks (tests/parallel/mpi/CMakeLists.txt): the halo exchange
// and the migration between ranks against a serial reference computed on rank 0 from the same
// random configuration, for every boundary combination in 2D and 3D. Every rank runs every
// test, so that the collectives match; rank 0 judges.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <tuple>

#include "macromd/core/boundary_rules.hpp"
#include "macromd/domain/domain.hpp"
#include "macromd/parallel/communicator.hpp"
#include "macromd/parallel/processor_grid.hpp"
#include "macromd/parallel/rank_halo.hpp"
#include "macromd/parallel/rank_migration.hpp"

namespace macromd {
namespace {

const Communicator& comm() { return Communicator::world(); }

constexpr Boundary kAll[] = {Boundary::kPeriodic, Boundary::kReflecting, Boundary::kOpen};

template <int D>
int combinations() {
  int n = 1;
  for (int d = 0; d < D; ++d) n *= 3;
  return n;
}

// A box of boundary combination `c` that every rank count up to 4 can cut with `width`.
template <int D>
Box<D> box_of(int c) {
  Box<D> box;
  for (int d = 0; d < D; ++d, c /= 3) {
    box.lo[d] = -1.5 * d;
    box.hi[d] = box.lo[d] + (D == 2 ? 13.0 + 3.0 * d : 11.0 + 1.0 * d);
    box.boundary[d] = kAll[c % 3];
  }
  return box;
}

template <int D>
System<D> random_system(const Box<D>& box, int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  System<D> s;
  s.box = box;
  for (int i = 0; i < n; ++i) {
    Vec<D> r, v;
    for (int d = 0; d < D; ++d) {
      r[d] = box.lo[d] + u(rng) * box.length(d);
      v[d] = u(rng) - 0.5;
    }
    s.particles.add(r, v, i % 2, 7 * i + 3, i % 3);
  }
  return s;
}

template <int D>
struct Seen {
  std::int64_t id;
  std::int32_t rank;
  std::int32_t ghost;  // 0 owned, 1 ghost
  double x[D];
  double v[D];
  std::int32_t image[D];  // owned only
};

// Every particle and ghost of every rank, on rank 0.
template <int D>
std::vector<Seen<D>> collect(const Particles<D>& p) {
  std::vector<Seen<D>> mine;
  for (std::size_t i = 0; i < p.size(); ++i) {
    Seen<D> s{p.id[i], comm().rank(), i >= p.n_local(), {}, {}, {}};
    for (int d = 0; d < D; ++d) {
      s.x[d] = p.x[d][i];
      s.v[d] = p.v[d][i];
      s.image[d] = i < p.n_local() ? p.image[d][i] : 0;
    }
    mine.push_back(s);
  }
  std::vector<Seen<D>> all;
  for (const auto& bytes : comm().gather(as_bytes_of(mine))) {
    const auto part = records_of<Seen<D>>(bytes);
    all.insert(all.end(), part.begin(), part.end());
  }
  return all;
}

using Key = std::tuple<int, std::int64_t, std::vector<long long>>;  // rank, id, position

template <int D>
Key key_of(int rank, std::int64_t id, const double* x) {
  std::vector<long long> k;
  for (int d = 0; d < D; ++d) k.push_back(std::llround(x[d] * 1e8));
  return {rank, id, k};
}

// The ghosts rank r must have: every periodic image (one box length or none along each
// periodic axis) of every particle that lies within `width` of r's sub-domain on every axis,
// except r's own particles themselves.
template <int D>
std::vector<Key> expected_ghosts(const System<D>& whole, const ProcessorGrid<D>& grid_of_r,
                                 double width) {
  std::vector<Key> out;
  const Particles<D>& p = whole.particles;
  int images = 1;
  for (int d = 0; d < D; ++d) images *= 3;
  for (std::size_t i = 0; i < p.n_local(); ++i) {
    for (int m = 0; m < images; ++m) {
      double x[D];
      bool inside = true, shifted = false;
      for (int d = 0, k = m; d < D; ++d, k /= 3) {
        const int s = k % 3 - 1;
        if (s != 0 && !whole.box.periodic(d)) inside = false;
        shifted = shifted || s != 0;
        x[d] = p.x[d][i] + s * whole.box.length(d);
        inside = inside && x[d] >= grid_of_r.lo[d] - width && x[d] < grid_of_r.hi[d] + width;
      }
      if (!inside) continue;
      if (!shifted && grid_of_r.owner_of(p.position(i)) == grid_of_r.rank) continue;
      out.push_back(key_of<D>(grid_of_r.rank, p.id[i], x));
    }
  }
  return out;
}

template <int D>
void check_halo(int c) {
  const Box<D> box = box_of<D>(c);
  const double width = 2.6;
  const System<D> whole = random_system(box, 400, 100 + c);
  const auto dims = choose_processor_dims<D>(comm().size(), box, width);
  const ProcessorGrid<D> grid = make_processor_grid<D>(box, dims, comm().rank(), width);
  System<D> local = whole;
  keep_owned(local.particles, grid);
  RankHalo<D> halo(comm(), grid);
  halo.build(local.particles, box, width);

  // The ghosts follow their sources: move everything as the reference does, then update.
  const auto shift_of = [](std::int64_t id, int d) { return 0.013 * ((id + d) % 5) - 0.02; };
  std::vector<Seen<D>> before = collect(local.particles);
  for (std::size_t i = 0; i < local.particles.n_local(); ++i)
    for (int d = 0; d < D; ++d) {
      local.particles.x[d][i] += shift_of(local.particles.id[i], d);
      local.particles.v[d][i] += 1.0;
    }
  halo.update(local.particles);
  std::vector<Seen<D>> after = collect(local.particles);
  if (!comm().root()) return;

  std::vector<Key> got, want;
  std::map<std::int64_t, int> owners;
  for (const Seen<D>& s : before) {
    if (s.ghost)
      got.push_back(key_of<D>(s.rank, s.id, s.x));
    else
      ++owners[s.id];
  }
  for (int r = 0; r < comm().size(); ++r) {
    const auto w = expected_ghosts(whole, make_processor_grid<D>(box, dims, r, width), width);
    want.insert(want.end(), w.begin(), w.end());
  }
  std::sort(got.begin(), got.end());
  std::sort(want.begin(), want.end());
  EXPECT_EQ(owners.size(), whole.particles.n_local()) << "combination " << c;
  for (const auto& [id, n] : owners) EXPECT_EQ(n, 1) << "particle " << id << " owned twice";
  EXPECT_EQ(got.size(), want.size()) << "combination " << c;
  EXPECT_TRUE(got == want) << "ghosts differ from the reference, combination " << c << ", "
                           << format_dims<D>(dims);

  // After the update each ghost sits at its source's new position plus the same image shift.
  ASSERT_EQ(before.size(), after.size());
  for (std::size_t k = 0; k < after.size(); ++k) {
    if (!after[k].ghost) continue;
    for (int d = 0; d < D; ++d) {
      EXPECT_NEAR(after[k].x[d] - before[k].x[d], shift_of(after[k].id, d), 1e-12);
      EXPECT_NEAR(after[k].v[d] - before[k].v[d], 1.0, 1e-12);
    }
  }
}

// Particles move (up to 0.45 of a sub-domain width), then the domain step removes those out
// through open faces, wraps, migrates and sorts; each must end on the rank that owns its
// position, once, unchanged, and the lost count must be the total on every rank.
template <int D>
void check_migration(int c) {
  const Box<D> box = box_of<D>(c);
  const double width = 2.6;
  System<D> whole = random_system(box, 400, 300 + c);
  const auto dims = choose_processor_dims<D>(comm().size(), box, width);
  const ProcessorGrid<D> grid = make_processor_grid<D>(box, dims, comm().rank(), width);
  const auto move = [&](System<D>& s) {
    auto& p = s.particles;
    for (std::size_t i = 0; i < p.n_local(); ++i)
      for (int d = 0; d < D; ++d) {
        const double step = 0.45 * width * (((p.id[i] * 31 + 7 * d) % 21) / 10.0 - 1.0);
        double x = p.x[d][i] + step;
        if (box.boundary[d] == Boundary::kReflecting)
          x = std::clamp(x, box.lo[d], box.hi[d]);  // what reflection would keep inside
        p.x[d][i] = x;
      }
  };
  System<D> local = whole;
  keep_owned(local.particles, grid);
  move(local);
  Domain<D> domain(width);
  domain.set_migration(std::make_unique<RankMigration<D>>(comm(), grid));
  const std::int64_t removed = domain.update(local);

  move(whole);
  const std::int64_t reference_removed = remove_escaped(whole);
  wrap_periodic_axes(whole);

  std::int64_t lost[2] = {local.lost, -local.lost};  // max and -min over the ranks
  comm().max_in_place(lost);
  const std::vector<Seen<D>> seen = collect(local.particles);
  if (!comm().root()) return;
  EXPECT_EQ(removed, reference_removed) << "combination " << c;
  EXPECT_EQ(lost[0], reference_removed);
  EXPECT_EQ(-lost[1], reference_removed) << "every rank must know the total";
  std::map<std::int64_t, Seen<D>> by_id;
  for (const Seen<D>& s : seen) {
    EXPECT_FALSE(s.ghost);
    EXPECT_TRUE(by_id.emplace(s.id, s).second) << "particle " << s.id << " on two ranks";
  }
  const auto& p = whole.particles;
  ASSERT_EQ(by_id.size(), p.n_local()) << "combination " << c;
  for (std::size_t i = 0; i < p.n_local(); ++i) {
    const auto it = by_id.find(p.id[i]);
    ASSERT_NE(it, by_id.end()) << "particle " << p.id[i] << " lost in migration";
    EXPECT_EQ(it->second.rank, make_processor_grid<D>(box, dims, 0, width).owner_of(p.position(i)))
        << "particle " << p.id[i] << " on the wrong rank";
    for (int d = 0; d < D; ++d) {
      EXPECT_EQ(it->second.x[d], p.x[d][i]);
      EXPECT_EQ(it->second.v[d], p.v[d][i]);
      EXPECT_EQ(it->second.image[d], p.image[d][i]) << "image flags travel with the particle";
    }
  }
}

TEST(RankHaloMpi, MatchesTheSerialReferenceForEveryBoundaryIn2D) {
  for (int c = 0; c < combinations<2>(); ++c) check_halo<2>(c);
}
TEST(RankHaloMpi, MatchesTheSerialReferenceForEveryBoundaryIn3D) {
  for (int c = 0; c < combinations<3>(); ++c) check_halo<3>(c);
}
TEST(RankMigrationMpi, EveryParticleEndsOnItsOwnerOnceIn2D) {
  for (int c = 0; c < combinations<2>(); ++c) check_migration<2>(c);
}
TEST(RankMigrationMpi, EveryParticleEndsOnItsOwnerOnceIn3D) {
  for (int c = 0; c < combinations<3>(); ++c) check_migration<3>(c);
}

}  // namespace
}  // namespace macromd

// MPI starts before the tests and ends after them; only rank 0 prints, and the exit status is
// the same on every rank.
int main(int argc, char** argv) {
  macromd::MpiSession mpi(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  const macromd::Communicator& comm = macromd::Communicator::world();
  if (!comm.root()) {
    auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  const int result = RUN_ALL_TESTS();
  return comm.any(result != 0) ? 1 : 0;
}
