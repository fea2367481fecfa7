// Tests of the extended XYZ reader and writer: bitwise round trips, a hand-written file with the
// quoting that ASE accepts, one malformed file per error the reader reports, and files written
// here and read by ASE (Debian python3-ase, through tests/io/ase_read.py).
#include "macromd/io/extxyz.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <bit>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "macromd/core/error.hpp"
#include "support/temp_dir.hpp"

namespace macromd {
namespace {

namespace fs = std::filesystem;

// Each test's files live in their own temporary directory.
class TempDir : public testing::TempDir {
 public:
  TempDir() : testing::TempDir("macromd_extxyz") {}
};

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  ASSERT_TRUE(out.good()) << "cannot write " << path;
}

[[nodiscard]] std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

[[nodiscard]] XyzColumn real_column(std::string name, int width, std::vector<double> values) {
  return {std::move(name), 'R', width, std::move(values), {}, {}};
}
[[nodiscard]] XyzColumn int_column(std::string name, char type, int width,
                                   std::vector<std::int64_t> values) {
  return {std::move(name), type, width, {}, std::move(values), {}};
}
[[nodiscard]] XyzColumn text_column(std::string name, std::vector<std::string> values) {
  return {std::move(name), 'S', 1, {}, {}, std::move(values)};
}

void expect_same_column(const XyzColumn& a, const XyzColumn& b) {
  SCOPED_TRACE("column " + a.name);
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.type, b.type);
  EXPECT_EQ(a.width, b.width);
  ASSERT_EQ(a.real.size(), b.real.size());
  for (std::size_t k = 0; k < a.real.size(); ++k)
    EXPECT_EQ(bits(a.real[k]), bits(b.real[k]))
        << "value " << k << ": " << a.real[k] << " vs " << b.real[k];
  EXPECT_EQ(a.integer, b.integer);
  EXPECT_EQ(a.text, b.text);
}

void expect_same_frame(const XyzFrame& a, const XyzFrame& b) {
  EXPECT_EQ(a.n, b.n);
  EXPECT_EQ(a.has_lattice, b.has_lattice);
  for (int k = 0; k < 9; ++k) EXPECT_EQ(bits(a.lattice[k]), bits(b.lattice[k])) << "lattice " << k;
  EXPECT_EQ(a.pbc, b.pbc);
  EXPECT_EQ(a.info, b.info);
  ASSERT_EQ(a.columns.size(), b.columns.size());
  for (std::size_t c = 0; c < a.columns.size(); ++c) expect_same_column(a.columns[c], b.columns[c]);
}

// Doubles whose shortest decimal text is long, or that are easily mangled by printing.
[[nodiscard]] std::vector<double> awkward_doubles() {
  using L = std::numeric_limits<double>;
  return {0.1,
          1.0 / 3.0,
          -0.0,
          0.0,
          L::denorm_min(),
          -L::denorm_min(),
          L::min(),
          L::max(),
          L::lowest(),
          L::epsilon(),
          1e-310,
          123456789.123456789,
          std::numbers::pi * 1e100,
          -2.5e-300,
          L::infinity(),
          -L::infinity(),
          1e16,
          9007199254740993.0,
          5e-324 * 3,
          0.30000000000000004,
          1e21,
          -7.0,
          12.5,
          0.0625};
}

