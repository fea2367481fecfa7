#include "macromd/io/extxyz.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "macromd/core/error.hpp"

namespace macromd {

const XyzColumn* XyzFrame::find(const std::string& name) const {
  for (const XyzColumn& c : columns)
    if (c.name == name) return &c;
  return nullptr;
}

namespace {

// ase.data.chemical_symbols: the dummy "X" (atomic number 0), then H to Og.
// clang-format off
constexpr auto kChemicalSymbols = std::to_array<std::string_view>({
    "X",  "H",  "He", "Li", "Be", "B",  "C",  "N",  "O",  "F",  "Ne", "Na", "Mg", "Al", "Si",
    "P",  "S",  "Cl", "Ar", "K",  "Ca", "Sc", "Ti", "V",  "Cr", "Mn", "Fe", "Co", "Ni", "Cu",
    "Zn", "Ga", "Ge", "As", "Se", "Br", "Kr", "Rb", "Sr", "Y",  "Zr", "Nb", "Mo", "Tc", "Ru",
    "Rh", "Pd", "Ag", "Cd", "In", "Sn", "Sb", "Te", "I",  "Xe", "Cs", "Ba", "La", "Ce", "Pr",
    "Nd", "Pm", "Sm", "Eu", "Gd", "Tb", "Dy", "Ho", "Er", "Tm", "Yb", "Lu", "Hf", "Ta", "W",
    "Re", "Os", "Ir", "Pt", "Au", "Hg", "Tl", "Pb", "Bi", "Po", "At", "Rn", "Fr", "Ra", "Ac",
    "Th", "Pa", "U",  "Np", "Pu", "Am", "Cm", "Bk", "Cf", "Es", "Fm", "Md", "No", "Lr", "Rf",
    "Db", "Sg", "Bh", "Hs", "Mt", "Ds", "Rg", "Cn", "Nh", "Fl", "Mc", "Lv", "Ts", "Og"});
// clang-format on

// The keys that XyzFrame holds in fields of their own rather than in `info`.
constexpr std::array<std::string_view, 3> kStructuralKeys = {"Lattice", "Properties", "pbc"};

constexpr std::string_view kDefaultProperties = "species:S:1:pos:R:3";

[[nodiscard]] bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
}

[[nodiscard]] bool is_blank(std::string_view s) {
  return std::all_of(s.begin(), s.end(), is_space);
}

[[nodiscard]] std::string_view trim(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

[[nodiscard]] std::optional<bool> parse_logical(std::string_view s) {
  if (s == "T" || s == "True" || s == "true" || s == "TRUE") return true;
  if (s == "F" || s == "False" || s == "false" || s == "FALSE") return false;
  return std::nullopt;
}

// A whole token as a number; a leading '+' is allowed (from_chars refuses it).
template <class Number>
[[nodiscard]] std::optional<Number> parse_number(std::string_view s) {
  if (s.size() > 1 && s.front() == '+' && s[1] != '-') s.remove_prefix(1);
  Number value{};
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc() || ptr != s.data() + s.size()) return std::nullopt;
  return value;
}

struct Token {
  std::string_view text;
  int column;  // 1-based
};

// Splits at whitespace, and also at commas when `commas` (ASE splits array values at both).
void split_tokens(std::string_view s, bool commas, int first_column, std::vector<Token>& out) {
  out.clear();
  const auto separator = [&](char c) { return is_space(c) || (commas && c == ','); };
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && separator(s[i])) ++i;
    const std::size_t start = i;
    while (i < s.size() && !separator(s[i])) ++i;
    if (i > start)
      out.push_back({s.substr(start, i - start), first_column + static_cast<int>(start)});
  }
}

[[nodiscard]] std::vector<Token> split_tokens(std::string_view s, bool commas, int first_column) {
  std::vector<Token> out;
  split_tokens(s, commas, first_column, out);
  return out;
}

struct KeyValue {
  std::string key;
  std::string value;
  int column;  // of the key, 1-based
};

struct Property {
  std::string name;
  char type;
  int width;
};

class ExtXyzParser {
 public:
  ExtXyzParser(std::string path, std::string text)
      : path_(std::move(path)), text_(std::move(text)) {}

