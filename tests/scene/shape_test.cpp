// Shapes: point-in-shape on and off every boundary, tiling without double counting, polygons of
// either orientation, unions, differences, half-spaces, make_shape errors and volumes.
#include "macromd/scene/shape.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "macromd/core/error.hpp"
#include "macromd/scenario/scenario.hpp"

namespace macromd {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Points on a grid of step h over [lo, hi] (both ends included), so that boundaries are hit.
template <typename F>
void for_grid(double lo, double hi, double h, F&& f) {
  const int n = static_cast<int>(std::round((hi - lo) / h));
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) f(Vec<2>{{lo + i * h, lo + j * h}});
}

ShapeSpec spec_at(std::string type, int line) {
  ShapeSpec s;
  s.type = std::move(type);
  s.origin.table = {"scene.toml", line, 1};
  s.origin.keys["type"] = {"scene.toml", line + 1, 8};
  return s;
}

std::vector<Vec<2>> l_shape_ccw() {
  return {{{0, 0}}, {{2, 0}}, {{2, 1}}, {{1, 1}}, {{1, 2}}, {{0, 2}}};
}

TEST(Shape, BlockIsHalfOpenLoInclusiveHiExclusive) {
  const Block<2> r({{0.0, 1.0}}, {{2.0, 3.0}});
  EXPECT_TRUE(r.contains({{0.0, 1.0}}));
  EXPECT_TRUE(r.contains({{1.0, 2.0}}));
  EXPECT_TRUE(r.contains({{std::nextafter(2.0, 0.0), std::nextafter(3.0, 0.0)}}));
  EXPECT_FALSE(r.contains({{2.0, 2.0}}));
  EXPECT_FALSE(r.contains({{1.0, 3.0}}));
  EXPECT_FALSE(r.contains({{std::nextafter(0.0, -1.0), 2.0}}));
  const Block<3> b({{0, 0, 0}}, {{1, 1, 1}});
  EXPECT_TRUE(b.contains({{0, 0, 0}}));
  EXPECT_FALSE(b.contains({{0.5, 0.5, 1.0}}));
  EXPECT_FALSE(b.contains({{0.5, -1e-300, 0.5}}));
}

TEST(Shape, AdjacentRectanglesTileWithoutDoubleCounting) {
  const Block<2> left({{0, 0}}, {{1, 2}});
  const Block<2> right({{1, 0}}, {{2, 2}});
  const Block<2> whole({{0, 0}}, {{2, 2}});
  for_grid(-0.5, 2.5, 0.125, [&](const Vec<2>& r) {
    const int n = (left.contains(r) ? 1 : 0) + (right.contains(r) ? 1 : 0);
    EXPECT_EQ(n, whole.contains(r) ? 1 : 0) << r[0] << " " << r[1];
  });
}

TEST(Shape, BallIsOpenAtItsRadius) {
  const Ball<2> disc({{1.0, 1.0}}, 2.0);
  EXPECT_TRUE(disc.contains({{1.0, 1.0}}));
  EXPECT_TRUE(disc.contains({{std::nextafter(3.0, 0.0), 1.0}}));
  EXPECT_FALSE(disc.contains({{3.0, 1.0}}));
  EXPECT_FALSE(disc.contains({{1.0, -1.0}}));
  EXPECT_FALSE(disc.contains({{2.5, 2.5}}));  // in the bounding box, outside the disc
  const Ball<3> sphere({{0, 0, 0}}, 1.0);
  EXPECT_TRUE(sphere.contains({{0.5, 0.5, 0.5}}));
  EXPECT_FALSE(sphere.contains({{0.0, 0.0, 1.0}}));
  EXPECT_FALSE(sphere.contains({{0.6, 0.6, 0.6}}));
  const Bounds<3> b = sphere.bounds();
  EXPECT_EQ(b.lo[2], -1.0);
  EXPECT_EQ(b.hi[0], 1.0);
}

TEST(Shape, RingIncludesInnerRadiusExcludesOuterAndTilesWithInnerDisc) {
  const Ring ring({{0, 0}}, 1.0, 2.0);
  EXPECT_FALSE(ring.contains({{0.0, 0.0}}));
  EXPECT_FALSE(ring.contains({{0.5, 0.0}}));
  EXPECT_TRUE(ring.contains({{1.0, 0.0}}));
  EXPECT_TRUE(ring.contains({{0.0, -1.5}}));
  EXPECT_FALSE(ring.contains({{2.0, 0.0}}));
  const Ball<2> core({{0, 0}}, 1.0);
  const Ball<2> whole({{0, 0}}, 2.0);
  for_grid(-2.5, 2.5, 0.125, [&](const Vec<2>& r) {
    const int n = (ring.contains(r) ? 1 : 0) + (core.contains(r) ? 1 : 0);
    EXPECT_EQ(n, whole.contains(r) ? 1 : 0) << r[0] << " " << r[1];
  });
}

