// Filling shapes: lattice counts as LAMMPS gives them, densities, nearest-neighbour spacings,
// random fills (count, separation, reproducibility), clipping by the box and input errors.
#include "macromd/scene/fill.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "macromd/core/error.hpp"
#include "macromd/scenario/scenario.hpp"

namespace macromd {
namespace {

template <int D>
Bounds<D> cube(double lo, double hi) {
  Bounds<D> b;
  for (int d = 0; d < D; ++d) {
    b.lo[d] = lo;
    b.hi[d] = hi;
  }
  return b;
}

LatticeSpec lattice_spec(std::string type) {
  LatticeSpec l;
  l.type = std::move(type);
  l.origin.table = {"scene.toml", 40, 1};
  l.origin.keys["type"] = {"scene.toml", 41, 8};
  l.origin.keys["count"] = {"scene.toml", 42, 9};
  return l;
}

template <int D>
double min_pair_distance(const std::vector<Vec<D>>& p) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) best = std::min(best, norm(p[i] - p[j]));
  return best;
}

template <int D>
void expect_inside(const std::vector<Vec<D>>& points, const Shape<D>& shape,
                   const Bounds<D>& clip) {
  for (const Vec<D>& p : points) {
    EXPECT_TRUE(shape.contains(p));
    for (int d = 0; d < D; ++d) {
      EXPECT_LE(clip.lo[d], p[d]);
      EXPECT_LT(p[d], clip.hi[d]);
    }
  }
}

TEST(Fill, HexInTenByTenCellRectangleGivesTheLammpsCount) {
  // LAMMPS: lattice hex 1 scaled to a; region block 0 10 0 10 (lattice units); 2 per cell.
  for (const double a : {1.0, 1.3, 0.7}) {
    const Block<2> rect({{0, 0}}, {{10 * a, 10 * a * std::sqrt(3.0)}});
    LatticeSpec l = lattice_spec("hex");
    l.spacing = a;
    EXPECT_EQ(fill_shape<2>(rect, l, cube<2>(-50, 50), 1, 0).size(), 200u) << a;
  }
  // Corners written with round-off (10 sqrt3 to 11 digits, a hair above the 11th row).
  const Block<2> written({{0, 0}}, {{10, 17.3205080757}});
  LatticeSpec unit = lattice_spec("hex");
  unit.spacing = 1.0;
  EXPECT_EQ(fill_shape<2>(written, unit, cube<2>(-50, 50), 1, 0).size(), 200u);
  // The same from the density 2 / (sqrt3 a^2), a = 1.
  const Block<2> rect({{0, 0}}, {{10, 10 * std::sqrt(3.0)}});
  LatticeSpec l = lattice_spec("hex");
  l.density = 2.0 / std::sqrt(3.0);
  EXPECT_EQ(fill_shape<2>(rect, l, cube<2>(-50, 50), 1, 0).size(), 200u);
}

TEST(Fill, FccInCubeOfNCellsGivesFourNCubed) {
  for (const int n : {2, 3, 4, 5}) {
    const double spacing = 1.1;
    const double a = spacing * std::sqrt(2.0);
    const Block<3> box({{0, 0, 0}}, {{n * a, n * a, n * a}});
    LatticeSpec l = lattice_spec("fcc");
    l.spacing = spacing;
    EXPECT_EQ(fill_shape<3>(box, l, cube<3>(-50, 50), 1, 0).size(),
              static_cast<std::size_t>(4 * n * n * n))
        << n;
  }
}

TEST(Fill, LatticePointsInDiscAndSphereMatchDensityTimesVolume) {
  for (const char* type : {"hex", "square"}) {
    const Ball<2> disc({{0.3, -0.2}}, 20.0);
    LatticeSpec l = lattice_spec(type);
    l.density = 0.8;
    const double expected = 0.8 * std::numbers::pi * 400.0;
    const auto n = static_cast<double>(fill_shape<2>(disc, l, cube<2>(-50, 50), 1, 0).size());
    EXPECT_NEAR(n, expected, 0.02 * expected) << type;
  }
  for (const char* type : {"fcc", "bcc", "sc"}) {
    const Ball<3> sphere({{0.1, 0.2, 0.3}}, 8.0);
    LatticeSpec l = lattice_spec(type);
    l.density = 0.9;
    const double expected = 0.9 * 4.0 / 3.0 * std::numbers::pi * 512.0;
    const auto n = static_cast<double>(fill_shape<3>(sphere, l, cube<3>(-50, 50), 1, 0).size());
    EXPECT_NEAR(n, expected, 0.02 * expected) << type;
  }
}