// A frame of `n` atoms with every column type, values filled from a fixed random sequence.
[[nodiscard]] XyzFrame mixed_frame(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(-100.0, 100.0);
  const std::vector<double> awkward = awkward_doubles();
  XyzFrame f;
  f.n = n;
  f.has_lattice = true;
  f.lattice = {12.5, 0.0, 0.0, 2.25, 9.75, 0.0, 0.1, 0.2, 1.0 / 3.0};
  f.pbc = {true, false, true};
  f.info = {{"Time", "0.30000000000000004"},
            {"Step", "1200"},
            {"title", "a run with \"quotes\", spaces and a back\\slash"},
            {"empty", ""},
            {"units", "si"}};
  std::vector<std::string> species;
  std::vector<double> pos, charge;
  std::vector<std::int64_t> id, flags;
  for (std::size_t i = 0; i < n; ++i) {
    species.push_back(i % 3 == 0 ? "grain" : (i % 3 == 1 ? "Cu" : "wall_2"));
    for (int d = 0; d < 3; ++d)
      pos.push_back(i * 3 + d < awkward.size() ? awkward[i * 3 + d] : uniform(rng));
    charge.push_back(uniform(rng) * 1e-7);
    id.push_back(i == 0   ? std::numeric_limits<std::int64_t>::max()
                 : i == 1 ? std::numeric_limits<std::int64_t>::min()
                          : static_cast<std::int64_t>(rng() >> 1) - (std::int64_t{1} << 61));
    for (int d = 0; d < 3; ++d) flags.push_back(static_cast<std::int64_t>((rng() >> 7) & 1));
  }
  f.columns.push_back(text_column("species", species));
  f.columns.push_back(real_column("pos", 3, pos));
  f.columns.push_back(int_column("id", 'I', 1, id));
  f.columns.push_back(real_column("charge", 1, charge));
  f.columns.push_back(int_column("fixed", 'L', 3, flags));
  return f;
}

TEST(ExtXyz, RoundTripIsBitExactForRealsIntegersStringsAndLogicals) {
  TempDir dir;
  const std::string path = dir.file("frame.extxyz");
  const XyzFrame written = mixed_frame(40, 7);
  write_extxyz(path, written);
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  const std::vector<XyzFrame> read = read_extxyz(path);
  ASSERT_EQ(read.size(), 1u);
  expect_same_frame(written, read[0]);
  ASSERT_NE(read[0].find("pos"), nullptr);
  EXPECT_EQ(read[0].find("pos")->width, 3);
  EXPECT_EQ(read[0].find("velo"), nullptr);
}

TEST(ExtXyz, WriteReplacesAnExistingFileWhole) {
  TempDir dir;
  const std::string path = dir.file("frame.extxyz");
  write_extxyz(path, mixed_frame(30, 1));
  const XyzFrame second = mixed_frame(3, 2);
  write_extxyz(path, second);
  const std::vector<XyzFrame> read = read_extxyz(path);
  ASSERT_EQ(read.size(), 1u);
  expect_same_frame(second, read[0]);
}

TEST(ExtXyz, AppendedFramesReadBackInOrder) {
  TempDir dir;
  const std::string path = dir.file("trajectory.extxyz");
  std::vector<XyzFrame> written = {mixed_frame(5, 11), mixed_frame(0, 12), mixed_frame(17, 13)};
  // A frame without a cell and with other columns: frames of a file need not agree.
  XyzFrame plain;
  plain.n = 2;
  plain.columns = {text_column("species", {"A", "B"}), real_column("pos", 3, {1, 2, 3, 4, 5, 6}),
                   real_column("velo", 3, {-0.5, 0.25, 1e-20, 3, 2, 1})};
  written.push_back(plain);
  {
    std::FILE* out = std::fopen(path.c_str(), "wb");
    ASSERT_NE(out, nullptr);
    for (const XyzFrame& f : written) write_extxyz_frame(out, f);
    ASSERT_EQ(std::fclose(out), 0);
  }
  const std::vector<XyzFrame> read = read_extxyz(path);
  ASSERT_EQ(read.size(), written.size());
  for (std::size_t k = 0; k < written.size(); ++k) {
    SCOPED_TRACE(fmt::format("frame {}", k));
    expect_same_frame(written[k], read[k]);
  }
}

TEST(ExtXyz, NotANumberSurvivesAsNotANumber) {
  TempDir dir;
  const std::string path = dir.file("nan.extxyz");
  XyzFrame f;
  f.n = 1;
  f.columns = {text_column("species", {"H"}),
               real_column("pos", 3, {std::nan(""), -std::numeric_limits<double>::infinity(), 1})};
  write_extxyz(path, f);
  const std::vector<XyzFrame> read = read_extxyz(path);
  ASSERT_EQ(read.size(), 1u);
  const std::vector<double>& pos = read[0].find("pos")->real;
  EXPECT_TRUE(std::isnan(pos[0]));
  EXPECT_EQ(pos[1], -std::numeric_limits<double>::infinity());
}