TEST(Shape, ConcaveLShapedPolygonEqualsUnionOfTwoBlocksInBothOrientations) {
  // The L = [0,2) x [0,1) ∪ [0,1) x [1,2), compared on a grid that hits every edge and vertex.
  const Block<2> bottom({{0, 0}}, {{2, 1}});
  const Block<2> left({{0, 1}}, {{1, 2}});
  auto ccw = l_shape_ccw();
  auto cw = ccw;
  std::reverse(cw.begin(), cw.end());
  ASSERT_GT(Polygon::signed_area(ccw), 0.0);
  ASSERT_LT(Polygon::signed_area(cw), 0.0);
  for (const auto& vertices : {ccw, cw}) {
    const Polygon l(vertices);
    EXPECT_FALSE(l.contains({{1.5, 1.5}}));  // the notch
    EXPECT_TRUE(l.contains({{0.5, 1.5}}));
    EXPECT_TRUE(l.contains({{1.5, 0.5}}));
    int inside = 0;
    for_grid(-0.5, 2.5, 0.0625, [&](const Vec<2>& r) {
      const bool expected = bottom.contains(r) || left.contains(r);
      EXPECT_EQ(l.contains(r), expected) << r[0] << " " << r[1];
      inside += expected ? 1 : 0;
    });
    EXPECT_GT(inside, 100);
    EXPECT_EQ(*l.exact_volume(unbounded<2>()), 3.0);
  }
}

TEST(Shape, PolygonsSharingAnObliqueEdgeClaimEachPointOnItOnce) {
  // A 3 x 7 rectangle cut along its diagonal; the two triangles list the diagonal in opposite
  // directions, and points on (or within round-off of) it must belong to exactly one.
  const Polygon lower({{{0, 0}}, {{3, 0}}, {{3, 7}}});
  const Polygon upper({{{0, 0}}, {{3, 7}}, {{0, 7}}});
  for (int i = 1; i < 1000; ++i) {
    const double t = i / 1000.0;
    const Vec<2> r{{3.0 * t, 7.0 * t}};
    EXPECT_EQ((lower.contains(r) ? 1 : 0) + (upper.contains(r) ? 1 : 0), 1) << t;
  }
}

TEST(Shape, HalfSpaceContainsItsPlaneAndTheSideAgainstTheNormal) {
  const HalfSpace<2> h({{1.0, 1.0}}, {{1.0, 1.0}});  // x + y <= 2
  EXPECT_TRUE(h.contains({{1.0, 1.0}}));
  EXPECT_TRUE(h.contains({{2.0, 0.0}}));
  EXPECT_TRUE(h.contains({{-5.0, 0.0}}));
  EXPECT_FALSE(h.contains({{1.5, 1.0}}));
  const Bounds<2> b = h.bounds();
  EXPECT_EQ(b.lo[0], -kInf);
  EXPECT_EQ(b.hi[1], kInf);
  const HalfSpace<3> floor({{0, 0, 2}}, {{0, 0, -1}});  // z >= 2
  EXPECT_TRUE(floor.contains({{7, -3, 2}}));
  EXPECT_FALSE(floor.contains({{0, 0, 1.999}}));
  EXPECT_EQ(floor.bounds().lo[2], 2.0);
  EXPECT_EQ(floor.bounds().hi[2], kInf);
  EXPECT_EQ(floor.bounds().lo[0], -kInf);
}

TEST(Shape, UnionContainsWhatAnyPartContains) {
  std::vector<std::unique_ptr<Shape<2>>> parts;
  parts.push_back(std::make_unique<Ball<2>>(Vec<2>{{0, 0}}, 1.0));
  parts.push_back(std::make_unique<Block<2>>(Vec<2>{{2, 2}}, Vec<2>{{3, 4}}));
  const ShapeUnion<2> u(std::move(parts));
  EXPECT_TRUE(u.contains({{0.5, 0.0}}));
  EXPECT_TRUE(u.contains({{2.5, 3.5}}));
  EXPECT_FALSE(u.contains({{1.5, 1.5}}));
  EXPECT_FALSE(u.contains({{3.0, 3.0}}));
  const Bounds<2> b = u.bounds();
  EXPECT_EQ(b.lo[0], -1.0);
  EXPECT_EQ(b.hi[1], 4.0);
}

