#include "macromd/render/snapshot_observer.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "macromd/core/error.hpp"
#include "macromd/render/movie.hpp"
#include "render/render_test_support.hpp"

namespace macromd {
namespace {

using testing::hex;
using testing::read_png;
using testing::ScratchDir;

OutputSpec image_spec(std::string color_by = "species",
                      std::map<std::string, std::string> extra = {}) {
  OutputSpec spec;
  spec.format = "png";
  spec.every = 10;
  spec.columns = {std::move(color_by)};
  // What the scenario parser writes for every image output.
  spec.options = {{"colormap", "\"viridis\""}, {"size", "[96, 64]"}};
  for (auto& [k, v] : extra) spec.options[k] = v;
  spec.origin.table = {"scenario.toml", 40, 1};
  int line = 41;
  for (const auto& [k, v] : spec.options) spec.origin.keys[k] = {"scenario.toml", line++, 1};
  spec.origin.keys["color_by"] = {"scenario.toml", 60, 12};
  return spec;
}

// A small 2D system: a free slab of two species, a fixed floor and a tool.
System<2> small_system() {
  System<2> s;
  s.box.lo = {{0.0, 0.0}};
  s.box.hi = {{12.0, 8.0}};
  s.pairs = PairTable({{"metal", 1.0, 1.0, 1.0}, {"glass", 2.0, 1.0, 1.2}});
  s.groups = {Group<2>{}, Group<2>{"floor", Motion::kFixed}, Group<2>{"tool", Motion::kKinematic}};
  std::int64_t id = 1;
  for (int i = 0; i < 10; ++i) s.particles.add({{1.0 + i, 1.0}}, {}, 0, id++, 1);
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 4; ++j)
      s.particles.add({{1.0 + i, 2.0 + j}}, {{0.1 * i, 0.0}}, i % 2, id++, 0);
  for (int i = 0; i < 4; ++i) s.particles.add({{4.0 + i, 7.0}}, {{0.0, -1.0}}, 0, id++, 2);
  for (std::size_t i = 0; i < s.particles.n_local(); ++i) s.particles.pe[i] = -1.0 - 0.01 * i;
  return s;
}

SnapshotObserver<2>& as_snapshot(const std::unique_ptr<Observer<2>>& o) {
  return dynamic_cast<SnapshotObserver<2>&>(*o);
}

void observe_at(Observer<2>& o, System<2>& s, std::int64_t step,
                const Columns<2>* velocity = nullptr) {
  s.step = step;
  s.time = 0.005 * static_cast<double>(step);
  StepInfo<2> info;
  info.dt = 0.005;
  info.velocity = velocity;
  o.observe(s, info);
}

TEST(SnapshotObserver, WritesFramesNamedByStep) {
  ScratchDir dir;
  System<2> system = small_system();
  auto observer = make_image_writer<2>(image_spec("species", {{"movie", "false"}}),
                                       dir.path().string(), "slab");
  EXPECT_EQ(observer->interval(), 10);
  EXPECT_FALSE(observer->needs_state());
  for (const std::int64_t step : {0, 10, 1234567}) observe_at(*observer, system, step);
  observer->finish(system);
  for (const char* name : {"frame_000000000.png", "frame_000000010.png", "frame_001234567.png"}) {
    const auto png = read_png((dir.path() / "images" / name).string());
    ASSERT_TRUE(png.ok) << name;
    EXPECT_EQ(png.width, 96);
    EXPECT_EQ(png.height, 64);
  }
  EXPECT_EQ(as_snapshot(observer).frames().size(), 3u);
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "movie.mp4"));  // movie = false
  // Nothing half-written is left behind.
  for (const auto& entry : std::filesystem::directory_iterator(dir.path() / "images"))
    EXPECT_EQ(entry.path().extension(), ".png") << entry.path();
  EXPECT_EQ(SnapshotObserver<2>::frame_name(42), "frame_000000042.png");
}

TEST(SnapshotObserver, TitleNamesScenarioStepAndTime) {
  ScratchDir dir;
  System<2> system = small_system();
  auto observer = make_image_writer<2>(image_spec("species", {{"size", "[640, 400]"}}),
                                       dir.path().string(), "slab");
  observe_at(*observer, system, 200);
  EXPECT_NE(as_snapshot(observer).renderer().layout().find_label("slab   step 200   t = 1"),
            nullptr);
  auto titled =
      make_image_writer<2>(image_spec("species", {{"title", "\"Fig. 2\""}, {"size", "[640, 400]"}}),
                           dir.path().string(), "slab");
  observe_at(*titled, system, 200);
  EXPECT_NE(as_snapshot(titled).renderer().layout().find_label("Fig. 2   step 200   t = 1"),
            nullptr);
}

