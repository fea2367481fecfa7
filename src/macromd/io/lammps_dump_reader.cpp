#include "macromd/io/lammps_dump_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <sstream>

#include "macromd/core/error.hpp"

namespace macromd {
namespace {

class Lines {
 public:
  explicit Lines(const std::string& path) : path_(path), in_(path) {
    if (!in_) throw InputError(fmt::format("cannot read {}: {}", path, std::strerror(errno)));
  }
  // The next line; false at the end of the file.
  bool next(std::string& line) {
    if (!std::getline(in_, line)) return false;
    ++number_;
    return true;
  }
  // The next line, which must exist (`what` says what was expected).
  std::string require(std::string_view what) {
    std::string line;
    if (!next(line))
      throw InputError(fmt::format("the dump ends inside a frame, expected {}", what),
                       {path_, number_ + 1, 0});
    return line;
  }
  [[noreturn]] void fail(const std::string& message) const {
    throw InputError(message, {path_, number_, 0});
  }
  void expect_item(const std::string& line, std::string_view item) const {
    if (line.rfind(fmt::format("ITEM: {}", item), 0) != 0)
      fail(fmt::format("expected 'ITEM: {}', got '{}'", item, line.substr(0, 40)));
  }

 private:
  std::string path_;
  std::ifstream in_;
  int number_ = 0;
};

std::vector<std::string> words(const std::string& line) {
  std::istringstream s(line);
  std::vector<std::string> out;
  for (std::string w; s >> w;) out.push_back(w);
  return out;
}

double number(const std::string& word, const Lines& lines) {
  double value = 0.0;
  const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (ec != std::errc() || end != word.data() + word.size())
    lines.fail(fmt::format("'{}' is not a number", word));
  return value;
}

std::int64_t integer(const std::string& line, const Lines& lines) {
  const auto w = words(line);
  std::int64_t value = 0;
  if (w.size() == 1) {
    const auto [end, ec] = std::from_chars(w[0].data(), w[0].data() + w[0].size(), value);
    if (ec == std::errc() && end == w[0].data() + w[0].size()) return value;
  }
  lines.fail(fmt::format("expected an integer, got '{}'", line.substr(0, 40)));
}

}  // namespace

int DumpFrame::column(const std::string& name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
}

std::vector<DumpFrame> read_lammps_dump(const std::string& path) {
  Lines lines(path);
  std::vector<DumpFrame> frames;
  std::string line;
  while (lines.next(line)) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;  // blank between frames
    DumpFrame f;
    lines.expect_item(line, "TIMESTEP");
    f.step = integer(lines.require("the step"), lines);
    lines.expect_item(lines.require("ITEM: NUMBER OF ATOMS"), "NUMBER OF ATOMS");
    const std::int64_t n = integer(lines.require("the atom count"), lines);
    if (n < 0) lines.fail(fmt::format("negative atom count {}", n));
    f.n = static_cast<std::size_t>(n);
    lines.expect_item(lines.require("ITEM: BOX BOUNDS"), "BOX BOUNDS");
    for (int d = 0; d < 3; ++d) {
      const auto w = words(lines.require("box bounds"));
      if (w.size() != 2) lines.fail("expected two box bounds, lo and hi (orthogonal boxes only)");
      f.bounds[d] = {number(w[0], lines), number(w[1], lines)};
    }
    const std::string atoms = lines.require("ITEM: ATOMS");
    lines.expect_item(atoms, "ATOMS");
    f.columns = words(atoms.substr(std::strlen("ITEM: ATOMS")));
    for (std::size_t c = 0; c < f.columns.size(); ++c)
      if (std::find(f.columns.begin(), f.columns.begin() + static_cast<std::ptrdiff_t>(c),
                    f.columns[c]) != f.columns.begin() + static_cast<std::ptrdiff_t>(c))
        lines.fail(fmt::format("column '{}' is given twice", f.columns[c]));
    f.values.reserve(f.n * f.columns.size());
    for (std::size_t i = 0; i < f.n; ++i) {
      const auto w = words(lines.require("an atom line"));
      if (w.size() != f.columns.size())
        lines.fail(fmt::format("expected {} values, got {}", f.columns.size(), w.size()));
      for (const std::string& word : w) f.values.push_back(number(word, lines));
    }
    frames.push_back(std::move(f));
  }
  return frames;
}

}  // namespace macromd
