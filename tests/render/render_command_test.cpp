// `macromd render RUN_DIR` through the real binary: a finished run's extended XYZ trajectory
// drawn again, checked pixel by pixel (read back with cairo's PNG reader): the image has the
// size asked for, each body appears in its colour where it is relative to the others, frames
// are chosen or all rendered (with a movie), and bad requests exit 2 naming what is wrong.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "macromd/render/colormap.hpp"
#include "macromd/render/frame_renderer.hpp"
#include "macromd/render/snapshot_observer.hpp"
#include "render/render_test_support.hpp"
#include "support/run_macromd.hpp"

namespace macromd {
namespace {

namespace fs = std::filesystem;
using testing::run_macromd;

// A slab of species a (lower left), a lone particle of species b (right) and a tool (upper
// right); three trajectory frames at steps 0, 10, 20.
const char* kScenario = R"([simulation]
name = "redraw"
dimension = 2
[[stage]]
steps = 20
[box]
hi = [40.0, 24.0]
boundary = ["periodic", "reflecting"]
[[species]]
name = "a"
[[species]]
name = "b"
[[body]]
name = "slab"
species = "a"
shape = { type = "rectangle", lo = [2.0, 2.0], hi = [14.0, 10.0] }
lattice = { type = "hex", spacing = 1.12 }
[[body]]
name = "lone"
species = "b"
shape = { type = "disc", center = [30.0, 6.0], radius = 0.3 }
lattice = { type = "square", spacing = 1.0, origin = [30.0, 6.0] }
[[body]]
name = "tool"
species = "a"
role = "tool"
velocity = [0.0, -0.1]
shape = { type = "rectangle", lo = [20.0, 14.0], hi = [36.0, 20.0] }
lattice = { type = "square", spacing = 1.12 }
[output]
thermo = 10
[[output.trajectory]]
every = 10
columns = ["id", "species", "group", "position", "velocity", "potential_energy"]
)";

struct Blob {  // the pixels of one colour
  int count = 0;
  double x = 0, y = 0;  // centroid
  int x_lo = 1 << 30, x_hi = -1, y_lo = 1 << 30, y_hi = -1;
};

// Where the particles are drawn in a `width` x `height` frame of this scenario: the layout
// depends only on the size and the strings shown (frame_renderer.hpp), so a frame with the same
// legend tells, without the binary's help, which pixels are the plot and which the legend.
PixelRect plot_area(int width, int height) {
  RenderSettings settings;
  settings.width = width;
  settings.height = height;
  FrameRenderer renderer(settings);
  const std::vector<double> x = {1.0, 2.0}, y = {1.0, 1.0};
  const std::vector<int> species = {0, 1};
  const std::vector<ParticleStyle> style = {ParticleStyle::kFree, ParticleStyle::kTool};
  FrameInput in;
  in.x = {x, y, {}};
  in.species = species;
  in.species_radius = {0.5, 0.5};
  in.category = species;
  in.category_names = {"a", "b"};
  in.style = style;
  in.box_hi = {40.0, 24.0, 0.0};
  in.title = "redraw   step 20   t = 0.1";
  return renderer.render(in).plot;
}

Blob blob_of(const testing::PngImage& image, std::uint32_t color) {
  const PixelRect plot = plot_area(image.width, image.height);
  Blob b;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (plot.contains(x + 0.5, y + 0.5) &&
          testing::color_difference(image.at(x, y), color) <= 2) {
        ++b.count;
        b.x += x;
        b.y += y;
        b.x_lo = std::min(b.x_lo, x);
        b.x_hi = std::max(b.x_hi, x);
        b.y_lo = std::min(b.y_lo, y);
        b.y_hi = std::max(b.y_hi, y);
      }
  if (b.count > 0) {
    b.x /= b.count;
    b.y /= b.count;
  }
  return b;
}

class RenderCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    std::ofstream(dir_.file("redraw.toml")) << kScenario;
    const auto r = run_macromd("run " + dir_.file("redraw.toml") + " --out " + run_ + " --quiet");
    ASSERT_EQ(r.status, 0) << r.output;
  }
  testing::ScratchDir dir_;
  std::string run_ = dir_.file("run");
};