TEST(Shape, DifferenceOfDiscsIsTheRing) {
  std::vector<std::unique_ptr<Shape<2>>> parts;
  parts.push_back(std::make_unique<Ball<2>>(Vec<2>{{0, 0}}, 2.0));
  parts.push_back(std::make_unique<Ball<2>>(Vec<2>{{0, 0}}, 1.0));
  const ShapeDifference<2> d(std::move(parts));
  const Ring ring({{0, 0}}, 1.0, 2.0);
  for_grid(-2.5, 2.5, 0.125, [&](const Vec<2>& r) {
    EXPECT_EQ(d.contains(r), ring.contains(r)) << r[0] << " " << r[1];
  });
}

TEST(Shape, DifferenceRemovesEveryLaterPart) {
  std::vector<std::unique_ptr<Shape<3>>> parts;
  parts.push_back(std::make_unique<Block<3>>(Vec<3>{{0, 0, 0}}, Vec<3>{{4, 4, 4}}));
  parts.push_back(std::make_unique<Ball<3>>(Vec<3>{{0, 0, 0}}, 1.0));
  parts.push_back(std::make_unique<HalfSpace<3>>(Vec<3>{{0, 0, 3}}, Vec<3>{{0, 0, -1}}));
  const ShapeDifference<3> d(std::move(parts));
  EXPECT_TRUE(d.contains({{2, 2, 2}}));
  EXPECT_FALSE(d.contains({{0.5, 0.5, 0.5}}));  // in the ball
  EXPECT_FALSE(d.contains({{2, 2, 3}}));        // on the removed half-space's plane
  EXPECT_FALSE(d.contains({{5, 2, 2}}));        // outside the block
}

TEST(Shape, MakeShapeBuildsNestedUnionsAndDifferences) {
  ShapeSpec disc = spec_at("disc", 1);
  disc.center = {0, 0};
  disc.radius = 2.0;
  ShapeSpec hole = spec_at("polygon", 5);
  hole.vertices = {{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}};
  ShapeSpec diff = spec_at("difference", 10);
  diff.parts = {disc, hole};
  ShapeSpec rect = spec_at("rectangle", 15);
  rect.lo = {5, 5};
  rect.hi = {6, 6};
  ShapeSpec u = spec_at("union", 20);
  u.parts = {diff, rect};
  const auto shape = make_shape<2>(u);
  EXPECT_FALSE(shape->contains({{0, 0}}));
  EXPECT_TRUE(shape->contains({{1.5, 0}}));
  EXPECT_TRUE(shape->contains({{5.5, 5.5}}));
  EXPECT_FALSE(shape->contains({{4, 4}}));
}

void expect_error_at(const ShapeSpec& spec, int dim, int line) {
  try {
    if (dim == 2)
      (void)make_shape<2>(spec);
    else
      (void)make_shape<3>(spec);
    ADD_FAILURE() << spec.type << " in " << dim << "D did not throw";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "scene.toml") << e.what();
    EXPECT_EQ(e.where().line, line) << e.what();
  }
}

TEST(Shape, MakeShapeRejectsShapesOfTheOtherDimensionAtTheirType) {
  ShapeSpec rect = spec_at("rectangle", 10);
  rect.lo = {0, 0, 0};
  rect.hi = {1, 1, 1};
  expect_error_at(rect, 3, 11);
  ShapeSpec box = spec_at("box", 10);
  box.lo = {0, 0};
  box.hi = {1, 1};
  expect_error_at(box, 2, 11);
  ShapeSpec disc = spec_at("disc", 10);
  disc.center = {0, 0, 0};
  disc.radius = 1;
  expect_error_at(disc, 3, 11);
  ShapeSpec sphere = spec_at("sphere", 10);
  sphere.center = {0, 0};
  sphere.radius = 1;
  expect_error_at(sphere, 2, 11);
  ShapeSpec poly = spec_at("polygon", 10);
  poly.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  expect_error_at(poly, 3, 11);
  ShapeSpec ring = spec_at("ring", 10);
  ring.center = {0, 0, 0};
  ring.radius = 2;
  expect_error_at(ring, 3, 11);
}