TEST(Fill, SpacingIsTheNearestNeighbourDistanceForEveryLattice) {
  const double spacing = 1.37;
  for (const char* type : {"hex", "square"}) {
    LatticeSpec l = lattice_spec(type);
    l.spacing = spacing;
    const auto p = fill_shape<2>(Block<2>({{0.1, 0.2}}, {{12, 12}}), l, cube<2>(-50, 50), 1, 0);
    ASSERT_GT(p.size(), 20u);
    EXPECT_NEAR(min_pair_distance(p), spacing, 1e-12) << type;
  }
  for (const char* type : {"sc", "bcc", "fcc"}) {
    LatticeSpec l = lattice_spec(type);
    l.spacing = spacing;
    const auto p =
        fill_shape<3>(Block<3>({{0.1, 0.2, 0.3}}, {{7, 7, 7}}), l, cube<3>(-50, 50), 1, 0);
    ASSERT_GT(p.size(), 50u);
    EXPECT_NEAR(min_pair_distance(p), spacing, 1e-12) << type;
  }
}

// rows = "y" turns the hex lattice by 90 degrees: the same spacing and density, and the
// close-packed rows run along y (a particle's nearest neighbours straight above and below it,
// none straight beside it).
TEST(Fill, HexRowsAlongYTurnTheLatticeByNinetyDegrees) {
  const double spacing = 1.12;
  LatticeSpec l = lattice_spec("hex");
  l.spacing = spacing;
  l.rows = "y";
  const Block<2> rect({{0.0, 0.0}}, {{20 * spacing * std::sqrt(3.0), 30 * spacing}});
  const auto p = fill_shape<2>(rect, l, cube<2>(-100, 100), 1, 0);
  EXPECT_EQ(p.size(), 2u * 20u * 30u);  // two per cell of a sqrt3 by a
  EXPECT_NEAR(min_pair_distance(p), spacing, 1e-12);
  const auto has_neighbour = [&](const Vec<2>& at) {
    for (const Vec<2>& q : p)
      if (norm(q - at) < 1e-9) return true;
    return false;
  };
  const Vec<2> centre = p[p.size() / 2];
  EXPECT_TRUE(has_neighbour(centre + Vec<2>{{0.0, spacing}}));
  EXPECT_FALSE(has_neighbour(centre + Vec<2>{{spacing, 0.0}}));
}

TEST(Fill, LatticeOriginDefaultsToTheShapesLowerCornerAndCanBeGiven) {
  LatticeSpec l = lattice_spec("square");
  l.spacing = 1.0;
  const Block<2> rect({{0.25, 0.5}}, {{3.1, 2.1}});
  const auto p = fill_shape<2>(rect, l, cube<2>(-50, 50), 1, 0);
  ASSERT_EQ(p.size(), 6u);  // x = 0.25, 1.25, 2.25; y = 0.5, 1.5
  EXPECT_EQ(p.front(), (Vec<2>{{0.25, 0.5}}));
  l.origin_point = {0.0, 0.0};
  const auto q = fill_shape<2>(rect, l, cube<2>(-50, 50), 1, 0);
  ASSERT_EQ(q.size(), 6u);  // x = 1, 2, 3; y = 1, 2
  EXPECT_EQ(q.front(), (Vec<2>{{1.0, 1.0}}));
}