// The bodies of kScenario in their colours and relative places, in a 640 x 400 frame.
void expect_bodies_in_place(const std::string& png) {
  const auto image = testing::read_png(png);
  ASSERT_TRUE(image.ok) << png;
  EXPECT_EQ(image.width, 640);
  EXPECT_EQ(image.height, 400);
  const Blob slab = blob_of(image, pack(categorical_color(0)));
  const Blob lone = blob_of(image, pack(categorical_color(1)));
  const Blob tool = blob_of(image, pack(kToolColor));
  ASSERT_GT(slab.count, 100);
  ASSERT_GT(lone.count, 4);
  ASSERT_GT(tool.count, 100);
  // Slab about 12 + 1 sigma wide, tool 16 + 1: the same pixels per sigma in both.
  const double per_sigma = (slab.x_hi - slab.x_lo) / 12.9;
  EXPECT_NEAR((tool.x_hi - tool.x_lo) / per_sigma, 16.5, 1.0);
  // Centres: slab (8, 6), lone particle (30, 6), tool (28, 17 - 0.1 x 0.1 travel); y is down.
  EXPECT_NEAR((lone.x - slab.x) / per_sigma, 22.0, 0.7);
  EXPECT_NEAR((lone.y - slab.y) / per_sigma, 0.0, 0.7);
  EXPECT_NEAR((tool.x - slab.x) / per_sigma, 20.0, 0.7);
  EXPECT_NEAR((slab.y - tool.y) / per_sigma, 11.0, 0.7);
  // The lone particle is a disc of diameter sigma.
  EXPECT_NEAR((lone.x_hi - lone.x_lo + 1) / per_sigma, 1.0, 0.25);
}

TEST_F(RenderCommand, LastFrameBySpeciesHasEveryBodyInItsColourAndPlace) {
  const auto r = run_macromd("render " + run_ + " --size 640x400");
  ASSERT_EQ(r.status, 0) << r.output;
  expect_bodies_in_place(run_ + "/render/frame_000000020.png");
}

TEST_F(RenderCommand, ReadsLammpsDumpAndVtuTrajectoriesToo) {
  for (const std::string format : {"lammps-dump", "vtu"}) {
    std::string text = kScenario;
    text.replace(text.find("[[output.trajectory]]\n"), 22,
                 "[[output.trajectory]]\nformat = \"" + format + "\"\n");
    std::ofstream(dir_.file(format + ".toml")) << text;
    const std::string run = dir_.file(format);
    ASSERT_EQ(
        run_macromd("run " + dir_.file(format + ".toml") + " --out " + run + " --quiet").status, 0);
    const auto r = run_macromd("render " + run + " --size 640x400 --frame 2");
    ASSERT_EQ(r.status, 0) << format << "\n" << r.output;
    expect_bodies_in_place(run + "/render/frame_000000020.png");
    const auto speed = run_macromd("render " + run + " --frame 2 --color-by kinetic_energy");
    EXPECT_EQ(speed.status, 0) << format << "\n" << speed.output;
  }
}

TEST_F(RenderCommand, FrameAndColourChosenOnTheCommandLine) {
  const auto r = run_macromd("render " + run_ +
                             " --frame 0 --color-by potential_energy "
                             "--colormap magma --size 320x200 --out " +
                             dir_.file("pe"));
  ASSERT_EQ(r.status, 0) << r.output;
  const auto image = testing::read_png(dir_.file("pe/frame_000000000.png"));
  ASSERT_TRUE(image.ok);
  EXPECT_EQ(image.width, 320);
  EXPECT_EQ(image.height, 200);
  // The lone particle has no neighbours: potential energy 0, the top of the range (bright end
  // of magma), while the slab's bound particles are below it. No species colours remain.
  EXPECT_GT(blob_of(image, pack(Colormap::named("magma").value()(1.0))).count, 4);
  EXPECT_EQ(blob_of(image, pack(categorical_color(0))).count, 0);
  EXPECT_EQ(blob_of(image, pack(categorical_color(1))).count, 0);
}

TEST_F(RenderCommand, AllFramesAndAMovie) {
  const auto r = run_macromd("render " + run_ + " --all --color-by speed --size 200x120");
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* name : {"frame_000000000.png", "frame_000000010.png", "frame_000000020.png"}) {
    const auto image = testing::read_png(run_ + "/render/" + name);
    EXPECT_TRUE(image.ok) << name;
    EXPECT_EQ(image.width, 200) << name;
  }
  EXPECT_TRUE(fs::exists(run_ + "/render/movie.mp4")) << r.output;  // ffmpeg: scripts/setup
  EXPECT_GT(fs::file_size(run_ + "/render/movie.mp4"), 0u);
}

// The row of the plot with the most pixels of the walls' line colour (render/overlay_drawing).
int wall_row(const testing::PngImage& image) {
  const PixelRect plot = plot_area(image.width, image.height);
  const std::uint32_t line = 0xff1f1f1fu;  // 0.12 grey
  int best = -1, best_count = 0;
  for (int y = 0; y < image.height; ++y) {
    int count = 0;
    for (int x = 0; x < image.width; ++x)
      count +=
          plot.contains(x + 0.5, y + 0.5) && testing::color_difference(image.at(x, y), line) <= 3;
    if (count > best_count) best = y, best_count = count;
  }
  EXPECT_GT(best_count, image.width / 2) << "no wall line across the plot";
  return best;
}