TEST(Shape, MakeShapeRejectsInconsistentValuesAtTheirKey) {
  ShapeSpec h = spec_at("half-space", 30);
  h.point = {0, 0};
  h.normal = {0, 0};
  h.origin.keys["normal"] = {"scene.toml", 33, 10};
  expect_error_at(h, 2, 33);
  ShapeSpec ring = spec_at("ring", 30);
  ring.center = {0, 0};
  ring.radius = 1.0;
  ring.inner_radius = 1.0;
  ring.origin.keys["inner_radius"] = {"scene.toml", 34, 1};
  expect_error_at(ring, 2, 34);
  ShapeSpec rect = spec_at("rectangle", 30);
  rect.lo = {0, 2};
  rect.hi = {1, 1};
  rect.origin.keys["hi"] = {"scene.toml", 35, 1};
  expect_error_at(rect, 2, 35);
  ShapeSpec bowtie = spec_at("polygon", 30);
  bowtie.vertices = {{0, 0}, {1, 1}, {1, 0}, {0, 1}};
  bowtie.origin.keys["vertices"] = {"scene.toml", 36, 1};
  expect_error_at(bowtie, 2, 36);
  ShapeSpec empty_union = spec_at("union", 30);  // no parts: at the table
  expect_error_at(empty_union, 3, 30);
  ShapeSpec unknown = spec_at("torus", 30);
  expect_error_at(unknown, 3, 31);
}

TEST(Shape, VolumeIsExactForPrimitivesInsideTheClip) {
  const Bounds<2> big{{{-100, -100}}, {{100, 100}}};
  EXPECT_DOUBLE_EQ(shape_volume(Ball<2>({{0, 0}}, 2.0), big), 4.0 * std::numbers::pi);
  EXPECT_DOUBLE_EQ(shape_volume(Ring({{0, 0}}, 1.0, 2.0), big), 3.0 * std::numbers::pi);
  EXPECT_DOUBLE_EQ(shape_volume(Polygon(l_shape_ccw()), big), 3.0);
  EXPECT_DOUBLE_EQ(shape_volume(Block<2>({{0, 0}}, {{2, 3}}), big), 6.0);
  const Bounds<3> big3{{{-100, -100, -100}}, {{100, 100, 100}}};
  EXPECT_DOUBLE_EQ(shape_volume(Ball<3>({{0, 0, 0}}, 3.0), big3), 36.0 * std::numbers::pi);
  EXPECT_DOUBLE_EQ(shape_volume(Block<3>({{0, 0, 0}}, {{1, 2, 3}}), big3), 6.0);
}

TEST(Shape, VolumeOfClippedShapesAndCompositesMatchesGeometry) {
  // A block clipped exactly; a disc cut in half by the clip; an oblique half-space clipped to
  // the unit square is a triangle; two unit discs a distance 1 apart cover 2 pi - lens.
  const Bounds<2> unit{{{0, 0}}, {{1, 1}}};
  EXPECT_DOUBLE_EQ(shape_volume(Block<2>({{-1, 0.5}}, {{0.5, 3}}), unit), 0.25);
  EXPECT_NEAR(shape_volume(Ball<2>({{0, 0}}, 1.0), Bounds<2>{{{0, -2}}, {{2, 2}}}),
              std::numbers::pi / 2.0, 1e-4);
  EXPECT_NEAR(shape_volume(HalfSpace<2>({{1, 0}}, {{1, 1}}), unit), 0.5, 1e-4);
  EXPECT_DOUBLE_EQ(shape_volume(HalfSpace<2>({{0.25, 0}}, {{1, 0}}), unit), 0.25);
  std::vector<std::unique_ptr<Shape<2>>> parts;
  parts.push_back(std::make_unique<Ball<2>>(Vec<2>{{0, 0}}, 1.0));
  parts.push_back(std::make_unique<Ball<2>>(Vec<2>{{1, 0}}, 1.0));
  const ShapeUnion<2> two(std::move(parts));
  const double lens =
      2.0 * std::acos(0.5) - 0.5 * std::sqrt(3.0);  // 2 r^2 acos(d/2r) - d/2 sqrt(4r^2 - d^2)
  const Bounds<2> big{{{-10, -10}}, {{10, 10}}};
  EXPECT_NEAR(shape_volume(two, big), 2.0 * std::numbers::pi - lens, 1e-3);
  EXPECT_EQ(shape_volume(two, Bounds<2>{{{20, 20}}, {{30, 30}}}), 0.0);
  EXPECT_EQ(shape_volume(HalfSpace<3>({{0, 0, 0}}, {{1, 1, 1}}), unbounded<3>()), kInf);
}

TEST(Shape, VolumeOfSphericalShellIn3DFromDifference) {
  std::vector<std::unique_ptr<Shape<3>>> parts;
  parts.push_back(std::make_unique<Ball<3>>(Vec<3>{{0, 0, 0}}, 2.0));
  parts.push_back(std::make_unique<Ball<3>>(Vec<3>{{0, 0, 0}}, 1.0));
  const ShapeDifference<3> shell(std::move(parts));
  const double exact = 4.0 / 3.0 * std::numbers::pi * (8.0 - 1.0);
  EXPECT_NEAR(shape_volume(shell, unbounded<3>()), exact, 2e-3 * exact);
}

}  // namespace
}  // namespace macromd