  std::vector<XyzFrame> parse() {
    std::vector<XyzFrame> frames;
    while (const std::optional<std::string_view> line = next_line()) {
      if (is_blank(*line)) {
        const int blank = line_;
        while (const std::optional<std::string_view> rest = next_line())
          if (!is_blank(*rest))
            fail(blank, 0,
                 fmt::format("blank line where the atom count of frame {} should be",
                             frames.size() + 1),
                 fmt::format("line {} has more content; frames follow each other without blank "
                             "lines, and only the end of the file may be blank",
                             line_));
        break;
      }
      frames.push_back(read_frame(*line));
    }
    return frames;
  }

 private:
  [[noreturn]] void fail(int line, int column, std::string message, std::string hint = {}) const {
    throw InputError(std::move(message), SourcePosition{path_, line, column}, std::move(hint));
  }

  // The next line without its line break, or none at the end of the file.
  std::optional<std::string_view> next_line() {
    if (pos_ >= text_.size()) return std::nullopt;
    const std::size_t end = std::min(text_.find('\n', pos_), text_.size());
    std::string_view line(text_.data() + pos_, end - pos_);
    pos_ = end + 1;
    ++line_;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    return line;
  }

  XyzFrame read_frame(std::string_view count_text) {
    const int count_line = line_;
    XyzFrame frame;
    const std::string_view count = trim(count_text);
    const auto n = parse_number<std::uint64_t>(count);
    if (!n)
      fail(count_line, 0,
           fmt::format("expected the atom count of frame {}, got '{}'", frame_index_ + 1, count),
           "an extended XYZ frame starts with a line holding only the number of atoms");
    frame.n = static_cast<std::size_t>(*n);

    const std::optional<std::string_view> comment = next_line();
    if (!comment)
      fail(count_line, 0,
           fmt::format("the file ends after the atom count of frame {}, before its comment line",
                       frame_index_ + 1));
    const std::vector<Property> properties = read_comment(*comment, frame);
    read_atoms(properties, count_line, frame);
    ++frame_index_;
    return frame;
  }

  // Splits the comment line into key=value pairs as ASE's key_val_str_to_dict does: whitespace
  // separates pairs, except next to '=' ("key = value"); a value may be quoted with "", '', {} or
  // []; a backslash escapes the next character; a key without '=' gets the value "T".
  [[nodiscard]] std::vector<KeyValue> split_key_values(std::string_view line) const {
    static constexpr std::string_view kOpen = "\"'{[";
    static constexpr std::string_view kClose = "\"'}]";
    std::vector<KeyValue> pairs;
    bool in_pair = false, has_eq = false, value_started = false;
    bool last_has_eq = false;  // of the last pair ended, for "key = value"
    std::string* target = nullptr;
    const auto start_pair = [&](std::size_t i) {
      pairs.push_back({{}, {}, static_cast<int>(i) + 1});
      in_pair = true;
      has_eq = false;
      value_started = false;
      target = &pairs.back().key;
    };
    const auto end_pair = [&] {
      if (in_pair && !has_eq) pairs.back().value.assign(1, 'T');  // a bare key is a flag
      last_has_eq = has_eq;
      in_pair = false;
    };
    for (std::size_t i = 0; i < line.size(); ++i) {
      const char c = line[i];
      if (is_space(c)) {
        // Whitespace right after '=' does not end the pair ("key= value").
        if (in_pair && !(has_eq && !value_started)) end_pair();
        continue;
      }
      if (c == '=') {
        if (!in_pair) {
          // "key = value": the '=' continues the previous pair if that has no value yet.
          if (pairs.empty() || last_has_eq)
            fail(line_, static_cast<int>(i) + 1, "'=' without a key before it on the comment line");
          in_pair = true;
          pairs.back().value.clear();
        } else if (has_eq) {
          pairs.back().value += '=';  // a second '=' belongs to the value, as in ASE
          value_started = true;
          continue;
        }
        if (pairs.back().key.empty())
          fail(line_, static_cast<int>(i) + 1, "'=' without a key before it on the comment line");
        has_eq = true;
        target = &pairs.back().value;
        continue;
      }
      if (!in_pair) start_pair(i);
      if (has_eq) value_started = true;
      if (c == '\\') {
        if (i + 1 < line.size()) *target += line[++i];
        continue;
      }
      const std::size_t quote = kOpen.find(c);
      if (quote == std::string_view::npos) {
        *target += c;
        continue;
      }
      const char close = kClose[quote];
      const std::size_t open_at = i;
      for (++i; i < line.size() && line[i] != close; ++i) {
        if (line[i] == '\\' && i + 1 < line.size()) ++i;
        *target += line[i];
      }
      if (i >= line.size())
        fail(line_, static_cast<int>(open_at) + 1,
             fmt::format("unterminated {}...{} on the comment line", c, close),
             fmt::format("close the quote that opens at column {}", open_at + 1));
    }
    end_pair();
    return pairs;
  }

