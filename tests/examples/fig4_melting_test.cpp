// Where Fig. 4's slab melts, measured with the hexatic order (analysis/hexatic_order): the
// example's slab, 36 sigma wide and 16 thick, held 30 tau at T by the settling thermostat with
// the projectile parked out of the way. At T = 0.30 (the solid range the example's five
// temperatures are mapped onto, up to 0.294) it is a crystal, |<psi6>| > 0.75 in its interior;
// at T = 0.40 it has melted, |<psi6>| < 0.5. (The example's header lists the whole scan.)
#include <gtest/gtest.h>

#include <cstdio>

#include "examples/example_run.hpp"
#include "macromd/analysis/hexatic_order.hpp"
#include "support/temp_dir.hpp"

namespace macromd::testing {
namespace {

double interior_order(const TempDir& tmp, double t) {
  const ExampleRun run = run_example(
      "fig4-penetration-temperature",
      fmt::format("--set box.hi=[40.32,60] --set body.base.shape.hi=[40.32,3] "
                  "--set body.slab.shape.hi=[40.32,20] --set body.projectile.shape.radius=2 "
                  "--set body.bed.shape.hi=[40.32,4.5] --set body.slab.shape.lo=[0,4.5] "
                  "--set body.bed.temperature={0} "
                  "--set body.projectile.shape.center=[20.16,50] "
                  "--set body.projectile.velocity=[0,0] --set body.slab.temperature={0} "
                  "--set stage.settle.thermostat.temperature={0} --set stage.settle.steps=12000 "
                  "--set stage.shot.steps=1 --set output.trajectory.0.every=100000 "
                  "--set output.image.0.every=100000 --set output.image.0.movie=false",
                  t),
      tmp.path() / fmt::format("T{}", t));
  if (run.frames.size() != 2) {
    ADD_FAILURE() << "expected two frames";
    return 0.0;
  }
  const XyzFrame& last = run.frames.back();
  const XyzColumn* pos = last.find("pos");
  const XyzColumn* group = last.find("group");
  std::vector<double> x(last.n), y(last.n);
  std::vector<char> interior(last.n);
  for (std::size_t i = 0; i < last.n; ++i) {
    x[i] = pos->real[3 * i];
    y[i] = pos->real[3 * i + 1];
    interior[i] = group->text[i] == "slab" && y[i] > 7.0 && y[i] < 16.0;
  }
  HexaticInput in;
  in.x = x;
  in.y = y;
  in.selected = interior;
  in.lo = {0.0, 0.0};
  in.hi = {40.32, 60.0};
  in.periodic = {true, false};
  const HexaticOrder order = hexatic_order(in);
  std::printf("T = %.2f: hexatic order %.3f (local %.3f) over %zu interior particles\n", t,
              order.global, order.local, order.counted);
  return order.counted > 0 ? order.global : 0.0;
}

TEST(Fig4Melting, SlabIsCrystallineAtTheHottestMappedTemperatureAndMeltsAbove) {
  TempDir tmp;
  EXPECT_GT(interior_order(tmp, 0.30), 0.75);
  EXPECT_LT(interior_order(tmp, 0.40), 0.5);
}

}  // namespace
}  // namespace macromd::testing