TEST(SnapshotObserver, ToolsAndFixedGroupsAreGreyAndSpeciesInTheLegend) {
  ScratchDir dir;
  System<2> system = small_system();
  auto observer = make_image_writer<2>(image_spec("species", {{"size", "[640, 400]"}}),
                                       dir.path().string(), "slab");
  observe_at(*observer, system, 0);
  const FrameRenderer& r = as_snapshot(observer).renderer();
  const auto at = [&](double x, double y) {
    const auto p = r.layout().to_pixel(x, y);
    return hex(r.pixel(static_cast<int>(p[0]), static_cast<int>(p[1])));
  };
  EXPECT_EQ(at(3.0, 1.0), hex(pack(kFixedColor)));           // floor
  EXPECT_EQ(at(5.0, 7.0), hex(pack(kToolColor)));            // tool
  EXPECT_EQ(at(1.0, 2.0), hex(pack(categorical_color(0))));  // metal
  EXPECT_EQ(at(2.0, 2.0), hex(pack(categorical_color(1))));  // glass
  for (const char* name : {"metal", "glass", "fixed", "tool"})
    EXPECT_NE(r.layout().find_label(name), nullptr) << name;

  auto plain = make_image_writer<2>(
      image_spec("group", {{"size", "[640, 400]"}, {"highlight_tools", "false"}}),
      dir.path().string(), "slab");
  observe_at(*plain, system, 0);
  const FrameRenderer& g = as_snapshot(plain).renderer();
  const auto p = g.layout().to_pixel(5.0, 7.0);
  EXPECT_EQ(hex(g.pixel(static_cast<int>(p[0]), static_cast<int>(p[1]))),
            hex(pack(categorical_color(2))));         // the tool as group 2
  EXPECT_NE(g.layout().find_label("tool"), nullptr);  // the group's name
}

TEST(SnapshotObserver, ColoursBySpeedFromWholeStepVelocities) {
  ScratchDir dir;
  System<2> system = small_system();
  auto observer = make_image_writer<2>(
      image_spec("speed", {{"highlight_tools", "false"}, {"size", "[320, 200]"}}),
      dir.path().string(), "slab");
  EXPECT_TRUE(observer->needs_state());
  Columns<2> v;
  const std::size_t n = system.particles.n_local();
  v[0].assign(n, 0.0);
  v[1].assign(n, 0.0);
  v[0][3] = 3.0;
  v[1][3] = 4.0;  // |v| = 5; the stored half-step velocities peak at 1
  observe_at(*observer, system, 10, &v);
  const FrameLayout& layout = as_snapshot(observer).renderer().layout();
  EXPECT_EQ(layout.range[0], 0.0);
  EXPECT_EQ(layout.range[1], 5.0);
  EXPECT_NE(layout.find_label("speed"), nullptr);
}

TEST(SnapshotObserver, KineticAndPotentialEnergyColourings) {
  ScratchDir dir;
  System<2> system = small_system();
  auto ke = make_image_writer<2>(image_spec("kinetic_energy", {{"highlight_tools", "false"}}),
                                 dir.path().string(), "slab");
  Columns<2> v;
  const std::size_t n = system.particles.n_local();
  v[0].assign(n, 1.0);
  v[1].assign(n, 0.0);
  observe_at(*ke, system, 10, &v);
  // 1/2 m v^2 with m = 1 (metal) and 2 (glass).
  const FrameLayout& k = as_snapshot(ke).renderer().layout();
  EXPECT_EQ(k.range[0], 0.5);
  EXPECT_EQ(k.range[1], 1.0);
  auto pe = make_image_writer<2>(
      image_spec("potential_energy", {{"range", "[-2, 0]"}, {"colormap", "\"diverging\""}}),
      dir.path().string(), "slab");
  observe_at(*pe, system, 10, &v);
  EXPECT_EQ(as_snapshot(pe).renderer().layout().range[0], -2.0);
  EXPECT_NE(as_snapshot(pe).renderer().layout().find_label("potential energy"), nullptr);
}

TEST(SnapshotObserver, ThreeDimensionalViewAndSlice) {
  ScratchDir dir;
  System<3> s;
  s.box.lo = {{0.0, 0.0, 0.0}};
  s.box.hi = {{6.0, 6.0, 6.0}};
  s.pairs = PairTable({{"a", 1.0, 1.0, 1.0}});
  std::int64_t id = 1;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j)
      for (int k = 0; k < 5; ++k) s.particles.add({{0.5 + i, 0.5 + j, 0.5 + k}}, {}, 0, id++);
  auto observer = make_image_writer<3>(
      image_spec("species", {{"view_direction", "\"x\""}, {"slice", "[1.0, 3.0]"}}),
      dir.path().string(), "cube");
  StepInfo<3> info;
  observer->observe(s, info);
  const auto& snapshot = dynamic_cast<SnapshotObserver<3>&>(*observer);
  EXPECT_EQ(snapshot.renderer().layout().drawn, 50u);  // x = 1.5 and 2.5
  EXPECT_TRUE(read_png((dir.path() / "images" / "frame_000000000.png").string()).ok);
}

