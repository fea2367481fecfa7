#include "macromd/render/colormap.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace macromd {
namespace {

double distance(const Rgb& a, const Rgb& b) {
  return std::sqrt((a.r - b.r) * (a.r - b.r) + (a.g - b.g) * (a.g - b.g) +
                   (a.b - b.b) * (a.b - b.b));
}

// Relative luminance of sRGB (linearised, Rec. 709 weights): lightness must rise along a
// sequential map.
double luminance(const Rgb& c) {
  const auto linear = [](double v) {
    return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
  };
  return 0.2126 * linear(c.r) + 0.7152 * linear(c.g) + 0.0722 * linear(c.b);
}

// Reference ends, from matplotlib 3.6.3: viridis(0) = #440154, viridis(1) = #fde725,
// magma(0) = #000004, magma(1) = #fcfdbf; coolwarm(0) = #3b4cc0, coolwarm(1) = #b40426.
TEST(Colormap, EndsMatchMatplotlib) {
  EXPECT_EQ(pack((*Colormap::named("viridis"))(0.0)), 0xff440154u);
  EXPECT_EQ(pack((*Colormap::named("viridis"))(1.0)), 0xfffde725u);
  EXPECT_EQ(pack((*Colormap::named("magma"))(0.0)), 0xff000004u);
  EXPECT_EQ(pack((*Colormap::named("magma"))(1.0)), 0xfffcfdbfu);
  EXPECT_EQ(pack((*Colormap::named("diverging"))(0.0)), 0xff3b4cc0u);
  EXPECT_EQ(pack((*Colormap::named("diverging"))(1.0)), 0xffb40426u);
}

TEST(Colormap, ClampsAndTreatsNanAsLow) {
  const Colormap map = *Colormap::named("viridis");
  EXPECT_EQ(map(-3.0), map(0.0));
  EXPECT_EQ(map(7.0), map(1.0));
  EXPECT_EQ(map(std::nan("")), map(0.0));
}

TEST(Colormap, SequentialMapsGrowLighterMonotonically) {
  for (const char* name : {"viridis", "magma"}) {
    const Colormap map = *Colormap::named(name);
    double previous = -1.0;
    for (int k = 0; k <= 1000; ++k) {
      const double l = luminance(map(k / 1000.0));
      EXPECT_GT(l, previous) << name << " at t = " << k / 1000.0;
      previous = l;
    }
  }
}

TEST(Colormap, DivergingMapIsBlueToNeutralToRed) {
  const Colormap map = *Colormap::named("diverging");
  EXPECT_TRUE(map.diverging());
  EXPECT_FALSE(Colormap::named("viridis")->diverging());
  const Rgb low = map(0.0), middle = map(0.5), high = map(1.0);
  EXPECT_GT(low.b, low.r);
  EXPECT_GT(high.r, high.b);
  // The middle is a light neutral grey (Moreland: #dddddd).
  EXPECT_NEAR(middle.r, middle.b, 0.01);
  EXPECT_GT(middle.g, 0.8);
}

TEST(Colormap, InterpolatesBetweenTableEntries) {
  const Colormap map = *Colormap::named("diverging");  // 33 entries at t = k / 32
  const Rgb a = map(2.0 / 32), b = map(3.0 / 32), mid = map(2.5 / 32);
  EXPECT_NEAR(mid.r, 0.5 * (a.r + b.r), 1e-12);
  EXPECT_NEAR(mid.g, 0.5 * (a.g + b.g), 1e-12);
  EXPECT_NEAR(mid.b, 0.5 * (a.b + b.b), 1e-12);
}

TEST(Colormap, UnknownNameIsRefused) {
  EXPECT_FALSE(Colormap::named("jet").has_value());
  EXPECT_EQ(Colormap::names().size(), 3u);
  for (const auto name : Colormap::names()) EXPECT_TRUE(Colormap::named(name).has_value());
}

TEST(Palette, ColoursAreDistinctAndNotTheToolGreys) {
  for (int a = 0; a < kPaletteSize; ++a) {
    for (int b = a + 1; b < kPaletteSize; ++b)
      EXPECT_GT(distance(categorical_color(a), categorical_color(b)), 0.2) << a << " vs " << b;
    for (const Rgb& grey : {kToolColor, kFixedColor, kFixedRimColor})
      EXPECT_GT(distance(categorical_color(a), grey), 0.2) << a;
  }
  EXPECT_GT(distance(kToolColor, kFixedColor), 0.3);
}

TEST(Palette, RepeatsAfterItsSize) {
  EXPECT_EQ(categorical_color(kPaletteSize + 3), categorical_color(3));
  EXPECT_EQ(categorical_color(-1), categorical_color(0));
}

}  // namespace
}  // namespace macromd
