// The checkpoint container (io/checkpoint_file.hpp, io/checkpoint_store.hpp): what is written is
// read back byte for byte; every single-bit flip, every truncation, another format version,
// dimension or scenario hash is refused with a message that says which; the store keeps N and
// falls back to the previous checkpoint when the newest is damaged.
#include "macromd/io/checkpoint_file.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "macromd/io/checkpoint_store.hpp"
#include "support/temp_dir.hpp"

namespace macromd {
namespace {

namespace fs = std::filesystem;

Checkpoint sample() {
  Checkpoint c;
  c.dimension = 3;
  c.scenario_hash = checksum64("[simulation]\ndimension = 3\n");
  c.step = 123456;
  std::string binary;
  for (int i = 0; i < 300; ++i) binary += static_cast<char>(i * 37);  // every byte value, NULs
  c.sections = {{"particles", binary}, {"empty", ""}, {"thermostat.langevin", "counter=17"}};
  return c;
}

std::string message_of(std::string_view bytes, const CheckpointExpectation& expected = {}) {
  try {
    (void)decode_checkpoint(bytes, "ckpt", expected);
  } catch (const CheckpointError& e) {
    return e.what();
  }
  return "(accepted)";
}

void expect_same(const Checkpoint& a, const Checkpoint& b) {
  EXPECT_EQ(a.dimension, b.dimension);
  EXPECT_EQ(a.scenario_hash, b.scenario_hash);
  EXPECT_EQ(a.step, b.step);
  ASSERT_EQ(a.sections.size(), b.sections.size());
  for (std::size_t k = 0; k < a.sections.size(); ++k) {
    EXPECT_EQ(a.sections[k].name, b.sections[k].name);
    EXPECT_EQ(a.sections[k].bytes, b.sections[k].bytes);
  }
}

TEST(CheckpointFile, RoundTripsEverySectionByteForByte) {
  const Checkpoint c = sample();
  const std::string bytes = encode_checkpoint(c);
  expect_same(decode_checkpoint(bytes, "ckpt"), c);
  EXPECT_EQ(*decode_checkpoint(bytes, "ckpt").find("thermostat.langevin"), "counter=17");
  EXPECT_EQ(decode_checkpoint(bytes, "ckpt").find("missing"), nullptr);
  // The header as documented: magic, then version 1 and dimension 3 little-endian.
  EXPECT_EQ(bytes.substr(0, 8), "MMDCKPT\n");
  EXPECT_EQ(bytes[8], 1);
  EXPECT_EQ(bytes[12], 3);
}

TEST(CheckpointFile, RefusesEverySingleBitFlip) {
  const std::string bytes = encode_checkpoint(sample());
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    for (int bit = 0; bit < 8; ++bit) {
      std::string flipped = bytes;
      flipped[i] = static_cast<char>(flipped[i] ^ (1 << bit));
      const std::string m = message_of(flipped);
      ASSERT_NE(m, "(accepted)") << "a flip of bit " << bit << " of byte " << i << " passed";
    }
  }
  // A flip in the content is named as damage, with both checksums.
  std::string flipped = bytes;
  flipped[100] ^= 4;
  EXPECT_NE(message_of(flipped).find("is damaged: its xxHash64 is"), std::string::npos)
      << message_of(flipped);
}

TEST(CheckpointFile, RefusesEveryTruncationAndSaysSo) {
  const std::string bytes = encode_checkpoint(sample());
  for (std::size_t n = 0; n < bytes.size(); ++n)
    ASSERT_NE(message_of(bytes.substr(0, n)), "(accepted)") << "cut at " << n;
  EXPECT_NE(
      message_of(bytes.substr(0, bytes.size() - 1))
          .find(fmt::format("is truncated: {} of its {} bytes", bytes.size() - 1, bytes.size())),
      std::string::npos)
      << message_of(bytes.substr(0, bytes.size() - 1));
  EXPECT_NE(message_of(bytes + "x").find("1 bytes after its end"), std::string::npos);
}

TEST(CheckpointFile, RefusesAnotherVersionDimensionOrScenario) {
  std::string bytes = encode_checkpoint(sample());
  std::string other_version = bytes;
  other_version[8] = 2;
  EXPECT_NE(message_of(other_version).find("has format version 2; this macromd reads version 1"),
            std::string::npos)
      << message_of(other_version);
  EXPECT_NE(message_of(bytes, {.dimension = 2}).find("is of a 3D run; the scenario is 2D"),
            std::string::npos);
  const std::uint64_t other = checksum64("another scenario");
  EXPECT_NE(message_of(bytes, {.scenario_hash = other}).find("was written for another scenario"),
            std::string::npos);
  EXPECT_EQ(message_of(bytes, {.dimension = 3, .scenario_hash = sample().scenario_hash}),
            "(accepted)");
  EXPECT_NE(message_of("not a checkpoint at all").find("is not a macromd checkpoint"),
            std::string::npos);
}

TEST(CheckpointFile, RefusesSectionsItCannotWrite) {
  Checkpoint c = sample();
  c.sections.push_back({"particles", "again"});
  EXPECT_THROW((void)encode_checkpoint(c), std::invalid_argument);
  c.sections.back().name = "";
  EXPECT_THROW((void)encode_checkpoint(c), std::invalid_argument);
  c = sample();
  c.dimension = 4;
  EXPECT_THROW((void)encode_checkpoint(c), std::invalid_argument);
}

TEST(CheckpointFile, WritesAtomicallyAndReadsBack) {
  testing::TempDir dir("macromd_ckpt");
  const std::string path = dir.file("a.mdcp");
  write_checkpoint_file(path, sample());
  expect_same(read_checkpoint_file(path), sample());
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  Checkpoint newer = sample();
  newer.step = 7;
  write_checkpoint_file(path, newer);  // replaces
  EXPECT_EQ(read_checkpoint_file(path).step, 7);
  EXPECT_THROW(write_checkpoint_file(dir.file("no/such/folder/a.mdcp"), sample()), RunError);
  EXPECT_THROW((void)read_checkpoint_file(dir.file("missing.mdcp")), CheckpointError);
}

// fuzz/make_checkpoint_seeds.py writes the layout with its own XXH64 in Python: the two
// implementations agree on every byte.
TEST(CheckpointFile, ReadsTheSeedsWrittenByAnIndependentPythonEncoder) {
  const std::string dir = std::string(MACROMD_SOURCE_DIR) + "/fuzz/corpus/checkpoint/";
  const Checkpoint c = read_checkpoint_file(
      dir + "sections_3d.mdcp", {.dimension = 3, .scenario_hash = checksum64("scenario")});
  EXPECT_EQ(c.step, 123456);
  ASSERT_EQ(c.sections.size(), 3u);
  EXPECT_EQ(c.sections[0].name, "particles");
  ASSERT_EQ(c.sections[0].bytes.size(), 768u);
  EXPECT_EQ(static_cast<unsigned char>(c.sections[0].bytes[255]), 255u);
  EXPECT_EQ(*c.find("thermostat"), "counter=17");
  EXPECT_EQ(read_checkpoint_file(dir + "empty_2d.mdcp").dimension, 2);
  std::ifstream in(dir + "sections_3d.mdcp", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(encode_checkpoint(c), bytes);
}

TEST(CheckpointStore, KeepsTheNewestNAndFallsBackPastADamagedOne) {
  testing::TempDir dir("macromd_ckpt_store");
  CheckpointStore store(dir.file("checkpoints"), 2);
  Checkpoint c = sample();
  for (const std::int64_t step : {100, 200, 300}) {
    c.step = step;
    (void)store.write(c);
  }
  const std::vector<std::string> files = store.files();
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(fs::path(files[0]).filename(), "checkpoint-000000000000300.mdcp");
  EXPECT_EQ(fs::path(files[1]).filename(), "checkpoint-000000000000200.mdcp");
  EXPECT_EQ(store.newest_valid().checkpoint.step, 300);

  // Flip one bit of the newest: the previous one is used, and the reason is told.
  {
    std::fstream f(files[0], std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(60);
    char byte = 0;
    f.read(&byte, 1);
    byte ^= 1;
    f.seekp(60);
    f.write(&byte, 1);
  }
  const CheckpointStore::Found found = store.newest_valid();
  EXPECT_EQ(found.checkpoint.step, 200);
  EXPECT_EQ(found.path, files[1]);
  ASSERT_EQ(found.rejected.size(), 1u);
  EXPECT_NE(found.rejected[0].find("is damaged"), std::string::npos) << found.rejected[0];

  // Truncate the other: none is usable, and both reasons are in the message.
  fs::resize_file(files[1], 30);
  try {
    (void)store.newest_valid();
    FAIL() << "a store of damaged checkpoints was trusted";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("is damaged"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
  EXPECT_THROW(CheckpointStore(dir.file("x"), 0), std::invalid_argument);
}

}  // namespace
}  // namespace macromd
