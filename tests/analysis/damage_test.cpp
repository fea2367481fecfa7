// Contacts, coordination, damage and fragments against configurations whose answer is known by
// counting: square and simple-cubic lattices, a slab cut in two, half a lattice moved away.
#include "macromd/observe/damage.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "macromd/core/error.hpp"
#include "macromd/observe/contacts.hpp"
#include "macromd/observe/fragments.hpp"
#include "support/test_systems.hpp"

namespace macromd {
namespace {

// A square lattice of spacing 1 (sigma = 1): within 1.5 sigma a particle has its 4 edge and 4
// diagonal neighbours (sqrt 2 = 1.41), not the next shell at 2.
System<2> square_lattice(int nx, int ny, Boundary boundary, double margin = 0.0) {
  System<2> s;
  s.box.lo = {0.0, 0.0};
  s.box.hi = {nx + 2 * margin, ny + 2 * margin};
  s.box.boundary = {boundary, boundary};
  s.pairs = PairTable({Species{"a"}});
  std::int64_t id = 1;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      s.particles.add({margin + i + 0.5, margin + j + 0.5}, {0.0, 0.0}, 0, id++);
  return s;
}

TEST(Contacts, PeriodicSquareLatticeHasFullCoordinationEverywhere) {
  const System<2> s = square_lattice(10, 8, Boundary::kPeriodic);
  DamageTracker<2> tracker(1.5, true);
  tracker.update(s);
  ASSERT_EQ(tracker.coordination().size(), 80u);
  for (std::size_t i = 0; i < 80; ++i) {
    EXPECT_EQ(tracker.coordination()[i], 8.0) << i;
    EXPECT_EQ(tracker.damage()[i], 0.0) << i;
  }
  EXPECT_EQ(tracker.fragments().fragments, 1);
  EXPECT_EQ(tracker.fragments().largest, 80);
}

TEST(Contacts, PeriodicSimpleCubicLatticeHasEighteenContacts) {
  // sc, spacing 1: 6 at distance 1 and 12 at sqrt 2 lie within 1.5; the 8 at sqrt 3 do not.
  System<3> s;
  s.box.hi = {6.0, 5.0, 7.0};
  s.box.boundary = {Boundary::kPeriodic, Boundary::kPeriodic, Boundary::kPeriodic};
  s.pairs = PairTable({Species{"a"}});
  std::int64_t id = 1;
  for (int k = 0; k < 7; ++k)
    for (int j = 0; j < 5; ++j)
      for (int i = 0; i < 6; ++i) s.particles.add({i + 0.5, j + 0.5, k + 0.5}, {}, 0, id++);
  const ContactList c = find_contacts(s, 1.5);
  for (std::size_t i = 0; i < c.size(); ++i) EXPECT_EQ(c.count(i), 18u) << i;
}

TEST(Contacts, MatchBruteForceNearestImagesWithTwoSpecies) {
  System<2> s;
  s.box.hi = {12.0, 9.0};
  s.box.boundary = {Boundary::kPeriodic, Boundary::kReflecting};
  s.pairs = PairTable({Species{"a", 1.0, 1.0, 1.0}, Species{"b", 1.0, 1.0, 1.6}});
  testing::add_random_particles(s, 120, 0.7, 3, 2);
  const double factor = 1.4;
  const ContactList c = find_contacts(s, factor);
  const auto& p = s.particles;
  for (std::size_t i = 0; i < p.n_local(); ++i) {
    std::vector<std::uint32_t> expected;
    for (std::size_t j = 0; j < p.n_local(); ++j) {
      if (j == i) continue;
      double r2 = 0.0;
      for (int d = 0; d < 2; ++d) {
        double dx = p.x[d][i] - p.x[d][j];
        if (s.box.periodic(d)) dx -= s.box.length(d) * std::round(dx / s.box.length(d));
        r2 += dx * dx;
      }
      const double limit = factor * s.pairs(p.species[i], p.species[j]).sigma;
      if (r2 < limit * limit) expected.push_back(static_cast<std::uint32_t>(j));
    }
    const auto row = c.of(i);
    EXPECT_EQ(std::vector<std::uint32_t>(row.begin(), row.end()), expected) << "particle " << i;
  }
}

TEST(Fragments, SlabCutInTwoIsTwoFragments) {
  System<2> s = square_lattice(20, 10, Boundary::kReflecting, 5.0);
  EXPECT_EQ(count_fragments(find_contacts(s, 1.5)).fragments, 1);
  // Move the right half (x > 15) 3 sigma further right: a gap of 4 sigma, no contact across.
  for (std::size_t i = 0; i < s.particles.n_local(); ++i)
    if (s.particles.x[0][i] > 15.0) s.particles.x[0][i] += 3.0;
  const FragmentCount f = count_fragments(find_contacts(s, 1.5));
  EXPECT_EQ(f.fragments, 2);
  EXPECT_EQ(f.largest, 100);
  // A lone particle far away is a fragment of its own.
  s.particles.add({1.0, 1.0}, {}, 0, 1000);
  EXPECT_EQ(count_fragments(find_contacts(s, 1.5)).fragments, 3);
}

TEST(Fragments, LabelsNumberClustersByTheirLowestIndex) {
  ContactList c;  // 0-2, 1-3, 4 alone
  c.start = {0, 1, 2, 3, 4, 4};
  c.partner = {2, 3, 0, 1};
  EXPECT_EQ(fragment_labels(c), (std::vector<std::uint32_t>{0, 1, 0, 1, 2}));
  const FragmentCount f = count_fragments(c);
  EXPECT_EQ(f.fragments, 3);
  EXPECT_EQ(f.largest, 2);
}

TEST(Damage, MovingHalfALatticeAwayDamagesTheBoundaryColumnsOnly) {
  System<2> s = square_lattice(20, 10, Boundary::kReflecting, 5.0);
  DamageTracker<2> tracker(1.5);
  tracker.update(s);  // records the initial contacts
  for (std::size_t i = 0; i < s.particles.n_local(); ++i)
    if (s.particles.x[0][i] > 15.0) s.particles.x[0][i] += 3.0;
  s.step = 100;
  tracker.update(s);
  EXPECT_EQ(tracker.step(), 100);
  const auto& p = s.particles;
  for (std::size_t i = 0; i < p.n_local(); ++i) {
    // Lattice column and row of the particle (before the move).
    const double x0 = p.x[0][i] > 18.0 ? p.x[0][i] - 3.0 : p.x[0][i];
    const int col = static_cast<int>(std::floor(x0 - 5.0));
    const int row = static_cast<int>(std::floor(p.x[1][i] - 5.0));
    const bool edge_row = row == 0 || row == 9;
    // Initial contacts: 8 inside, 5 on an edge row. The columns either side of the cut lose
    // their 3 contacts across it (2 on an edge row).
    const double initial = edge_row ? 5.0 : 8.0;
    const double lost = edge_row ? 2.0 : 3.0;
    if (col == 9 || col == 10) {
      EXPECT_DOUBLE_EQ(tracker.damage()[i], lost / initial) << "col " << col << " row " << row;
      EXPECT_EQ(tracker.coordination()[i], initial - lost);
    } else {
      EXPECT_EQ(tracker.damage()[i], 0.0) << "col " << col << " row " << row;
    }
  }
}

TEST(Damage, FollowsParticlesByIdWhenTheirOrderChanges) {
  System<2> s = square_lattice(6, 6, Boundary::kPeriodic);
  DamageTracker<2> tracker(1.5);
  tracker.update(s);
  // Reverse the storage order: same configuration, so no contact is lost.
  std::vector<std::uint32_t> order(s.particles.n_local());
  for (std::size_t k = 0; k < order.size(); ++k)
    order[k] = static_cast<std::uint32_t>(order.size() - 1 - k);
  s.particles.permute(order);
  tracker.update(s);
  for (const double d : tracker.damage()) EXPECT_EQ(d, 0.0);
}

TEST(Contacts, DistanceOfHalfThePeriodicBoxIsRefused) {
  const System<2> s = square_lattice(4, 10, Boundary::kPeriodic);
  EXPECT_THROW(validate_contact_distance(s.box, s.pairs, 2.0), InputError);
  EXPECT_NO_THROW(validate_contact_distance(s.box, s.pairs, 1.5));
  EXPECT_THROW(validate_contact_distance(s.box, s.pairs, 0.0), InputError);
}

}  // namespace
}  // namespace macromd