// tests/io/data/hand_written.extxyz was typed by hand; the expected values below are the ones
// typed there. Its first comment line uses every quoting form ASE's key_val_str_to_dict accepts.
TEST(ExtXyz, ReadsHandWrittenFileWithQuotedValuesAndExtraKeys) {
  const std::string path = std::string(MACROMD_TEST_DATA) + "/data/hand_written.extxyz";
  const std::vector<XyzFrame> frames = read_extxyz(path);
  ASSERT_EQ(frames.size(), 3u);

  const XyzFrame& a = frames[0];
  EXPECT_EQ(a.n, 3u);
  EXPECT_TRUE(a.has_lattice);
  EXPECT_EQ(a.lattice, (std::array<double, 9>{10, 0, 0, 1.5, 8, 0, 0, 0, 2.5}));
  EXPECT_EQ(a.pbc, (std::array<bool, 3>{true, true, false}));
  const std::map<std::string, std::string> info = {
      {"Time", "12.5"},  {"Step", "400"},           {"title", "hello \"world\""},
      {"tags", "1 2 3"}, {"note", "single quoted"}, {"converged", "T"}};
  EXPECT_EQ(a.info, info);
  ASSERT_EQ(a.columns.size(), 5u);
  EXPECT_EQ(a.columns[0].text, (std::vector<std::string>{"Cu", "O", "X"}));
  EXPECT_EQ(a.columns[1].real, (std::vector<double>{0, 0, 0, 1.25, 0.25, -0.0, 9.75, 7.5, 1.25}));
  EXPECT_TRUE(std::signbit(a.columns[1].real[5]));
  EXPECT_EQ(a.columns[2].name, "mass");
  EXPECT_EQ(a.columns[2].real, (std::vector<double>{63.546, 15.999, 1}));
  EXPECT_EQ(a.columns[3].integer, (std::vector<std::int64_t>{1, -7, 2147483647}));
  EXPECT_EQ(a.columns[4].type, 'L');
  EXPECT_EQ(a.columns[4].integer, (std::vector<std::int64_t>{1, 0, 1}));

  // No Lattice and no pbc: zero cell, not periodic.
  const XyzFrame& b = frames[1];
  EXPECT_EQ(b.n, 2u);
  EXPECT_FALSE(b.has_lattice);
  EXPECT_EQ(b.lattice, (std::array<double, 9>{}));
  EXPECT_EQ(b.pbc, (std::array<bool, 3>{false, false, false}));
  EXPECT_TRUE(b.info.empty());
  ASSERT_NE(b.find("velo"), nullptr);
  EXPECT_EQ(b.find("velo")->real, (std::vector<double>{0.5, 0.25, 0.125, -1, -2, -3}));

  // A Lattice without pbc is periodic in all directions, and without Properties the columns are
  // species and pos; plain comment words become flags.
  const XyzFrame& c = frames[2];
  EXPECT_EQ(c.pbc, (std::array<bool, 3>{true, true, true}));
  ASSERT_EQ(c.columns.size(), 2u);
  EXPECT_EQ(c.columns[0].name, "species");
  EXPECT_EQ(c.columns[1].name, "pos");
  EXPECT_EQ(c.columns[1].real, (std::vector<double>{0.5, 0.5, 0.5}));
  EXPECT_EQ(c.info, (std::map<std::string, std::string>{{"plain", "T"}, {"comment", "T"}}));
}