TEST(Fill, CrystalCountIsApproximatelyTheRequestedCount) {
  LatticeSpec l = lattice_spec("hex");
  l.count = 1000;
  const auto n =
      static_cast<double>(fill_shape<2>(Ball<2>({{0, 0}}, 15.0), l, cube<2>(-50, 50), 1, 0).size());
  EXPECT_NEAR(n, 1000.0, 30.0);
  LatticeSpec f = lattice_spec("fcc");
  f.count = 2000;
  const auto m = static_cast<double>(
      fill_shape<3>(Ball<3>({{0, 0, 0}}, 6.0), f, cube<3>(-50, 50), 1, 0).size());
  EXPECT_NEAR(m, 2000.0, 60.0);
}

TEST(Fill, RandomGivesExactlyCountPointsInsideAndApart) {
  std::vector<std::unique_ptr<Shape<2>>> parts;
  parts.push_back(std::make_unique<Ball<2>>(Vec<2>{{0, 0}}, 10.0));
  parts.push_back(std::make_unique<Block<2>>(Vec<2>{{-3, -3}}, Vec<2>{{3, 3}}));
  const ShapeDifference<2> shape(std::move(parts));
  LatticeSpec l = lattice_spec("random");
  l.count = 300;
  l.min_distance = 0.8;
  const Bounds<2> clip = cube<2>(-50, 50);
  const auto p = fill_shape<2>(shape, l, clip, 7, 3);
  ASSERT_EQ(p.size(), 300u);
  expect_inside(p, shape, clip);
  EXPECT_GE(min_pair_distance(p), 0.8);

  const Ball<3> sphere({{1, 2, 3}}, 5.0);
  LatticeSpec s = lattice_spec("random");
  s.count = 200;
  s.min_distance = 1.0;
  const auto q = fill_shape<3>(sphere, s, cube<3>(-50, 50), 7, 3);
  ASSERT_EQ(q.size(), 200u);
  expect_inside(q, sphere, cube<3>(-50, 50));
  EXPECT_GE(min_pair_distance(q), 1.0);
}

TEST(Fill, RandomIsReproducibleForASeedAndStreamAndDiffersOtherwise) {
  const Ball<2> disc({{0, 0}}, 8.0);
  LatticeSpec l = lattice_spec("random");
  l.count = 100;
  const Bounds<2> clip = cube<2>(-50, 50);
  const auto a = fill_shape<2>(disc, l, clip, 11, 2);
  const auto b = fill_shape<2>(disc, l, clip, 11, 2);
  const auto other_seed = fill_shape<2>(disc, l, clip, 12, 2);
  const auto other_stream = fill_shape<2>(disc, l, clip, 11, 3);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, other_seed);
  EXPECT_NE(a, other_stream);
  EXPECT_NE(a.front(), other_seed.front());
}

TEST(Fill, RandomByDensityPlacesDensityTimesAreaPoints) {
  LatticeSpec l = lattice_spec("random");
  l.density = 0.5;
  l.min_distance = 0.5;
  const auto p = fill_shape<2>(Ball<2>({{0, 0}}, 6.0), l, cube<2>(-50, 50), 1, 0);
  EXPECT_EQ(p.size(), static_cast<std::size_t>(std::llround(0.5 * std::numbers::pi * 36.0)));
}

TEST(Fill, RandomKeepsMinDistanceAcrossPeriodicFaces) {
  LatticeSpec l = lattice_spec("random");
  l.density = 0.7;
  l.min_distance = 0.9;
  const Bounds<2> box = cube<2>(0, 20);
  const Block<2> everything(box.lo, box.hi);
  const auto p = fill_shape<2>(everything, l, box, 5, 1, {true, false});
  ASSERT_EQ(p.size(), 280u);
  double closest_x_image = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      Vec<2> delta = p[i] - p[j];
      delta[0] -= 20.0 * std::round(delta[0] / 20.0);  // nearest image along periodic x
      closest_x_image = std::min(closest_x_image, norm(delta));
    }
  EXPECT_GE(closest_x_image, 0.9);
  // Without the periodic flag, some pair straddling x = 0 / 20 is closer (same seed).
  const auto q = fill_shape<2>(everything, l, box, 5, 1);
  double closest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < q.size(); ++i)
    for (std::size_t j = i + 1; j < q.size(); ++j) {
      Vec<2> delta = q[i] - q[j];
      delta[0] -= 20.0 * std::round(delta[0] / 20.0);
      closest = std::min(closest, norm(delta));
    }
  EXPECT_LT(closest, 0.9);
}