  // Reads Lattice, pbc and Properties into `frame` and the other pairs into frame.info; returns
  // the columns that Properties declares.
  std::vector<Property> read_comment(std::string_view line, XyzFrame& frame) {
    std::map<std::string, int> seen;  // key -> column, to report repeats
    std::optional<KeyValue> properties;
    bool has_pbc = false;
    for (KeyValue& kv : split_key_values(line)) {
      if (kv.key.empty()) fail(line_, kv.column, "empty key on the comment line");
      const auto [it, inserted] = seen.emplace(kv.key, kv.column);
      if (!inserted)
        fail(line_, kv.column,
             fmt::format("key '{}' appears twice on the comment line (first at column {})", kv.key,
                         it->second));
      if (kv.key == "Lattice") {
        read_lattice(kv, frame);
      } else if (kv.key == "pbc") {
        read_pbc(kv, frame);
        has_pbc = true;
      } else if (kv.key == "Properties") {
        properties = std::move(kv);
      } else {
        frame.info.emplace(std::move(kv.key), std::move(kv.value));
      }
    }
    // ASE's default: a cell given is periodic in all directions unless pbc says otherwise.
    if (!has_pbc) frame.pbc.fill(frame.has_lattice);
    if (!properties) return parse_properties(kDefaultProperties, 0);
    return parse_properties(properties->value, properties->column);
  }

  void read_lattice(const KeyValue& kv, XyzFrame& frame) const {
    const std::vector<Token> tokens = split_tokens(kv.value, true, kv.column);
    if (tokens.size() != 9)
      fail(line_, kv.column,
           fmt::format("Lattice has {} values, expected 9 (the cell vectors a, b, c)",
                       tokens.size()),
           "write Lattice=\"ax ay az bx by bz cx cy cz\"");
    for (std::size_t k = 0; k < 9; ++k) {
      const auto x = parse_number<double>(tokens[k].text);
      if (!x)
        fail(line_, kv.column,
             fmt::format("Lattice value {} is '{}', expected a number", k + 1, tokens[k].text));
      frame.lattice[k] = *x;
    }
    frame.has_lattice = true;
  }

  void read_pbc(const KeyValue& kv, XyzFrame& frame) const {
    const std::vector<Token> tokens = split_tokens(kv.value, true, kv.column);
    std::vector<bool> flags;
    for (const Token& t : tokens) {
      const std::optional<bool> b = parse_logical(t.text);
      if (!b)
        fail(line_, kv.column, fmt::format("pbc value '{}' is not a logical", t.text),
             "write pbc=\"T T F\" (T or F for each of a, b, c)");
      flags.push_back(*b);
    }
    if (flags.size() != 1 && flags.size() != 3)
      fail(line_, kv.column, fmt::format("pbc has {} values, expected 3", flags.size()),
           "write pbc=\"T T F\" (T or F for each of a, b, c)");
    for (int d = 0; d < 3; ++d) frame.pbc[d] = flags[flags.size() == 1 ? 0 : d];
  }