TEST(ExtXyz, WindowsLineEndingsAreAccepted) {
  TempDir dir;
  const std::string path = dir.file("crlf.extxyz");
  write_text(path, "1\r\nProperties=species:S:1:pos:R:3 pbc=\"F F T\"\r\nH 1 2 3\r\n");
  const std::vector<XyzFrame> frames = read_extxyz(path);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].pbc, (std::array<bool, 3>{false, false, true}));
  EXPECT_EQ(frames[0].columns[1].real, (std::vector<double>{1, 2, 3}));
}

TEST(ExtXyz, EmptyFileHasNoFrames) {
  TempDir dir;
  const std::string path = dir.file("empty.extxyz");
  write_text(path, "");
  EXPECT_TRUE(read_extxyz(path).empty());
}

TEST(ExtXyz, MissingFileThrowsInputError) {
  EXPECT_THROW((void)read_extxyz("/nonexistent/dir/file.extxyz"), InputError);
}

TEST(ExtXyz, WriterRejectsInconsistentFrames) {
  TempDir dir;
  const std::string path = dir.file("bad.extxyz");
  const auto expect_rejected = [&](const XyzFrame& f, const std::string& what) {
    SCOPED_TRACE(what);
    EXPECT_THROW(write_extxyz(path, f), std::invalid_argument);
    EXPECT_FALSE(fs::exists(path));
    EXPECT_FALSE(fs::exists(path + ".tmp"));
  };
  const XyzFrame good = mixed_frame(4, 3);
  XyzFrame f = good;
  f.columns[1].real.pop_back();
  expect_rejected(f, "too few reals");
  f = good;
  f.columns[0].text[2] = "two words";
  expect_rejected(f, "string with a space");
  f = good;
  f.columns[0].text[2] = "";
  expect_rejected(f, "empty string");
  f = good;
  f.columns[2].type = 'X';
  expect_rejected(f, "unknown type letter");
  f = good;
  f.columns[3].width = 0;
  expect_rejected(f, "width 0");
  f = good;
  f.columns[3].name = "pos";
  expect_rejected(f, "repeated column name");
  f = good;
  f.columns[3].name = "a:b";
  expect_rejected(f, "column name with ':'");
  f = good;
  f.columns.clear();
  expect_rejected(f, "no columns");
  f = good;
  f.info["pbc"] = "T T T";
  expect_rejected(f, "reserved info key");
  f = good;
  f.info["bad key"] = "1";
  expect_rejected(f, "info key with a space");
  f = good;
  f.info["note"] = "two\nlines";
  expect_rejected(f, "info value with a line break");
}

TEST(ExtXyz, WriteFailuresThrowRunError) {
  EXPECT_THROW(write_extxyz("/nonexistent/dir/frame.extxyz", mixed_frame(2, 1)), RunError);
  // /dev/full accepts the open and refuses every write with ENOSPC, like a full disk.
  std::FILE* full = std::fopen("/dev/full", "wb");
  ASSERT_NE(full, nullptr) << "/dev/full is missing";
  EXPECT_THROW(write_extxyz_frame(full, mixed_frame(20, 1)), RunError);
  std::fclose(full);
}

// ---- Malformed files: each must throw InputError naming the offending line. ----

struct MalformedCase {
  const char* name;
  const char* text;
  int line;             // expected InputError line
  const char* message;  // a part of the expected message
};

// Each case is appended to this valid frame (4 lines), so that its `line` counts from the case's
// own first line and frame numbers in messages start at 2.
constexpr char kGoodFrame[] =
    "2\n"
    "Lattice=\"4 0 0 0 4 0 0 0 4\" Properties=species:S:1:pos:R:3:id:I:1:fixed:L:1\n"
    "Cu 0 0 0 1 T\n"
    "Cu 2 2 2 2 F\n";

