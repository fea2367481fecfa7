// Rendering speed of one snapshot (render/frame_renderer.hpp): 1e6 particles at random
// positions in a 2D box of number density 0.8, coloured by a quantity, drawn at 1920 x 1080.
// Target: <= 1 s per frame. Also timed: the PNG encoding, a zoomed view (discs of ~6 px) and a
// 3D frame (depth sort and sphere shading).
//
//   ./build/release/bench/bench_render_frame [particles] [--png out.png]
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <random>
#include <string>
#include <vector>

#include "macromd/render/frame_renderer.hpp"

namespace {

using macromd::FrameInput;
using macromd::FrameRenderer;
using macromd::RenderSettings;

struct Columns {
  std::array<std::vector<double>, 3> x;
  std::vector<int> species;
  std::vector<double> value;
};

Columns random_particles(std::size_t n, const std::array<double, 3>& length, int dimension) {
  Columns c;
  std::mt19937_64 gen(12345);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  for (int d = 0; d < 3; ++d) c.x[d].resize(n, 0.0);
  c.species.resize(n);
  c.value.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int d = 0; d < dimension; ++d) c.x[d][i] = unit(gen) * length[d];
    c.species[i] = static_cast<int>(i % 2);
    // A speed: |v| of a Maxwell-Boltzmann velocity at T = 1.
    double v2 = 0.0;
    for (int d = 0; d < dimension; ++d) v2 += gauss(gen) * gauss(gen);
    c.value[i] = std::sqrt(v2);
  }
  return c;
}

FrameInput frame_of(const Columns& c, const std::array<double, 3>& length, int dimension) {
  FrameInput in;
  in.dimension = dimension;
  for (int d = 0; d < 3; ++d) in.x[d] = c.x[d];
  in.species = c.species;
  in.species_radius = {0.5, 0.5};
  in.value = c.value;
  in.quantity = "speed";
  in.box_hi = length;
  in.title = fmt::format("bench   {} particles", c.species.size());
  return in;
}

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Median wall-clock time of `repeats` runs of f and the least CPU time of one, in seconds. The
// renderer is single-threaded, so on a machine busy with other work the CPU time is the better
// measure of its own cost.
template <typename F>
std::pair<double, double> timed(int repeats, F&& f) {
  std::vector<double> wall;
  double cpu = INFINITY;
  for (int k = 0; k < repeats; ++k) {
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = cpu_seconds();
    f();
    cpu = std::min(cpu, cpu_seconds() - cpu_start);
    wall.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(wall.begin(), wall.end());
  return {wall[wall.size() / 2], cpu};
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t n = 1'000'000;
  std::string png_path;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--png" && a + 1 < argc) {
      png_path = argv[++a];
    } else {
      n = std::strtoull(argv[a], nullptr, 10);
    }
  }
  const double density = 0.8;
  const double area = static_cast<double>(n) / density;
  const std::array<double, 3> box2 = {std::sqrt(area * 16.0 / 9.0), std::sqrt(area * 9.0 / 16.0),
                                      0.0};
  const Columns c2 = random_particles(n, box2, 2);

  RenderSettings settings;
  settings.width = 1920;
  settings.height = 1080;
  FrameRenderer renderer(settings);
  const FrameInput frame = frame_of(c2, box2, 2);
  const auto [median, cpu] = timed(5, [&] { renderer.render(frame); });
  const auto& layout = renderer.layout();
  fmt::print(
      "2D {} particles, box {:.0f} x {:.0f}, 1920 x 1080, disc radius {:.2f} px: "
      "render {:.3f} s (CPU {:.3f} s)\n",
      n, box2[0], box2[1], 0.5 * layout.pixels_per_unit, median, cpu);
  std::string bytes;
  const auto [encode, encode_cpu] = timed(3, [&] { bytes = renderer.png(); });
  fmt::print("  PNG encoding {:.3f} s (CPU {:.3f} s), {:.1f} MB\n", encode, encode_cpu,
             static_cast<double>(bytes.size()) / 1e6);
  if (!png_path.empty()) renderer.write_png(png_path);

  // The engine keeps particles in cell order (domain/cell_grid.hpp), so in a run the discs
  // arrive in spatial order and their pixels stay in cache; the random order above is the
  // worst case.
  Columns sorted = c2;
  {
    std::vector<std::size_t> order(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = i;
    const auto cell = [&](std::size_t i) {
      return std::pair{static_cast<long>(c2.x[1][i] / 3.0), static_cast<long>(c2.x[0][i] / 3.0)};
    };
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return cell(a) < cell(b); });
    for (std::size_t k = 0; k < n; ++k) {
      for (int d = 0; d < 2; ++d) sorted.x[d][k] = c2.x[d][order[k]];
      sorted.value[k] = c2.value[order[k]];
    }
  }
  const FrameInput sorted_frame = frame_of(sorted, box2, 2);
  const auto [cell_median, cell_cpu] = timed(5, [&] { renderer.render(sorted_frame); });
  fmt::print(
      "  same particles in cell order (as the engine stores them): render {:.3f} s "
      "(CPU {:.3f} s)\n",
      cell_median, cell_cpu);

  RenderSettings zoom = settings;
  zoom.view = std::array<double, 4>{0.0, 0.0, box2[0] / 10.0, box2[1] / 10.0};
  FrameRenderer zoomed(zoom);
  const auto [zoom_median, zoom_cpu] = timed(5, [&] { zoomed.render(frame); });
  fmt::print(
      "  zoomed to a tenth of the box ({} discs of radius {:.1f} px): render {:.3f} s "
      "(CPU {:.3f} s)\n",
      zoomed.layout().drawn, 0.5 * zoomed.layout().pixels_per_unit, zoom_median, zoom_cpu);

  const double side = std::cbrt(static_cast<double>(n) / density);
  const std::array<double, 3> box3 = {side, side, side};
  const Columns c3 = random_particles(n, box3, 3);
  RenderSettings s3 = settings;
  s3.projection = *macromd::direction_projection({1.0, -0.8, 0.6});
  FrameRenderer r3(s3);
  const FrameInput f3 = frame_of(c3, box3, 3);
  const auto [m3, cpu3] = timed(3, [&] { r3.render(f3); });
  fmt::print(
      "3D {} particles, cube {:.0f}, disc radius {:.2f} px: render {:.3f} s (CPU {:.3f} s)\n", n,
      side, 0.5 * r3.layout().pixels_per_unit, m3, cpu3);
  return 0;
}