  [[nodiscard]] std::vector<Property> parse_properties(std::string_view text, int column) const {
    const std::vector<std::string_view> fields = [&] {
      std::vector<std::string_view> out;
      std::size_t i = 0;
      while (true) {
        const std::size_t end = std::min(text.find(':', i), text.size());
        out.push_back(text.substr(i, end - i));
        if (end == text.size()) break;
        i = end + 1;
      }
      return out;
    }();
    const std::string hint =
        "Properties lists name:type:count triplets, e.g. "
        "species:S:1:pos:R:3, with type S, R, I or L";
    if (fields.size() % 3 != 0)
      fail(line_, column,
           fmt::format("Properties '{}' has {} ':'-separated fields, not a multiple of 3", text,
                       fields.size()),
           hint);
    std::vector<Property> out;
    for (std::size_t k = 0; k < fields.size(); k += 3) {
      const std::string_view name = fields[k], type = fields[k + 1], count = fields[k + 2];
      if (name.empty() || std::any_of(name.begin(), name.end(), is_space))
        fail(line_, column, fmt::format("Properties entry {} has an empty name", k / 3 + 1), hint);
      if (type.size() != 1 || std::string_view("SRIL").find(type[0]) == std::string_view::npos)
        fail(line_, column,
             fmt::format("property '{}' has unknown type '{}', expected S, R, I or L", name, type),
             hint);
      const auto width = parse_number<int>(count);
      if (!width || *width < 1)
        fail(line_, column,
             fmt::format("property '{}' has column count '{}', expected a positive integer", name,
                         count),
             hint);
      for (const Property& p : out)
        if (p.name == name)
          fail(line_, column, fmt::format("property '{}' appears twice in Properties", name));
      out.push_back({std::string(name), type[0], *width});
    }
    return out;
  }

  void read_atoms(const std::vector<Property>& properties, int count_line, XyzFrame& frame) {
    std::size_t n_tokens = 0;
    for (const Property& p : properties) n_tokens += static_cast<std::size_t>(p.width);
    // The count is not trusted for allocation: a corrupt one must end in an error, not in a
    // terabyte request. Each atom line takes at least one byte per column.
    const std::size_t n_alloc = std::min(frame.n, (text_.size() - std::min(pos_, text_.size())) /
                                                      std::max<std::size_t>(n_tokens, 1));
    frame.columns.reserve(properties.size());
    for (const Property& p : properties) {
      XyzColumn& c = frame.columns.emplace_back();
      c.name = p.name;
      c.type = p.type;
      c.width = p.width;
      const std::size_t size = n_alloc * static_cast<std::size_t>(p.width);
      if (p.type == 'R') c.real.reserve(size);
      if (p.type == 'I' || p.type == 'L') c.integer.reserve(size);
      if (p.type == 'S') c.text.reserve(size);
    }
    std::vector<Token> tokens;
    for (std::size_t i = 0; i < frame.n; ++i) {
      const std::optional<std::string_view> line = next_line();
      if (!line)
        fail(count_line, 0,
             fmt::format("frame {} declares {} atoms but the file ends after {} atom line{}",
                         frame_index_ + 1, frame.n, i, i == 1 ? "" : "s"),
             "the file is truncated, or the atom count is wrong");
      split_tokens(*line, false, 1, tokens);
      if (tokens.size() != n_tokens)
        fail(line_, 0,
             fmt::format("atom line {} of frame {} has {} columns, but Properties declares {}",
                         i + 1, frame_index_ + 1, tokens.size(), n_tokens),
             is_blank(*line) ? "blank lines are not allowed inside a frame; is the atom count "
                               "too large?"
                             : "");
      std::size_t t = 0;
      for (XyzColumn& c : frame.columns)
        for (int k = 0; k < c.width; ++k, ++t) parse_value(c, k, tokens[t]);
    }
  }

  void parse_value(XyzColumn& c, int component, const Token& token) const {
    const auto bad = [&](std::string_view expected) {
      const std::string which =
          c.width == 1 ? fmt::format("'{}'", c.name)
                       : fmt::format("'{}' (component {} of {})", c.name, component + 1, c.width);
      fail(line_, token.column,
           fmt::format("expected {} for property {}, got '{}'", expected, which, token.text));
    };
    switch (c.type) {
      case 'R': {
        const auto x = parse_number<double>(token.text);
        if (!x) bad("a real number");
        c.real.push_back(*x);
        break;
      }
      case 'I': {
        const auto x = parse_number<std::int64_t>(token.text);
        if (!x) bad("a 64-bit integer");
        c.integer.push_back(*x);
        break;
      }
      case 'L': {
        const std::optional<bool> x = parse_logical(token.text);
        if (!x) bad("a logical (T or F)");
        c.integer.push_back(*x ? 1 : 0);
        break;
      }
      default:
        c.text.emplace_back(token.text);
        break;
    }
  }

