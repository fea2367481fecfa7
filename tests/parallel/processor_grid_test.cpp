// The processor grid: least halo surface, sub-domains and owners, refusals.
#include "macromd/parallel/processor_grid.hpp"

#include <gtest/gtest.h>

#include "macromd/core/error.hpp"

namespace macromd {
namespace {

template <int D>
Box<D> make_box(const Vec<D>& hi, Boundary b) {
  Box<D> box;
  box.hi = hi;
  box.boundary.fill(b);
  return box;
}

TEST(ProcessorGrid, SquarePeriodicBoxIsCutIntoSquares) {
  const Box<2> box = make_box<2>({20, 20}, Boundary::kPeriodic);
  EXPECT_EQ((choose_processor_dims<2>(4, box, 2.8)), (std::array<int, 2>{2, 2}));
  EXPECT_EQ((choose_processor_dims<2>(2, box, 2.8)), (std::array<int, 2>{1, 2}));
}

TEST(ProcessorGrid, LongBoxIsCutAcrossItsLength) {
  const Box<2> box = make_box<2>({40, 10}, Boundary::kPeriodic);
  EXPECT_EQ((choose_processor_dims<2>(4, box, 2.8)), (std::array<int, 2>{4, 1}));
}

TEST(ProcessorGrid, NonPeriodicUncutAxisHasNoHaloFace) {
  // 24 x 21 with open y: 4x1 has faces only along x (2 * 21 = 42), 2x2 along both (21 + 24).
  Box<2> box = make_box<2>({24, 21}, Boundary::kPeriodic);
  box.boundary[1] = Boundary::kOpen;
  EXPECT_EQ((choose_processor_dims<2>(4, box, 2.8)), (std::array<int, 2>{4, 1}));
}

TEST(ProcessorGrid, CubeTakesEightCubes) {
  const Box<3> box = make_box<3>({12, 12, 12}, Boundary::kPeriodic);
  EXPECT_EQ((choose_processor_dims<3>(8, box, 2.8)), (std::array<int, 3>{2, 2, 2}));
}

TEST(ProcessorGrid, TooManyRanksAreRefusedWithTheLargestCount) {
  const Box<2> box = make_box<2>({10, 10}, Boundary::kPeriodic);
  try {
    (void)choose_processor_dims<2>(16, box, 2.8);
    FAIL() << "16 ranks of a 10 x 10 box with range 2.8 were accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("at most 9 ranks"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)make_processor_grid<2>(box, {4, 1}, 0, 2.8), InputError);
}

TEST(ProcessorGrid, OwnersAndNeighboursFollowTheGrid) {
  Box<3> box = make_box<3>({12, 9, 6}, Boundary::kPeriodic);
  box.boundary[2] = Boundary::kReflecting;
  const ProcessorGrid<3> g = make_processor_grid<3>(box, {3, 1, 2}, 4, 2.5);
  EXPECT_EQ(g.coords, (std::array<int, 3>{1, 0, 1}));
  EXPECT_DOUBLE_EQ(g.lo[0], 4.0);
  EXPECT_DOUBLE_EQ(g.hi[0], 8.0);
  EXPECT_DOUBLE_EQ(g.lo[2], 3.0);
  EXPECT_DOUBLE_EQ(g.hi[2], 6.0);
  EXPECT_EQ(g.owner_of({5.0, 1.0, 4.0}), 4);
  EXPECT_EQ(g.owner_of({11.9, 8.9, 0.1}), 2);
  EXPECT_EQ(g.owner_of({12.0, 1.0, 6.0}), 5);  // the upper faces belong to the last slab
  EXPECT_EQ(g.neighbor(0, +1), 5);
  EXPECT_EQ(g.neighbor(0, -1), 3);
  EXPECT_EQ(g.neighbor(1, +1), 4);   // one rank along a periodic axis: itself
  EXPECT_EQ(g.neighbor(2, +1), -1);  // the reflecting face
  EXPECT_EQ(g.neighbor(2, -1), 1);
}

TEST(ProcessorGrid, ParsesOnlyGridsOfTheDimension) {
  EXPECT_EQ((parse_processor_dims<2>("2x3")), (std::array<int, 2>{2, 3}));
  EXPECT_EQ((parse_processor_dims<3>("1x2x4")), (std::array<int, 3>{1, 2, 4}));
  for (const char* bad : {"2", "2x", "x2", "2x2x2", "0x4", "2xa", "-1x2", ""})
    EXPECT_THROW((void)parse_processor_dims<2>(bad), InputError) << bad;
  EXPECT_EQ(format_dims<3>({2, 1, 3}), "2x1x3");
}

}  // namespace
}  // namespace macromd