TEST(SnapshotObserver, MovieIsMadeWhenFfmpegExists) {
  // scripts/setup installs ffmpeg: its absence is a broken set-up, not a reason to skip.
  ASSERT_TRUE(find_program("ffmpeg")) << "ffmpeg is not installed: apt-get install ffmpeg";
  ScratchDir dir;
  System<2> system = small_system();
  // An odd size: the movie is padded to even dimensions for yuv420p.
  auto observer = make_image_writer<2>(image_spec("species", {{"size", "[97, 65]"}}),
                                       dir.path().string(), "slab");
  for (const std::int64_t step : {0, 10, 20}) observe_at(*observer, system, step);
  observer->finish(system);
  const auto movie = dir.path() / "movie.mp4";
  ASSERT_TRUE(std::filesystem::exists(movie));
  EXPECT_GT(std::filesystem::file_size(movie), 0u);
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "movie.mp4.tmp"));
  if (const auto ffprobe = find_program("ffprobe")) {
    const std::string command =
        *ffprobe +
        " -v error -select_streams v:0 -count_frames -show_entries "
        "stream=codec_name,pix_fmt,width,height,nb_read_frames -of csv=p=0 '" +
        movie.string() + "'";
    std::FILE* pipe = ::popen(command.c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    char line[256] = {};
    ASSERT_NE(std::fgets(line, sizeof line, pipe), nullptr);
    ::pclose(pipe);
    EXPECT_EQ(std::string(line), "h264,98,66,yuv420p,3\n");
  }
}

TEST(SnapshotObserver, MissingFfmpegIsOneLineOnStderrNotAFailure) {
  ScratchDir dir;
  ScratchDir empty_path;  // a PATH in which nothing is found
  System<2> system = small_system();
  auto observer = make_image_writer<2>(image_spec(), dir.path().string(), "slab");
  for (const std::int64_t step : {0, 10}) observe_at(*observer, system, step);
  const char* old = std::getenv("PATH");
  const std::string saved = old ? old : "";
  ::setenv("PATH", (empty_path.path() / "nothing").c_str(), 1);
  ::testing::internal::CaptureStderr();
  EXPECT_NO_THROW(observer->finish(system));
  const std::string said = ::testing::internal::GetCapturedStderr();
  ::setenv("PATH", saved.c_str(), 1);
  EXPECT_EQ(said, "ffmpeg not found: frames are in images/, no movie made\n");
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "movie.mp4"));
}

TEST(SnapshotObserver, OneFrameMakesNoMovie) {
  ScratchDir dir;
  System<2> system = small_system();
  auto observer = make_image_writer<2>(image_spec(), dir.path().string(), "slab");
  observe_at(*observer, system, 0);
  ::testing::internal::CaptureStderr();
  observer->finish(system);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "movie.mp4"));
}

TEST(SnapshotObserver, OtherFramesFolderAndItsMovieName) {
  ScratchDir dir;
  auto observer = make_image_writer<2>(image_spec("species", {{"directory", "\"speed_frames\""}}),
                                       dir.path().string(), "slab");
  EXPECT_EQ(as_snapshot(observer).movie_path(), (dir.path() / "speed_frames.mp4").string());
  System<2> system = small_system();
  observe_at(*observer, system, 5);
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "speed_frames" / "frame_000000005.png"));
}

TEST(SnapshotObserver, UnwritableFramesFolderIsARunError) {
  ScratchDir dir;
  const std::string blocker = dir.file("file");
  std::FILE* f = std::fopen(blocker.c_str(), "w");
  std::fclose(f);
  auto observer = make_image_writer<2>(image_spec(), blocker, "slab");  // a file, not a folder
  System<2> system = small_system();
  EXPECT_THROW(observe_at(*observer, system, 0), RunError);
}

// ---- Options ----

