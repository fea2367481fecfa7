// The hexatic order parameter against configurations whose answer is known: a perfect hex
// crystal (1, in any orientation for the local measure), a rotated crystal (global |psi6| is
// rotation-invariant too), a square lattice (4-fold: psi6 of its 4 neighbours is exactly 0
// with r_max between 1 and sqrt 2), and a random gas (near 0 globally).
#include "macromd/analysis/hexatic_order.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace macromd {
namespace {

struct Points {
  std::vector<double> x, y;
};

// rows x columns of a hex lattice of spacing a, rotated by `angle` about the origin.
Points hex(int columns, int rows, double a, double angle = 0.0) {
  Points p;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < columns; ++c) {
      const double x = a * (c + 0.5 * (r % 2)), y = a * std::sqrt(3.0) / 2 * r;
      p.x.push_back(std::cos(angle) * x - std::sin(angle) * y);
      p.y.push_back(std::sin(angle) * x + std::cos(angle) * y);
    }
  return p;
}

HexaticInput input(const Points& p, std::array<double, 2> lo, std::array<double, 2> hi,
                   bool periodic) {
  HexaticInput in;
  in.x = p.x;
  in.y = p.y;
  in.lo = lo;
  in.hi = hi;
  in.periodic = {periodic, periodic};
  return in;
}

TEST(HexaticOrder, PeriodicHexCrystalIsOne) {
  const double a = 1.12;
  const Points p = hex(20, 20, a);
  const HexaticOrder o =
      hexatic_order(input(p, {0.0, 0.0}, {20 * a, 20 * a * std::sqrt(3.0) / 2}, true));
  EXPECT_EQ(o.counted, 400u);
  EXPECT_NEAR(o.global, 1.0, 1e-12);
  EXPECT_NEAR(o.local, 1.0, 1e-12);
}

TEST(HexaticOrder, RotatedCrystalKeepsItsOrderAwayFromItsEdges) {
  const Points p = hex(30, 30, 1.0, 0.3);
  HexaticInput in = input(p, {-40.0, -40.0}, {40.0, 40.0}, false);
  // Count only particles well inside the crystal, whose neighbour shell is complete.
  std::vector<char> inside(p.x.size());
  const Points straight = hex(30, 30, 1.0);
  for (std::size_t i = 0; i < p.x.size(); ++i)
    inside[i] = straight.x[i] > 3 && straight.x[i] < 27 && straight.y[i] > 3 && straight.y[i] < 22;
  in.selected = inside;
  const HexaticOrder o = hexatic_order(in);
  EXPECT_GT(o.counted, 400u);
  EXPECT_NEAR(o.global, 1.0, 1e-12);
  EXPECT_NEAR(o.local, 1.0, 1e-12);
}

TEST(HexaticOrder, SquareLatticeHasNoSixFoldOrder) {
  Points p;
  for (int r = 0; r < 20; ++r)
    for (int c = 0; c < 20; ++c) {
      p.x.push_back(c);
      p.y.push_back(r);
    }
  HexaticInput in = input(p, {0.0, 0.0}, {20.0, 20.0}, true);
  in.r_max = 1.2;
  const HexaticOrder o = hexatic_order(in);
  EXPECT_NEAR(o.local, 0.0, 1e-12);
}

TEST(HexaticOrder, RandomGasIsDisordered) {
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> u(0.0, 60.0);
  Points p;
  for (int i = 0; i < 3000; ++i) {
    p.x.push_back(u(random));
    p.y.push_back(u(random));
  }
  const HexaticOrder o = hexatic_order(input(p, {0.0, 0.0}, {60.0, 60.0}, true));
  EXPECT_LT(o.global, 0.05);  // about 1 / sqrt(3000) times the local magnitude
  EXPECT_LT(o.local, 0.7);
}

}  // namespace
}  // namespace macromd
