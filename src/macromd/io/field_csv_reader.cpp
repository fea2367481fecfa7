#include "macromd/io/field_csv_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "macromd/core/error.hpp"

namespace macromd {
namespace {

namespace fs = std::filesystem;

[[nodiscard]] std::string trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return std::string(s.substr(first, last - first + 1));
}

[[nodiscard]] std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(s);
  if (sep == ' ') {
    while (in >> item) out.push_back(item);
    return out;
  }
  while (std::getline(in, item, sep)) out.push_back(trim(item));
  if (!s.empty() && s.back() == sep) out.emplace_back();
  return out;
}

class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(int line, const std::string& message) const {
    throw InputError(message, {path_, line, 0}, "see docs/fields.md for the field CSV layout");
  }

  [[nodiscard]] double number(const std::string& text, int line, const std::string& what) const {
    if (text == "nan" || text == "NaN" || text == "-nan") return std::nan("");
    if (text == "inf") return std::numeric_limits<double>::infinity();
    if (text == "-inf") return -std::numeric_limits<double>::infinity();
    double value = 0.0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (text.empty() || ec != std::errc() || ptr != end)
      fail(line, fmt::format("{}: '{}' is not a number", what, text));
    return value;
  }

  [[nodiscard]] std::vector<double> numbers(const FieldData& g, const std::string& key,
                                            std::size_t size) const {
    const auto it = g.meta.find(key);
    if (it == g.meta.end()) fail(1, fmt::format("missing metadata line '# {} = ...'", key));
    const std::vector<std::string> words = split(it->second, ' ');
    if (words.size() != size)
      fail(line_of_.at(key),
           fmt::format("'{}' has {} values, expected {}", key, words.size(), size));
    std::vector<double> out;
    for (const std::string& w : words) out.push_back(number(w, line_of_.at(key), key));
    return out;
  }

  FieldData read() {
    std::ifstream in(path_);
    if (!in) throw InputError(fmt::format("cannot read field file '{}'", path_));
    FieldData g;
    g.source = path_;
    std::string text;
    int line = 0;
    bool header = false;
    while (std::getline(in, text)) {
      ++line;
      if (!text.empty() && text.back() == '\r') text.pop_back();
      if (trim(text).empty()) continue;
      if (text[0] == '#') {
        if (header) fail(line, "metadata line after the header row");
        const std::string body = trim(std::string_view(text).substr(1));
        const auto eq = body.find('=');
        if (eq == std::string::npos) {
          if (line == 1 && body.rfind("macromd field", 0) == 0) {
            g.meta["format"] = body;
            continue;
          }
          fail(line, fmt::format("metadata line without '=': '{}'", text));
        }
        const std::string key = trim(std::string_view(body).substr(0, eq));
        g.meta[key] = trim(std::string_view(body).substr(eq + 1));
        line_of_[key] = line;
        continue;
      }
      if (!header) {
        header = true;
        header_line_ = line;
        g.columns = split(text, ',');
        for (std::size_t c = 0; c < g.columns.size(); ++c)
          for (std::size_t e = 0; e < c; ++e)
            if (g.columns[c] == g.columns[e])
              fail(line, fmt::format("column '{}' appears twice", g.columns[c]));
        g.values.assign(g.columns.size(), {});
        continue;
      }
      const std::vector<std::string> cells = split(text, ',');
      if (cells.size() != g.columns.size())
        fail(line, fmt::format("row has {} values, the header {} columns", cells.size(),
                               g.columns.size()));
      for (std::size_t c = 0; c < cells.size(); ++c)
        g.values[c].push_back(number(cells[c], line, g.columns[c]));
    }
    if (g.meta.find("format") == g.meta.end())
      fail(1, "not a macromd field file (no '# macromd field 1' first line)");
    if (!header) fail(line, "no header row");

    const std::vector<double> dim = numbers(g, "dimension", 1);
    if (dim[0] != 2 && dim[0] != 3)
      fail(line_of_.at("dimension"), fmt::format("dimension must be 2 or 3, got {}", dim[0]));
    g.dimension = static_cast<int>(dim[0]);
    const auto d = static_cast<std::size_t>(g.dimension);
    g.step = static_cast<std::int64_t>(numbers(g, "step", 1)[0]);
    g.time = numbers(g, "time", 1)[0];
    if (g.meta.count("samples")) g.samples = static_cast<std::int64_t>(numbers(g, "samples", 1)[0]);
    if (g.meta.count("min_samples")) g.min_samples = numbers(g, "min_samples", 1)[0];
    g.lo = numbers(g, "lo", d);
    g.hi = numbers(g, "hi", d);
    for (const double c : numbers(g, "cells", d)) {
      if (!(c >= 1) || c != std::floor(c))
        fail(line_of_.at("cells"), fmt::format("cells must be positive integers, got {}", c));
      g.cells.push_back(static_cast<int>(c));
    }
    if (g.meta.count("cell_size")) g.cell_size = numbers(g, "cell_size", d);
    for (std::size_t a = 0; a < d; ++a)
      if (!(g.hi[a] > g.lo[a])) fail(line_of_.at("hi"), "hi must be above lo on every axis");
    const std::size_t rows = g.values.empty() ? 0 : g.values[0].size();
    if (rows != g.cell_count())
      fail(header_line_, fmt::format("{} rows, but cells = {} gives {}", rows, g.meta.at("cells"),
                                     g.cell_count()));
    return g;
  }

 private:
  std::string path_;
  std::map<std::string, int> line_of_;
  int header_line_ = 0;
};