// The InputError of read_image_settings, expected at the position of `key`.
InputError error_of(const OutputSpec& spec, int dimension = 2) {
  try {
    (void)read_image_settings(spec, dimension);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError";
  return InputError("none");
}

void expect_error(const OutputSpec& spec, const std::string& key, const std::string& text,
                  int dimension = 2) {
  const InputError e = error_of(spec, dimension);
  EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
  const SourcePosition want = spec.origin.of(key);
  EXPECT_EQ(e.where().file, want.file) << key;
  EXPECT_EQ(e.where().line, want.line) << key;
  EXPECT_EQ(e.where().column, want.column) << key;
}

TEST(ImageOptions, DefaultsAndEveryKeyRead) {
  const ImageSettings d = read_image_settings(image_spec(), 2);
  EXPECT_EQ(d.color_by, "species");
  EXPECT_EQ(d.render.width, 96);
  EXPECT_EQ(d.render.colormap.name(), "viridis");
  EXPECT_TRUE(d.render.scale_bar);
  EXPECT_FALSE(d.render.view.has_value());
  EXPECT_TRUE(d.movie);
  EXPECT_EQ(d.fps, 24);
  EXPECT_EQ(d.directory, "images");

  const ImageSettings s = read_image_settings(image_spec("speed", {{"colormap", "\"magma\""},
                                                                   {"size", "[1920, 1080]"},
                                                                   {"view", "[0, 0.5, 10, 20.0]"},
                                                                   {"view_direction", "[1, 1, 0]"},
                                                                   {"slice", "[-1, 1]"},
                                                                   {"range", "[0, 2.5]"},
                                                                   {"scale_bar", "false"},
                                                                   {"title", "\"Fig. 5\""},
                                                                   {"highlight_tools", "false"},
                                                                   {"movie", "false"},
                                                                   {"fps", "12"},
                                                                   {"directory", "\"frames\""}}),
                                              3);
  EXPECT_EQ(s.render.colormap.name(), "magma");
  EXPECT_EQ(s.render.height, 1080);
  EXPECT_EQ(*s.render.view, (std::array<double, 4>{0, 0.5, 10, 20}));
  EXPECT_NEAR(s.render.projection.toward_viewer[0], std::sqrt(0.5), 1e-12);
  EXPECT_EQ(*s.render.slice, (std::array<double, 2>{-1, 1}));
  EXPECT_EQ(*s.render.range, (std::array<double, 2>{0, 2.5}));
  EXPECT_FALSE(s.render.scale_bar);
  EXPECT_EQ(s.title, "Fig. 5");
  EXPECT_FALSE(s.highlight_tools);
  EXPECT_FALSE(s.movie);
  EXPECT_EQ(s.fps, 12);
  EXPECT_EQ(s.directory, "frames");
}

TEST(ImageOptions, BadValuesAreInputErrorsAtTheirKey) {
  expect_error(image_spec("species", {{"colormap", "\"jet\""}}), "colormap",
               "unknown colormap 'jet'");
  expect_error(image_spec("species", {{"size", "[8, 600]"}}), "size", "outside 16 ... 16384");
  expect_error(image_spec("species", {{"size", "[800]"}}), "size", "[width, height]");
  expect_error(image_spec("species", {{"size", "[800.5, 600]"}}), "size", "two integers");
  expect_error(image_spec("temperature"), "color_by", "unknown colour quantity 'temperature'");
  expect_error(image_spec("damge"), "color_by", "unknown colour quantity 'damge'");
  expect_error(image_spec("species", {{"view", "[0, 0, 10]"}}), "view", "got 3 values");
  expect_error(image_spec("species", {{"view", "[10, 0, 0, 10]"}}), "view", "x_lo < x_hi");
  expect_error(image_spec("species", {{"view", "[0, 0, \"a\", 10]"}}), "view", "finite numbers");
  expect_error(image_spec("species", {{"view_direction", "\"z\""}}), "view_direction",
               "3D runs only");
  expect_error(image_spec("species", {{"slice", "[0, 1]"}}), "slice", "3D runs only");
  expect_error(image_spec("species", {{"view_direction", "\"w\""}}), "view_direction",
               "unknown axis 'w'", 3);
  expect_error(image_spec("species", {{"view_direction", "[0, 0, 0]"}}), "view_direction", "zero",
               3);
  expect_error(image_spec("species", {{"slice", "[2, 1]"}}), "slice", "lo <= hi", 3);
  expect_error(image_spec("species", {{"range", "[0, 1]"}}), "range", "not by species");
  expect_error(image_spec("speed", {{"range", "[1, 1]"}}), "range", "min < max");
  expect_error(image_spec("species", {{"scale_bar", "\"yes\""}}), "scale_bar", "true or false");
  expect_error(image_spec("species", {{"fps", "0"}}), "fps", "1 ... 240");
  expect_error(image_spec("species", {{"directory", "\"a/b\""}}), "directory",
               "not a plain folder name");
  expect_error(image_spec("species", {{"zoom", "2"}}), "zoom", "unknown image option");
  expect_error(image_spec("species", {{"title", "[unclosed"}}), "title", "cannot read");
}

TEST(ImageOptions, MisspeltNamesGetASuggestion) {
  EXPECT_EQ(error_of(image_spec("species", {{"colormap", "\"virdis\""}})).hint(),
            "did you mean 'viridis'?");
  EXPECT_EQ(error_of(image_spec("sped")).hint(), "did you mean 'speed'?");
  EXPECT_EQ(error_of(image_spec("species", {{"scalebar", "true"}})).hint(),
            "did you mean 'scale_bar'?");
}

}  // namespace
}  // namespace macromd