const MalformedCase kMalformed[] = {
    {"count_not_a_number", "two\nProperties=species:S:1:pos:R:3\nH 0 0 0\n", 1,
     "expected the atom count of frame 2, got 'two'"},
    {"count_negative", "-1\nProperties=species:S:1:pos:R:3\n", 1, "got '-1'"},
    {"count_with_extra_words", "1 atoms\nProperties=species:S:1:pos:R:3\nH 0 0 0\n", 1,
     "got '1 atoms'"},
    {"count_of_second_frame_bad", "1\n\nH 0 0 0\nx\n", 4, "atom count of frame 3"},
    {"too_few_columns", "2\nProperties=species:S:1:pos:R:3:id:I:1\nH 0 0 0 1\nH 0 0 0\n", 4,
     "has 4 columns, but Properties declares 5"},
    {"too_many_columns", "1\nProperties=species:S:1:pos:R:3\nH 0 0 0 9\n", 3,
     "has 5 columns, but Properties declares 4"},
    {"default_properties_wrong_columns", "1\nsome comment\nH 0 0\n", 3,
     "has 3 columns, but Properties declares 4"},
    {"non_numeric_real", "2\nProperties=species:S:1:pos:R:3\nH 0 0 0\nH 0 zero 0\n", 4,
     "expected a real number for property 'pos' (component 2 of 3), got 'zero'"},
    {"real_in_integer_column", "1\nProperties=species:S:1:pos:R:3:id:I:1\nH 0 0 0 1.5\n", 3,
     "expected a 64-bit integer for property 'id', got '1.5'"},
    {"integer_out_of_range", "1\nProperties=species:S:1:id:I:1\nH 9223372036854775808\n", 3,
     "expected a 64-bit integer"},
    {"bad_logical", "1\nProperties=species:S:1:fixed:L:1\nH maybe\n", 3,
     "expected a logical (T or F) for property 'fixed', got 'maybe'"},
    {"truncated_frame", "2\nProperties=species:S:1:pos:R:3\nH 0 0 0\n", 1,
     "frame 2 declares 2 atoms but the file ends after 1 atom line"},
    {"truncated_second_frame", "1\n\nH 0 0 0\n3\n\nH 0 0 0\n", 4,
     "frame 3 declares 3 atoms but the file ends after 1 atom line"},
    {"ends_after_count", "1\n", 1, "before its comment line"},
    {"unknown_type_letter", "1\nProperties=species:S:1:pos:X:3\nH 0 0 0\n", 2,
     "property 'pos' has unknown type 'X'"},
    {"properties_not_triplets", "1\nProperties=species:S:1:pos:R\nH 0 0 0\n", 2,
     "not a multiple of 3"},
    {"properties_zero_width", "1\nProperties=species:S:1:pos:R:0\nH\n", 2,
     "column count '0', expected a positive integer"},
    {"properties_repeated_name", "1\nProperties=pos:R:3:pos:R:3\n0 0 0 0 0 0\n", 2,
     "property 'pos' appears twice"},
    {"lattice_eight_values", "1\nLattice=\"1 0 0 0 1 0 0 0\"\nH 0 0 0\n", 2,
     "Lattice has 8 values, expected 9"},
    {"lattice_not_numbers", "1\nLattice=\"1 0 0 0 1 0 0 0 x\"\nH 0 0 0\n", 2,
     "Lattice value 9 is 'x'"},
    {"pbc_two_values", "1\npbc=\"T T\"\nH 0 0 0\n", 2, "pbc has 2 values, expected 3"},
    {"pbc_not_logical", "1\npbc=\"T T 1\"\nH 0 0 0\n", 2, "pbc value '1' is not a logical"},
    {"unterminated_quote", "1\nLattice=\"1 0 0 0 1 0 0 0 1 pbc=T\nH 0 0 0\n", 2,
     "unterminated \"...\""},
    {"repeated_key", "1\nTime=1 Time=2\nH 0 0 0\n", 2, "key 'Time' appears twice"},
    {"equals_without_key", "1\n=5\nH 0 0 0\n", 2, "'=' without a key"},
    {"blank_line_between_frames", "1\n\nH 0 0 0\n\n1\n\nH 0 0 0\n", 4,
     "blank line where the atom count of frame 3 should be"},
    {"blank_line_inside_frame", "2\n\nH 0 0 0\n\nH 0 0 0\n", 4, "has 0 columns"},
};

