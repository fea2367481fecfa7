// PNG frames when the disk says no: /dev/full behind the temporary file, and a file-size limit
// (setrlimit in a forked child). Each gives a RunError naming the frame, and no frame is ever
// left under its final name half-written (nor its temporary file).
#include <gtest/gtest.h>

#include <filesystem>

#include "macromd/core/error.hpp"
#include "macromd/render/snapshot_observer.hpp"
#include "render/render_test_support.hpp"
#include "support/file_size_limit.hpp"

namespace macromd {
namespace {

namespace fs = std::filesystem;
using testing::ScratchDir;

[[nodiscard]] OutputSpec png_spec() {
  OutputSpec spec;
  spec.format = "png";
  spec.every = 10;
  spec.columns = {"species"};
  spec.options = {{"colormap", "\"viridis\""}, {"size", "[320, 240]"}, {"movie", "false"}};
  spec.origin.table = {"scenario.toml", 40, 1};
  return spec;
}

[[nodiscard]] System<2> slab() {
  System<2> s;
  s.box.lo = {{0.0, 0.0}};
  s.box.hi = {{12.0, 8.0}};
  s.pairs = PairTable({{"metal", 1.0, 1.0, 1.0}, {"glass", 2.0, 1.0, 1.2}});
  s.groups = {Group<2>{}};
  std::int64_t id = 1;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 6; ++j) s.particles.add({{1.0 + i, 1.0 + j}}, {}, (i + j) % 2, id++);
  return s;
}

void observe(Observer<2>& o, const System<2>& s) {
  StepInfo<2> info;
  info.dt = 0.005;
  o.observe(s, info);
}

TEST(ImageFailure, FullDiskGivesRunErrorNamingTheFrameAndNoFrameFile) {
  ScratchDir dir;
  const System<2> s = slab();
  auto observer = make_image_writer<2>(png_spec(), dir.path().string(), "slab");
  const fs::path frame = dir.path() / "images" / "frame_000000000.png";
  fs::create_directories(frame.parent_path());
  fs::create_symlink("/dev/full", frame.string() + ".tmp");
  try {
    observe(*observer, s);
    FAIL() << "no RunError";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("frame_000000000.png"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(frame));
  EXPECT_FALSE(fs::is_symlink(frame.string() + ".tmp")) << "the temporary file must be removed";
}

TEST(ImageFailure, FileSizeLimitGivesRunErrorAndLeavesOnlyWholeFrames) {
  ScratchDir dir;
  System<2> s = slab();
  // A frame written without a limit sizes the limit: half a frame.
  std::uintmax_t one = 0;
  {
    auto probe = make_image_writer<2>(png_spec(), dir.file("probe"), "slab");
    observe(*probe, s);
    one = fs::file_size(dir.path() / "probe" / "images" / "frame_000000000.png");
  }
  ASSERT_GT(one, 1000u);
  const testing::ChildResult child = testing::in_child_with_file_limit(one / 2, [&] {
    auto observer = make_image_writer<2>(png_spec(), dir.file("run"), "slab");
    observe(*observer, s);
  });
  ASSERT_EQ(child.status, 0) << child.message;
  EXPECT_NE(child.message.find("frame_000000000.png"), std::string::npos) << child.message;
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(dir.path() / "run" / "images"))
    left.push_back(e.path().filename().string());
  EXPECT_TRUE(left.empty()) << left.front();
}

}  // namespace
}  // namespace macromd
