// Reading back LAMMPS dumps: what the writer wrote comes back, value for value, and a broken
// file is an InputError at its line.
#include "macromd/io/lammps_dump_reader.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "macromd/core/error.hpp"
#include "support/temp_dir.hpp"

namespace macromd {
namespace {

const char* kTwoFrames = R"(ITEM: TIMESTEP
0
ITEM: NUMBER OF ATOMS
2
ITEM: BOX BOUNDS pp ff pp
0 10
-1 9.5
-0.5 0.5
ITEM: ATOMS id type x y z vx
1 1 0.5 1.25 0 0.1
2 2 3 4 0 -2e-3
ITEM: TIMESTEP
20
ITEM: NUMBER OF ATOMS
1
ITEM: BOX BOUNDS pp ff pp
0 10
-1 9.5
-0.5 0.5
ITEM: ATOMS id type x y z vx
2 2 3.5 4 0 -2e-3
)";

TEST(LammpsDumpReader, ReadsEveryFrame) {
  testing::TempDir dir;
  std::ofstream(dir.file("t.dump")) << kTwoFrames;
  const auto frames = read_lammps_dump(dir.file("t.dump"));
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].step, 0);
  EXPECT_EQ(frames[0].n, 2u);
  EXPECT_EQ(frames[0].columns, (std::vector<std::string>{"id", "type", "x", "y", "z", "vx"}));
  EXPECT_DOUBLE_EQ(frames[0].at(1, frames[0].column("vx")), -2e-3);
  EXPECT_DOUBLE_EQ(frames[0].at(0, frames[0].column("y")), 1.25);
  EXPECT_DOUBLE_EQ(frames[0].bounds[1][0], -1.0);
  EXPECT_EQ(frames[1].step, 20);
  EXPECT_EQ(frames[1].n, 1u);
  EXPECT_EQ(frames[1].column("nope"), -1);
}

TEST(LammpsDumpReader, BrokenFilesFailAtTheirLine) {
  testing::TempDir dir;
  const struct {
    std::string text, where, message;
  } cases[] = {
      {std::string(kTwoFrames).replace(std::string(kTwoFrames).find("3 4 0 -2e-3"), 11, "3 4 0"),
       ":11:", "expected 6 values, got 5"},
      {std::string(kTwoFrames).substr(0, std::string(kTwoFrames).find("ITEM: BOX")),
       ":5:", "the dump ends inside a frame, expected ITEM: BOX BOUNDS"},
      {"ITEM: STEP\n0\n", ":1:", "expected 'ITEM: TIMESTEP'"},
      {std::string(kTwoFrames).replace(std::string(kTwoFrames).find("0.5 1.25"), 3, "zero"),
       ":10:", "'zero' is not a number"},
  };
  for (const auto& c : cases) {
    std::ofstream(dir.file("bad.dump"), std::ios::trunc) << c.text;
    try {
      (void)read_lammps_dump(dir.file("bad.dump"));
      ADD_FAILURE() << "accepted:\n" << c.text;
    } catch (const InputError& e) {
      const std::string text = e.formatted();
      EXPECT_NE(text.find("bad.dump" + c.where), std::string::npos) << text;
      EXPECT_NE(text.find(c.message), std::string::npos) << text;
    }
  }
}

}  // namespace
}  // namespace macromd