// A ceiling that moves down 1 sigma in its first 10 steps and then stops: `macromd render` draws
// it where the run had it at each frame (frames at steps 0, 10, 20).
TEST_F(RenderCommand, DrawsEachWallWhereItStoodAtTheFrame) {
  std::string text = kScenario;
  text.insert(text.find("dimension = 2\n") + 14, "timestep = 0.005\n");
  text +=
      "[[wall]]\nname = \"lid\"\naxis = \"y\"\nposition = 23.0\nside = \"hi\"\n"
      "kind = \"reflecting\"\nvelocity = -20.0\nstop = 0.05\n";
  std::ofstream(dir_.file("lid.toml")) << text;
  const std::string run = dir_.file("lid");
  ASSERT_EQ(run_macromd("run " + dir_.file("lid.toml") + " --out " + run + " --quiet").status, 0);
  const auto r = run_macromd("render " + run + " --all --no-movie --size 640x400");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto first = testing::read_png(run + "/render/frame_000000000.png");
  const auto middle = testing::read_png(run + "/render/frame_000000010.png");
  const auto last = testing::read_png(run + "/render/frame_000000020.png");
  ASSERT_TRUE(first.ok && middle.ok && last.ok);
  const Blob slab = blob_of(last, pack(categorical_color(0)));
  const double per_sigma = (slab.x_hi - slab.x_lo) / 12.9;
  // y is down in the picture: the lid 1 sigma lower is per_sigma rows further down.
  EXPECT_NEAR(wall_row(middle) - wall_row(first), per_sigma, 1.5);
  EXPECT_EQ(wall_row(last), wall_row(middle)) << "the lid stopped at t = 0.05";
}

TEST(RenderCommandHelp, ListsItsOptions) {
  const auto r = run_macromd("render --help");
  EXPECT_EQ(r.status, 0) << r.output;
  for (const char* option : {"--frame", "--all", "--color-by", "--size", "--out", "--colormap"})
    EXPECT_NE(r.output.find(option), std::string::npos) << option << "\n" << r.output;
}

// The title line the run's images and `macromd render` share: SI time when the unit is known.
TEST(FrameTitle, ShowsTheSiTimeWhenUnitsAreSet) {
  EXPECT_EQ(frame_title("slab", 200, 1.0, 0.0), "slab   step 200   t = 1");
  EXPECT_EQ(frame_title("slab", 200, 60.0, 329.1e-9), "slab   step 200   t = 60 (19.75 µs)");
  OutputSpec spec;
  spec.format = "png";
  spec.every = 10;
  spec.columns = {"species"};
  spec.options["size"] = "[320, 200]";
  testing::ScratchDir dir;
  auto observer = make_image_writer<2>(spec, dir.path().string(), "slab", 2e-3);
  System<2> system;
  system.box.hi = {10.0, 10.0};
  system.pairs = PairTable({Species{"a", 1.0, 1.0, 1.0}});
  system.particles.add({5.0, 5.0}, {0.0, 0.0}, 0, 1);
  system.step = 100;
  system.time = 0.5;
  const std::array<std::vector<double>, 2> v = {std::vector<double>{0.0}, std::vector<double>{0.0}};
  StepInfo<2> info;
  info.velocity = &v;
  observer->observe(system, info);
  const auto& snapshot = dynamic_cast<SnapshotObserver<2>&>(*observer);
  EXPECT_NE(snapshot.renderer().layout().find_label("slab   step 100   t = 0.5 (1 ms)"), nullptr);
}

TEST_F(RenderCommand, BadRequestsExitTwoNamingWhatIsWrong) {
  const struct {
    std::string arguments, message;
  } cases[] = {
      {"render " + run_ + " --frame 3", "--frame 3: the run has frames 0..2"},
      {"render " + run_ + " --color-by temperature",
       "available: species, group, potential_energy, speed, kinetic_energy"},
      {"render " + run_ + " --size 640", "--size: '640' is not WIDTHxHEIGHT"},
      {"render " + run_ + " --size 8x8", "16 ... 16384 each"},
      {"render " + run_ + " --colormap virdis", "unknown colormap 'virdis'"},
      {"render " + dir_.file("nothing"), "is not a run directory"},
      {"render " + run_ + " --frame 1 --all", "excludes"},
      {"render " + run_ + " --out " + run_ + "/manifest.json/frames", "--out: cannot create"},
  };
  for (const auto& c : cases) {
    const auto r = run_macromd(c.arguments);
    EXPECT_EQ(r.status, 2) << c.arguments << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.arguments << "\n" << r.output;
  }
  EXPECT_FALSE(fs::exists(run_ + "/render"));

  // A run that wrote no trajectory.
  std::string text = kScenario;
  text = text.substr(0, text.find("[[output.trajectory]]"));
  std::ofstream(dir_.file("bare.toml")) << text;
  ASSERT_EQ(
      run_macromd("run " + dir_.file("bare.toml") + " --out " + dir_.file("bare") + " --quiet")
          .status,
      0);
  const auto r = run_macromd("render " + dir_.file("bare"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("no trajectory in the run directory"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace macromd