class ExtXyzMalformed : public ::testing::TestWithParam<MalformedCase> {};

TEST_P(ExtXyzMalformed, ThrowsInputErrorAtTheOffendingLine) {
  const MalformedCase& c = GetParam();
  TempDir dir;
  const std::string path = dir.file("bad.extxyz");
  // The good frame first, so that line numbers must count across frames.
  const std::string text = std::string(kGoodFrame) + c.text;
  write_text(path, text);
  const int line = c.line + 4;
  try {
    (void)read_extxyz(path);
    FAIL() << "no InputError for:\n" << text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, path);
    EXPECT_EQ(e.where().line, line) << e.formatted();
    const std::string formatted = e.formatted();
    EXPECT_EQ(formatted.rfind(fmt::format("{}:{}:", path, line), 0), 0u) << formatted;
    EXPECT_NE(formatted.find(c.message), std::string::npos)
        << "expected '" << c.message << "' in: " << formatted;
  }
}

INSTANTIATE_TEST_SUITE_P(ExtXyz, ExtXyzMalformed, ::testing::ValuesIn(kMalformed),
                         [](const ::testing::TestParamInfo<MalformedCase>& info) {
                           return std::string(info.param.name);
                         });

// The good frame alone reads, so that each case above fails only for its own flaw.
TEST(ExtXyz, MalformedCasesStartFromAValidFrame) {
  TempDir dir;
  const std::string path = dir.file("good.extxyz");
  write_text(path, kGoodFrame);
  const std::vector<XyzFrame> frames = read_extxyz(path);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].find("id")->integer, (std::vector<std::int64_t>{1, 2}));
}

// ---- Third-party check: ASE (Debian python3-ase) reads what we write. ----

struct Command {
  int status = -1;
  std::string output;  // stdout and stderr
};