  std::string path_;
  std::string text_;
  std::size_t pos_ = 0;
  int line_ = 0;  // number of the line last returned by next_line
  std::size_t frame_index_ = 0;
};

// Keys and column names: no characters that the comment line or Properties would split at.
[[nodiscard]] bool plain_name(std::string_view s) {
  return !s.empty() && std::none_of(s.begin(), s.end(), [](char c) {
    return is_space(c) || std::string_view("=:\"'{}[]\\").find(c) != std::string_view::npos;
  });
}

// A comment-line value, quoted where ASE's parser would otherwise split or unescape it.
void append_value(fmt::memory_buffer& out, std::string_view value) {
  const bool quote =
      value.empty() || std::any_of(value.begin(), value.end(), [](char c) {
        return is_space(c) || std::string_view("=\"'{}[]\\").find(c) != std::string_view::npos;
      });
  if (!quote) {
    out.append(value);
    return;
  }
  out.push_back('"');
  for (const char c : value) {
    if (c == '"' || c == '\\') out.push_back('\\');
    out.push_back(c);
  }
  out.push_back('"');
}

void check_frame(const XyzFrame& frame) {
  if (frame.columns.empty())
    throw std::invalid_argument("an extxyz frame needs at least one column (Properties)");
  for (std::size_t k = 0; k < frame.columns.size(); ++k) {
    const XyzColumn& c = frame.columns[k];
    if (!plain_name(c.name))
      throw std::invalid_argument(fmt::format(
          "extxyz column name '{}' is empty or holds whitespace, ':', '=' or quotes", c.name));
    for (std::size_t j = 0; j < k; ++j)
      if (frame.columns[j].name == c.name)
        throw std::invalid_argument(fmt::format("extxyz column '{}' appears twice", c.name));
    if (c.width < 1)
      throw std::invalid_argument(
          fmt::format("extxyz column '{}' has width {}, expected >= 1", c.name, c.width));
    const std::size_t expected = frame.n * static_cast<std::size_t>(c.width);
    std::size_t size = 0;
    switch (c.type) {
      case 'R':
        size = c.real.size();
        break;
      case 'I':
      case 'L':
        size = c.integer.size();
        break;
      case 'S':
        size = c.text.size();
        for (const std::string& s : c.text)
          if (s.empty() || std::any_of(s.begin(), s.end(), is_space))
            throw std::invalid_argument(fmt::format(
                "extxyz column '{}' has value '{}': strings must be non-empty without whitespace",
                c.name, s));
        break;
      default:
        throw std::invalid_argument(
            fmt::format("extxyz column '{}' has type '{}', expected S, R, I or L", c.name, c.type));
    }
    if (size != expected)
      throw std::invalid_argument(
          fmt::format("extxyz column '{}' has {} values, expected {} ({} "
                      "atoms x width {})",
                      c.name, size, expected, frame.n, c.width));
  }
  for (const auto& [key, value] : frame.info) {
    if (!plain_name(key))
      throw std::invalid_argument(fmt::format(
          "extxyz info key '{}' is empty or holds whitespace, ':', '=' or quotes", key));
    if (std::find(kStructuralKeys.begin(), kStructuralKeys.end(), key) != kStructuralKeys.end())
      throw std::invalid_argument(fmt::format(
          "extxyz info key '{}' is reserved; set XyzFrame's lattice, pbc or columns instead", key));
    if (value.find_first_of("\n\r") != std::string::npos)
      throw std::invalid_argument(fmt::format("extxyz info value of '{}' holds a line break", key));
  }
}

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

}  // namespace