TEST(Fill, BoxClipsTheShape) {
  // A disc half outside the box: the clipped fill is the unclipped one restricted to the box.
  const Ball<2> disc({{0, 5}}, 4.0);
  const Bounds<2> box{{{0, 0}}, {{10, 10}}};
  for (const char* type : {"hex", "random"}) {
    LatticeSpec l = lattice_spec(type);
    l.origin_point = {0.0, 0.0};
    if (std::string(type) == "hex")
      l.spacing = 0.9;
    else
      l.count = 20;
    const auto clipped = fill_shape<2>(disc, l, box, 5, 0);
    ASSERT_FALSE(clipped.empty());
    expect_inside(clipped, disc, box);
    if (std::string(type) == "hex") {
      std::size_t in_box = 0;
      for (const auto& p : fill_shape<2>(disc, l, cube<2>(-50, 50), 5, 0))
        in_box += p[0] >= 0.0 && p[0] < 10.0 && p[1] >= 0.0 && p[1] < 10.0 ? 1 : 0;
      EXPECT_EQ(clipped.size(), in_box);
    } else {
      EXPECT_EQ(clipped.size(), 20u);
    }
  }
  // A half-space filled up to and including its plane, within the box only.
  LatticeSpec sq = lattice_spec("square");
  sq.spacing = 1.0;
  const auto p = fill_shape<2>(HalfSpace<2>({{5, 0}}, {{1, 0}}), sq, box, 1, 0);
  EXPECT_EQ(p.size(), 60u);  // x = 0 .. 5, y = 0 .. 9
  expect_inside(p, HalfSpace<2>({{5, 0}}, {{1, 0}}), box);
  // The box's upper faces are open (periodic images): an unbounded shape in a box of 4 fcc
  // cells gives 4 x 4^3 points.
  LatticeSpec fcc = lattice_spec("fcc");
  fcc.spacing = std::sqrt(0.5);  // a = 1
  EXPECT_EQ(fill_shape<3>(HalfSpace<3>({{0, 0, 20}}, {{1, 1, 1}}), fcc, cube<3>(0, 4), 1, 0).size(),
            256u);
}

TEST(Fill, ShapeTooSmallForRandomCountThrowsAtCount) {
  LatticeSpec l = lattice_spec("random");
  l.count = 50;
  l.min_distance = 0.8;
  try {
    (void)fill_shape<2>(Ball<2>({{0, 0}}, 1.0), l, cube<2>(-50, 50), 1, 0);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("count"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("too small"), std::string::npos) << e.what();
    EXPECT_EQ(e.where().line, 42);
  }
}

TEST(Fill, LatticeOfTheOtherDimensionOrWithoutOneValueThrowsAtTheLattice) {
  const Ball<3> sphere({{0, 0, 0}}, 2.0);
  LatticeSpec hex = lattice_spec("hex");
  hex.spacing = 1.0;
  try {
    (void)fill_shape<3>(sphere, hex, cube<3>(-5, 5), 1, 0);
    FAIL() << "hex in 3D did not throw";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 41);
  }
  LatticeSpec fcc = lattice_spec("fcc");
  fcc.spacing = 1.0;
  EXPECT_THROW((void)fill_shape<2>(Ball<2>({{0, 0}}, 2.0), fcc, cube<2>(-5, 5), 1, 0), InputError);
  LatticeSpec none = lattice_spec("sc");
  try {
    (void)fill_shape<3>(sphere, none, cube<3>(-5, 5), 1, 0);
    FAIL() << "no value did not throw";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 40);
  }
  LatticeSpec two = lattice_spec("sc");
  two.spacing = 1.0;
  two.density = 1.0;
  EXPECT_THROW((void)fill_shape<3>(sphere, two, cube<3>(-5, 5), 1, 0), InputError);
  LatticeSpec unknown = lattice_spec("diamond");
  unknown.spacing = 1.0;
  EXPECT_THROW((void)fill_shape<3>(sphere, unknown, cube<3>(-5, 5), 1, 0), InputError);
}

}  // namespace
}  // namespace macromd