[[nodiscard]] std::string joined(const std::vector<double>& v) {
  std::string out;
  for (const double x : v) out += fmt::format("{}{}", out.empty() ? "" : " ", x);
  return out;
}

}  // namespace

FieldData read_field_csv(const std::string& path) { return Reader(path).read(); }

std::string format_field_data_csv(const FieldData& g) {
  std::string out = "# macromd field 1\n";
  out += fmt::format("# dimension = {}\n# step = {}\n# time = {}\n# samples = {}\n", g.dimension,
                     g.step, g.time, g.samples);
  std::vector<double> cells(g.cells.begin(), g.cells.end());
  out += fmt::format("# lo = {}\n# hi = {}\n# cells = {}\n", joined(g.lo), joined(g.hi),
                     joined(cells));
  if (!g.cell_size.empty()) out += fmt::format("# cell_size = {}\n", joined(g.cell_size));
  out += fmt::format("# min_samples = {}\n", g.min_samples);
  const std::vector<std::string> written = {"format",    "dimension",  "step", "time",
                                            "samples",   "lo",         "hi",   "cells",
                                            "cell_size", "min_samples"};
  for (const auto& [key, value] : g.meta)
    if (std::find(written.begin(), written.end(), key) == written.end())
      out += fmt::format("# {} = {}\n", key, value);
  for (std::size_t c = 0; c < g.columns.size(); ++c)
    out += fmt::format("{}{}", c ? "," : "", g.columns[c]);
  out += "\n";
  const std::size_t rows = g.values.empty() ? 0 : g.values[0].size();
  for (std::size_t k = 0; k < rows; ++k) {
    for (std::size_t c = 0; c < g.columns.size(); ++c) {
      const double v = g.values[c][k];
      if (std::isnan(v))
        out += fmt::format("{}nan", c ? "," : "");
      else
        out += fmt::format("{}{}", c ? "," : "", v);
    }
    out += "\n";
  }
  return out;
}

std::string field_window_file_name(std::int64_t step) {
  return fmt::format("window_{:09d}.csv", step);
}

std::vector<FieldWindowFile> list_field_windows(const std::string& run_dir,
                                                const std::string& name) {
  std::error_code ec;
  if (!fs::is_directory(run_dir, ec))
    throw InputError(fmt::format("'{}' is not a run directory", run_dir));
  const fs::path fields = fs::path(run_dir) / "fields";
  std::vector<std::string> names;
  if (fs::is_directory(fields, ec))
    for (const auto& e : fs::directory_iterator(fields))
      if (e.is_directory()) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  if (std::find(names.begin(), names.end(), name) == names.end()) {
    std::string have;
    for (const std::string& n : names) have += fmt::format("{}{}", have.empty() ? "" : ", ", n);
    throw InputError(
        fmt::format("run '{}' has no field output '{}' (no {}/)", run_dir, name,
                    (fields / name).string()),
        {},
        names.empty() ? "add an [[output.field]] with format = \"csv\" to the scenario and run it"
                      : fmt::format("its field outputs: {} (choose one with --name)", have));
  }
  std::vector<FieldWindowFile> out;
  for (const auto& e : fs::directory_iterator(fields / name)) {
    const std::string file = e.path().filename().string();
    if (file.rfind("window_", 0) != 0 || e.path().extension() != ".csv") continue;
    const std::string digits = file.substr(7, file.size() - 7 - 4);
    std::int64_t step = 0;
    const auto [ptr, err] = std::from_chars(digits.data(), digits.data() + digits.size(), step);
    if (err != std::errc() || ptr != digits.data() + digits.size()) continue;
    out.push_back({step, e.path().string()});
  }
  std::sort(out.begin(), out.end(),
            [](const FieldWindowFile& a, const FieldWindowFile& b) { return a.step < b.step; });
  if (out.empty())
    throw InputError(
        fmt::format("field output '{}' of run '{}' has no CSV window files", name, run_dir), {},
        "the field output must include format \"csv\" (window_*.csv)");
  return out;
}

}  // namespace macromd