[[nodiscard]] Command run(const std::string& command) {
  Command result;
  std::FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return result;
  char buffer[4096];
  std::size_t got = 0;
  while ((got = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) result.output.append(buffer, got);
  const int status = pclose(pipe);
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

constexpr char kPython[] = "/usr/bin/python3";

// ASE must be importable; a missing ASE fails the test rather than skipping it.
[[nodiscard]] ::testing::AssertionResult ase_available() {
  const Command c = run(fmt::format("{} -c 'import ase.io'", kPython));
  if (c.status == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << kPython << " cannot import ase (" << c.output
                                       << "); install it with: apt-get install python3-ase";
}

// What ase_read.py printed: keyword -> values; "array <name>" and "info <key>" lines under
// "array:<name>" and "info:<key>".
using AseOutput = std::map<std::string, std::vector<std::string>>;

[[nodiscard]] AseOutput parse_ase_output(const std::string& text) {
  AseOutput out;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string key, word;
    words >> key;
    if (key == "array" || key == "info") {
      words >> word;
      key += ":" + word;
    }
    std::vector<std::string>& values = out[key];
    while (words >> word) values.push_back(word);
  }
  return out;
}

[[nodiscard]] Command run_ase_read(const std::string& args) {
  return run(fmt::format("{} '{}/ase_read.py' {}", kPython, MACROMD_TEST_DATA, args));
}

[[nodiscard]] std::vector<double> to_doubles(const std::vector<std::string>& words) {
  std::vector<double> out;
  for (const std::string& w : words) out.push_back(std::stod(w));
  return out;
}

// ~50 atoms in a thin, sheared cell periodic in a and b only; species are chemical symbols (which
// ASE requires) with the model's own labels in `type_name`.
[[nodiscard]] XyzFrame ase_frame(const std::vector<std::string>& species) {
  const std::size_t n = species.size();
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> unit(0.0, 1.0), speed(-3.0, 3.0);
  const std::array<std::string, 3> labels = {"metal", "oxide", "wall"};
  XyzFrame f;
  f.n = n;
  f.has_lattice = true;
  f.lattice = {12.5, 0.0, 0.0, 2.25, 9.75, 0.0, 0.0, 0.0, 1.5};  // a, b, c; b sheared along x
  f.pbc = {true, true, false};
  f.info = {{"Time", "0.125"}, {"Step", "42"}};
  std::vector<double> pos, velo;
  std::vector<std::int64_t> id;
  std::vector<std::string> type_name;
  for (std::size_t i = 0; i < n; ++i) {
    const double s = unit(rng), t = unit(rng);
    pos.insert(pos.end(), {s * 12.5 + t * 2.25, t * 9.75, 0.0});
    velo.insert(velo.end(), {speed(rng), speed(rng), 0.0});
    id.push_back(1000 + static_cast<std::int64_t>(i) * 7);
    type_name.push_back(labels[i % 3]);
  }
  f.columns = {text_column("species", species), real_column("pos", 3, pos),
               real_column("velo", 3, velo), int_column("id", 'I', 1, id),
               text_column("type_name", type_name)};
  return f;
}

[[nodiscard]] std::vector<std::string> element_species(std::size_t n) {
  const std::array<std::string, 3> elements = {"Cu", "O", "X"};
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n; ++i) out.push_back(elements[i % 3]);
  return out;
}

TEST(ExtXyzAse, ReadsPositionsSpeciesCellAndPbcWrittenHere) {
  ASSERT_TRUE(ase_available());
  TempDir dir;
  const std::string path = dir.file("ase.extxyz");
  const XyzFrame f = ase_frame(element_species(50));
  write_extxyz(path, f);
  const Command c = run_ase_read(fmt::format("'{}'", path));
  ASSERT_EQ(c.status, 0) << c.output;
  AseOutput ase = parse_ase_output(c.output);

  ASSERT_EQ(ase["natoms"], std::vector<std::string>{"50"}) << c.output;
  const std::vector<double> cell = to_doubles(ase["cell"]);
  ASSERT_EQ(cell.size(), 9u);
  for (int k = 0; k < 9; ++k) EXPECT_EQ(bits(cell[k]), bits(f.lattice[k])) << "cell entry " << k;
  EXPECT_EQ(ase["pbc"], (std::vector<std::string>{"T", "T", "F"}));
  EXPECT_EQ(ase["symbols"], f.find("species")->text);

  const std::vector<double> positions = to_doubles(ase["positions"]);
  const std::vector<double>& pos = f.find("pos")->real;
  ASSERT_EQ(positions.size(), pos.size());
  for (std::size_t k = 0; k < pos.size(); ++k) EXPECT_NEAR(positions[k], pos[k], 1e-12) << k;

  // velo and id arrive as plain arrays under their own names, every bit intact.
  const std::vector<std::string>& velo = ase["array:velo"];
  ASSERT_EQ(velo.size(), 2 + 150u) << c.output;
  EXPECT_EQ(velo[0], "f");
  EXPECT_EQ(velo[1], "3");
  const std::vector<double> v = to_doubles({velo.begin() + 2, velo.end()});
  for (std::size_t k = 0; k < v.size(); ++k)
    EXPECT_EQ(bits(v[k]), bits(f.find("velo")->real[k])) << k;
  const std::vector<std::string>& id = ase["array:id"];
  ASSERT_EQ(id.size(), 2 + 50u);
  for (std::size_t i = 0; i < 50; ++i) EXPECT_EQ(std::stoll(id[2 + i]), f.find("id")->integer[i]);
  const std::vector<std::string>& labels = ase["array:type_name"];
  ASSERT_EQ(labels.size(), 2 + 50u);
  EXPECT_EQ(std::vector<std::string>(labels.begin() + 2, labels.end()), f.find("type_name")->text);
  EXPECT_EQ(ase["info:Time"], std::vector<std::string>{"0.125"});
  EXPECT_EQ(ase["info:Step"], std::vector<std::string>{"42"});
}

// Documents the header's claim: ASE takes `velo` as a plain array, not as velocities.
TEST(ExtXyzAse, KeepsVeloAsPlainArrayNotAsVelocities) {
  ASSERT_TRUE(ase_available());
  TempDir dir;
  const std::string path = dir.file("velo.extxyz");
  write_extxyz(path, ase_frame(element_species(6)));
  const Command c = run_ase_read(fmt::format("'{}'", path));
  ASSERT_EQ(c.status, 0) << c.output;
  AseOutput ase = parse_ase_output(c.output);
  EXPECT_TRUE(ase.contains("array:velo")) << c.output;
  const std::vector<double> v = to_doubles(ase["velocities"]);
  ASSERT_EQ(v.size(), 18u);
  for (double x : v) EXPECT_EQ(x, 0.0) << "ASE now reads velo as velocities; update extxyz.hpp";
}

// Documents the header's claim: ASE refuses species labels that are not chemical symbols.
TEST(ExtXyzAse, RefusesSpeciesLabelsThatAreNotChemicalSymbols) {
  ASSERT_TRUE(ase_available());
  TempDir dir;
  const std::string path = dir.file("labels.extxyz");
  std::vector<std::string> species = element_species(6);
  species[4] = "metal";
  write_extxyz(path, ase_frame(species));
  EXPECT_EQ(read_extxyz(path)[0].find("species")->text[4], "metal");  // we keep any label
  const Command c = run_ase_read(fmt::format("'{}'", path));
  EXPECT_EQ(c.status, 1) << c.output;
  EXPECT_NE(c.output.find("error KeyError: 'Metal'"), std::string::npos) << c.output;
}

TEST(ExtXyzAse, IsChemicalSymbolAcceptsExactlyAseSymbols) {
  ASSERT_TRUE(ase_available());
  const Command c = run_ase_read("--chemical-symbols");
  ASSERT_EQ(c.status, 0) << c.output;
  AseOutput ase = parse_ase_output(c.output);
  const std::vector<std::string>& symbols = ase["symbols"];
  ASSERT_EQ(symbols.size(), 119u) << c.output;
  for (const std::string& s : symbols) {
    EXPECT_TRUE(is_chemical_symbol(s)) << s;
    std::string upper = s, lower = s;
    for (char& ch : upper) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    for (char& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    EXPECT_TRUE(is_chemical_symbol(upper)) << upper;  // ASE capitalises before looking up
    EXPECT_TRUE(is_chemical_symbol(lower)) << lower;
  }
  for (const char* s : {"", "metal", "Xx", "Q", "Uuo", "grain", "C1", " H"})
    EXPECT_FALSE(is_chemical_symbol(s)) << "'" << s << "'";
}

// ASE and this reader agree on the hand-written file's quoting (first frame).
TEST(ExtXyzAse, AgreesWithOurReaderOnTheHandWrittenFile) {
  ASSERT_TRUE(ase_available());
  const std::string path = std::string(MACROMD_TEST_DATA) + "/data/hand_written.extxyz";
  const XyzFrame ours = read_extxyz(path)[0];
  const Command c = run_ase_read(fmt::format("'{}' 0", path));
  ASSERT_EQ(c.status, 0) << c.output;
  AseOutput ase = parse_ase_output(c.output);
  const std::vector<double> cell = to_doubles(ase["cell"]);
  ASSERT_EQ(cell.size(), 9u);
  for (int k = 0; k < 9; ++k) EXPECT_EQ(cell[k], ours.lattice[k]) << k;
  EXPECT_EQ(ase["pbc"], (std::vector<std::string>{"T", "T", "F"}));
  EXPECT_EQ(ase["symbols"], ours.find("species")->text);
  EXPECT_EQ(to_doubles(ase["positions"]), ours.find("pos")->real);
  for (const auto& [key, value] : ours.info) {
    std::string joined;
    for (const std::string& w : ase["info:" + key]) joined += (joined.empty() ? "" : " ") + w;
    EXPECT_EQ(joined, value) << "info key " << key;
  }
}

}  // namespace
}  // namespace macromd