void write_extxyz_frame(std::FILE* out, const XyzFrame& frame) {
  check_frame(frame);
  fmt::memory_buffer buf;
  const auto put = std::back_inserter(buf);
  fmt::format_to(put, "{}\n", frame.n);
  if (frame.has_lattice) {
    buf.append(std::string_view("Lattice=\""));
    for (std::size_t k = 0; k < 9; ++k)
      fmt::format_to(put, "{}{}", k == 0 ? "" : " ", frame.lattice[k]);
    buf.append(std::string_view("\" "));
  }
  buf.append(std::string_view("Properties="));
  for (std::size_t k = 0; k < frame.columns.size(); ++k) {
    const XyzColumn& c = frame.columns[k];
    fmt::format_to(put, "{}{}:{}:{}", k == 0 ? "" : ":", c.name, c.type, c.width);
  }
  for (const auto& [key, value] : frame.info) {
    fmt::format_to(put, " {}=", key);
    append_value(buf, value);
  }
  fmt::format_to(put, " pbc=\"{} {} {}\"\n", frame.pbc[0] ? 'T' : 'F', frame.pbc[1] ? 'T' : 'F',
                 frame.pbc[2] ? 'T' : 'F');
  for (std::size_t i = 0; i < frame.n; ++i) {
    bool first = true;
    for (const XyzColumn& c : frame.columns) {
      const auto w = static_cast<std::size_t>(c.width);
      for (std::size_t k = i * w; k < (i + 1) * w; ++k) {
        if (!first) buf.push_back(' ');
        first = false;
        switch (c.type) {
          case 'R':
            fmt::format_to(put, "{}", c.real[k]);  // shortest text that reads back bit-exact
            break;
          case 'I':
            fmt::format_to(put, "{}", c.integer[k]);
            break;
          case 'L':
            buf.push_back(c.integer[k] != 0 ? 'T' : 'F');
            break;
          default:
            buf.append(c.text[k]);
            break;
        }
      }
    }
    buf.push_back('\n');
  }
  if (std::fwrite(buf.data(), 1, buf.size(), out) != buf.size() || std::fflush(out) != 0)
    throw RunError(fmt::format("cannot write an extended XYZ frame of {} atoms: {}", frame.n,
                               std::strerror(errno)));
}

void write_extxyz(const std::string& path, const XyzFrame& frame) {
  const std::string tmp = path + ".tmp";
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(tmp.c_str(), "wb"));
  if (!file)
    throw RunError(
        fmt::format("cannot create extended XYZ file '{}': {}", tmp, std::strerror(errno)));
  const auto discard = [&] {
    file.reset();
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
  };
  try {
    write_extxyz_frame(file.get(), frame);
  } catch (const RunError& e) {
    discard();
    throw RunError(
        fmt::format("cannot write extended XYZ file '{}' (via '{}'): {}", path, tmp, e.what()));
  } catch (...) {
    discard();
    throw;
  }
  if (std::fclose(file.release()) != 0) {
    const std::string reason = std::strerror(errno);
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw RunError(
        fmt::format("cannot write extended XYZ file '{}' (via '{}'): {}", path, tmp, reason));
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw RunError(fmt::format("cannot rename '{}' to '{}': {}", tmp, path, ec.message()));
  }
}

std::vector<XyzFrame> read_extxyz(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(fmt::format("cannot open extended XYZ file '{}'", path),
                     SourcePosition{path, 0, 0}, "check the path and its permissions");
  std::ostringstream text;
  text << in.rdbuf();
  return ExtXyzParser(path, std::move(text).str()).parse();
}

std::vector<XyzFrame> read_extxyz_text(std::string text, const std::string& source_name) {
  return ExtXyzParser(source_name, std::move(text)).parse();
}

bool is_chemical_symbol(std::string_view label) {
  if (label.empty() || label.size() > 2) return false;
  // Python's str.capitalize(), which ASE applies before looking the symbol up.
  std::string s(label);
  s[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[0])));
  for (std::size_t i = 1; i < s.size(); ++i)
    s[i] = static_cast<char>(std::tolower(static_cast<unsigned char>(s[i])));
  return std::find(kChemicalSymbols.begin(), kChemicalSymbols.end(), s) != kChemicalSymbols.end();
}

}  // namespace macromd
