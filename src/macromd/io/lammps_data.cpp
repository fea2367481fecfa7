#include "macromd/io/lammps_data.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <system_error>
#include <unordered_map>

#include "macromd/core/error.hpp"
#include "macromd/io/atomic_file.hpp"

namespace macromd {
namespace {

constexpr std::array<std::string_view, 3> kAxis = {"x", "y", "z"};
// Column names for messages, spelled out so that no string is built per line read.
constexpr std::array<std::string_view, 3> kImageFlag = {"image flag ix", "image flag iy",
                                                        "image flag iz"};
constexpr std::array<std::string_view, 3> kVelocity = {"vx", "vy", "vz"};

struct Token {
  std::string_view text;
  int column;  // 1-based
};

// A line split at its first '#': LAMMPS treats everything after it as a comment, but the comment
// of a section keyword line names the style ("Atoms # atomic"), so it is kept.
struct Line {
  int number = 0;
  std::vector<Token> tokens;
  std::string_view comment;
  std::string_view comment_line;  // the whole line, for columns inside the comment
  [[nodiscard]] bool blank() const { return tokens.empty(); }
  // Data lines start with a number, section keywords ("Masses", "Pair Coeffs") with a letter.
  [[nodiscard]] bool keyword() const {
    return !tokens.empty() && std::isalpha(static_cast<unsigned char>(tokens[0].text[0]));
  }
  [[nodiscard]] std::string joined() const {
    std::string out;
    for (const Token& t : tokens) {
      if (!out.empty()) out += ' ';
      out += t.text;
    }
    return out;
  }
};

[[nodiscard]] bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

[[nodiscard]] Line split_line(std::string_view text, int number) {
  Line line;
  line.number = number;
  line.comment_line = text;
  const std::size_t hash = text.find('#');
  const std::string_view body = text.substr(0, hash);
  if (hash != std::string_view::npos) line.comment = text.substr(hash + 1);
  std::size_t i = 0;
  while (i < body.size()) {
    while (i < body.size() && is_space(body[i])) ++i;
    const std::size_t start = i;
    while (i < body.size() && !is_space(body[i])) ++i;
    if (i > start)
      line.tokens.push_back({body.substr(start, i - start), static_cast<int>(start) + 1});
  }
  return line;
}

// Header keywords and the number of values that precede them ("0 3.36 xlo xhi").
enum class HeaderKind {
  kAtoms,
  kAtomTypes,
  kBonds,
  kBondTypes,
  kBoxX,
  kBoxY,
  kBoxZ,
  kTilt,
  kMustBeZero,
  kIgnored
};

struct HeaderKeyword {
  std::string_view words;
  int n_values;
  HeaderKind kind;
};

// Everything LAMMPS accepts in a header; the higher topology and body counts are accepted only as
// 0 because this reader keeps bonds but no angles or extended particles. The "extra ... per atom"
// lines only size LAMMPS's arrays.
constexpr auto kHeaderKeywords = std::to_array<HeaderKeyword>({
    {"atoms", 1, HeaderKind::kAtoms},
    {"atom types", 1, HeaderKind::kAtomTypes},
    {"xlo xhi", 2, HeaderKind::kBoxX},
    {"ylo yhi", 2, HeaderKind::kBoxY},
    {"zlo zhi", 2, HeaderKind::kBoxZ},
    {"xy xz yz", 3, HeaderKind::kTilt},
    {"bonds", 1, HeaderKind::kBonds},
    {"angles", 1, HeaderKind::kMustBeZero},
    {"dihedrals", 1, HeaderKind::kMustBeZero},
    {"impropers", 1, HeaderKind::kMustBeZero},
    {"bond types", 1, HeaderKind::kBondTypes},
    {"angle types", 1, HeaderKind::kMustBeZero},
    {"dihedral types", 1, HeaderKind::kMustBeZero},
    {"improper types", 1, HeaderKind::kMustBeZero},
    {"extra bond per atom", 1, HeaderKind::kIgnored},
    {"extra angle per atom", 1, HeaderKind::kIgnored},
    {"extra dihedral per atom", 1, HeaderKind::kIgnored},
    {"extra improper per atom", 1, HeaderKind::kIgnored},
    {"extra special per atom", 1, HeaderKind::kIgnored},
    {"ellipsoids", 1, HeaderKind::kMustBeZero},
    {"lines", 1, HeaderKind::kMustBeZero},
    {"triangles", 1, HeaderKind::kMustBeZero},
    {"bodies", 1, HeaderKind::kMustBeZero},
});

[[nodiscard]] std::vector<std::string_view> words_of(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < s.size()) {
    const std::size_t end = std::min(s.find(' ', i), s.size());
    out.push_back(s.substr(i, end - i));
    i = end + 1;
  }
  return out;
}

// The keyword whose words end the line, if any.
[[nodiscard]] const HeaderKeyword* match_header(const Line& line) {
  for (const HeaderKeyword& kw : kHeaderKeywords) {
    const auto words = words_of(kw.words);
    if (line.tokens.size() < words.size()) continue;
    const std::size_t offset = line.tokens.size() - words.size();
    bool same = true;
    for (std::size_t w = 0; w < words.size() && same; ++w)
      same = line.tokens[offset + w].text == words[w];
    if (same) return &kw;
  }
  return nullptr;
}

constexpr std::array<std::string_view, 7> kHandledSections = {
    "Masses", "Atoms", "Velocities", "Pair Coeffs", "PairIJ Coeffs", "Bonds", "Bond Coeffs"};

// Sections LAMMPS knows that need a non-atomic style or topology, so the message can say
// "not supported" rather than "unknown".
// clang-format off
constexpr auto kOtherLammpsSections = std::to_array<std::string_view>({
    "Angles", "Dihedrals", "Impropers", "Ellipsoids", "Lines", "Triangles", "Bodies",
    "Angle Coeffs", "Dihedral Coeffs", "Improper Coeffs", "BondBond Coeffs",
    "BondAngle Coeffs", "MiddleBondTorsion Coeffs", "EndBondTorsion Coeffs", "AngleTorsion Coeffs",
    "AngleAngleTorsion Coeffs", "BondBond13 Coeffs", "AngleAngle Coeffs", "Type Labels"});
// clang-format on

template <std::size_t N>
[[nodiscard]] bool contains(const std::array<std::string_view, N>& list, std::string_view name) {
  return std::find(list.begin(), list.end(), name) != list.end();
}

// The Atoms layouts read: id [molecule] type [charge] x y z, then optionally ix iy iz.
struct AtomStyle {
  std::string_view name;
  bool molecule;
  bool charge;
  [[nodiscard]] std::size_t columns() const { return 5 + (molecule ? 1 : 0) + (charge ? 1 : 0); }
};
constexpr auto kAtomStyles = std::to_array<AtomStyle>({{"atomic", false, false},
                                                       {"bond", true, false},
                                                       {"molecular", true, false},
                                                       {"full", true, true}});

[[nodiscard]] const AtomStyle* atom_style_named(std::string_view name) {
  for (const AtomStyle& s : kAtomStyles)
    if (s.name == name) return &s;
  return nullptr;
}

struct PendingVelocity {
  std::int64_t id;
  std::array<double, 3> v;
  int line;
  int column;
};

class DataFileParser {
 public:
  DataFileParser(std::string path, std::vector<std::string> lines)
      : path_(std::move(path)), text_(std::move(lines)) {}

  LammpsData parse() {
    if (text_.empty()) fail(1, 0, "the file is empty; a LAMMPS data file starts with a title line");
    data_.title = text_[0];
    next_ = 1;
    const std::optional<Line> first_section = read_header();
    check_header(first_section ? first_section->number : static_cast<int>(text_.size()));
    std::optional<Line> keyword = first_section;
    while (keyword) keyword = read_section(*keyword);
    finish();
    return std::move(data_);
  }

 private:
  [[noreturn]] void fail(int line, int column, std::string message, std::string hint = {}) const {
    throw InputError(std::move(message), SourcePosition{path_, line, column}, std::move(hint));
  }

  [[nodiscard]] int last_line() const { return static_cast<int>(text_.size()); }

  // The next line that is not blank or comment only; none at the end of the file.
  std::optional<Line> next_nonblank() {
    while (next_ < text_.size()) {
      Line line = split_line(text_[next_], static_cast<int>(next_) + 1);
      ++next_;
      if (!line.blank()) return line;
    }
    return std::nullopt;
  }

  template <class Int>
  [[nodiscard]] Int parse_int(const Line& line, const Token& t, std::string_view what) const {
    Int value{};
    const char* end = t.text.data() + t.text.size();
    const char* begin = t.text.data();
    if (begin != end && *begin == '+') ++begin;
    const auto [ptr, ec] = std::from_chars(begin, end, value);
    if (ec == std::errc::result_out_of_range)
      fail(line.number, t.column, fmt::format("{} '{}' is out of range", what, t.text));
    if (ec != std::errc() || ptr != end)
      fail(line.number, t.column, fmt::format("expected an integer {}, got '{}'", what, t.text));
    return value;
  }

  [[nodiscard]] double parse_double(const Line& line, const Token& t, std::string_view what) const {
    double value = 0.0;
    const char* end = t.text.data() + t.text.size();
    const char* begin = t.text.data();
    if (begin != end && *begin == '+') ++begin;
    const auto [ptr, ec] = std::from_chars(begin, end, value);
    if (ec == std::errc::result_out_of_range)
      fail(line.number, t.column, fmt::format("{} '{}' is out of range", what, t.text));
    if (ec != std::errc() || ptr != end)
      fail(line.number, t.column, fmt::format("expected a number for {}, got '{}'", what, t.text));
    if (!std::isfinite(value))
      fail(line.number, t.column, fmt::format("{} must be finite, got '{}'", what, t.text));
    return value;
  }

  // Reads header lines up to the first section keyword, which it returns.
  std::optional<Line> read_header() {
    while (std::optional<Line> line = next_nonblank()) {
      const HeaderKeyword* kw = match_header(*line);
      if (!kw) {
        const std::string name = line->joined();
        if (contains(kHandledSections, name) || contains(kOtherLammpsSections, name)) return line;
        if (line->keyword())
          fail(line->number, line->tokens[0].column,
               fmt::format("unknown section or header line '{}'", name),
               "header lines put their values first, e.g. '32 atoms'; the sections are Masses, "
               "Atoms, Velocities, Bonds, Bond Coeffs, Pair Coeffs and PairIJ Coeffs");
        fail(line->number, line->tokens[0].column,
             fmt::format("unknown header line '{}'", line->joined()),
             "LAMMPS header lines are a count or bounds followed by a keyword, e.g. '32 atoms'");
      }
      const std::size_t n_words = words_of(kw->words).size();
      if (line->tokens.size() != n_words + kw->n_values)
        fail(line->number, 0,
             fmt::format("malformed header line '{}': '{}' takes {} value{} before the keyword",
                         line->joined(), kw->words, kw->n_values, kw->n_values == 1 ? "" : "s"));
      const auto seen = header_lines_.find(kw->words);
      if (seen != header_lines_.end())
        fail(line->number, 0,
             fmt::format("header line '{}' appears twice (first on line {})", kw->words,
                         seen->second));
      header_lines_[kw->words] = line->number;
      apply_header(*line, *kw);
    }
    return std::nullopt;
  }

  [[nodiscard]] std::int64_t parse_count(const Line& line, std::string_view keyword) const {
    const Token& t = line.tokens[0];
    const std::string what = fmt::format("'{}' count", keyword);
    const auto n = parse_int<std::int64_t>(line, t, what);
    if (n < 0) fail(line.number, t.column, fmt::format("{} must not be negative, got {}", what, n));
    return n;
  }

  void apply_header(const Line& line, const HeaderKeyword& kw) {
    switch (kw.kind) {
      case HeaderKind::kAtoms:
        n_atoms_ = parse_count(line, kw.words);
        break;
      case HeaderKind::kAtomTypes: {
        const std::int64_t n = parse_count(line, kw.words);
        if (n > std::numeric_limits<int>::max())
          fail(line.number, line.tokens[0].column, fmt::format("{} atom types is too many", n));
        data_.n_types = static_cast<int>(n);
        break;
      }
      case HeaderKind::kBoxX:
      case HeaderKind::kBoxY:
      case HeaderKind::kBoxZ: {
        const int axis = static_cast<int>(kw.kind) - static_cast<int>(HeaderKind::kBoxX);
        const double lo = parse_double(line, line.tokens[0], fmt::format("{}lo", kAxis[axis]));
        const double hi = parse_double(line, line.tokens[1], fmt::format("{}hi", kAxis[axis]));
        if (!(lo < hi))
          fail(line.number, line.tokens[0].column,
               fmt::format("box bounds {}lo = {} and {}hi = {}: lo must be less than hi",
                           kAxis[axis], lo, kAxis[axis], hi));
        data_.lo[axis] = lo;
        data_.hi[axis] = hi;
        break;
      }
      case HeaderKind::kTilt:
        fail(line.number, line.tokens[3].column,
             "triclinic boxes ('xy xz yz' tilt factors) are not supported",
             "macromd boxes are orthogonal; remove the tilt line only if all three factors are 0");
      case HeaderKind::kBonds:
        n_bonds_ = parse_count(line, kw.words);
        break;
      case HeaderKind::kBondTypes: {
        const std::int64_t n = parse_count(line, kw.words);
        if (n > std::numeric_limits<int>::max())
          fail(line.number, line.tokens[0].column, fmt::format("{} bond types is too many", n));
        data_.n_bond_types = static_cast<int>(n);
        break;
      }
      case HeaderKind::kMustBeZero: {
        const std::int64_t n = parse_count(line, kw.words);
        if (n != 0)
          fail(line.number, line.tokens[0].column,
               fmt::format("'{} {}' is not supported: macromd reads atoms and bonds, not angles, "
                           "dihedrals, impropers or extended particles",
                           n, kw.words),
               fmt::format("the count of '{}' must be 0", kw.words));
        break;
      }
      case HeaderKind::kIgnored:
        (void)parse_count(line, kw.words);
        break;
    }
  }

  void check_header(int end_line) {
    // LAMMPS's defaults for bounds the header omits.
    for (int d = 0; d < 3; ++d) {
      const std::string words = fmt::format("{0}lo {0}hi", kAxis[d]);
      if (!header_lines_.contains(words)) {
        data_.lo[d] = -0.5;
        data_.hi[d] = 0.5;
      }
    }
    if (!header_lines_.contains("atoms"))
      fail(end_line, 0, "the header has no 'N atoms' line", "add e.g. '32 atoms' to the header");
    if (!header_lines_.contains("atom types"))
      fail(end_line, 0, "the header has no 'N atom types' line",
           "add e.g. '2 atom types' to the header");
    data_.masses.assign(static_cast<std::size_t>(data_.n_types), 0.0);
    data_.mass_lines.assign(static_cast<std::size_t>(data_.n_types), 0);
  }

  // Collects the `count` data lines after a section keyword; blank and comment lines between
  // them are skipped. `what` names the header count, for messages ("32 atoms"). With
  // `allow_fewer`, the section may end early at a keyword line or the end of the file.
  std::vector<Line> section_lines(const Line& keyword, std::string_view name, std::int64_t count,
                                  const std::string& what, bool allow_fewer) {
    std::vector<Line> lines;
    lines.reserve(static_cast<std::size_t>(std::min<std::int64_t>(count, last_line())));
    while (static_cast<std::int64_t>(lines.size()) < count) {
      std::optional<Line> line = next_nonblank();
      const bool ended = !line || line->keyword();
      if (ended && allow_fewer && !lines.empty()) {
        if (line) next_ = static_cast<std::size_t>(line->number - 1);  // unread the keyword
        break;
      }
      if (!line)
        fail(last_line(), 0,
             fmt::format("the file ends after {} of the {} data lines expected in the {} section "
                         "(line {}) for {}",
                         lines.size(), count, name, keyword.number, what));
      if (line->keyword())
        fail(line->number, 0,
             fmt::format("the {} section (line {}) has {} of the {} data lines expected for {} "
                         "before '{}'",
                         name, keyword.number, lines.size(), count, what, line->joined()));
      lines.push_back(std::move(*line));
    }
    return lines;
  }

  // After a section's data lines the next non-blank line must be a keyword or the end.
  std::optional<Line> after_section(std::string_view name, std::int64_t count,
                                    const std::string& what) {
    std::optional<Line> line = next_nonblank();
    if (line && !line->keyword())
      fail(line->number, 0,
           fmt::format("the {} section has more than the {} lines expected for {}", name, count,
                       what));
    return line;
  }

  void check_columns(const Line& line, std::string_view name, std::size_t a, std::size_t b,
                     std::string_view layout) const {
    const std::size_t n = line.tokens.size();
    if (n != a && n != b)
      fail(line.number, 0, fmt::format("{} line has {} columns, expected {}", name, n, layout));
  }

  // Reads the section that `keyword` opens; returns the next section's keyword line.
  std::optional<Line> read_section(const Line& keyword) {
    const std::string name = keyword.joined();
    if (!contains(kHandledSections, name)) {
      if (contains(kOtherLammpsSections, name))
        fail(
            keyword.number, keyword.tokens[0].column,
            fmt::format("section '{}' is not supported: macromd reads atoms and bonds only", name));
      fail(keyword.number, keyword.tokens[0].column, fmt::format("unknown section '{}'", name),
           "expected Masses, Atoms, Velocities, Bonds, Bond Coeffs, Pair Coeffs or PairIJ Coeffs");
    }
    const auto seen = section_lines_.find(name);
    if (seen != section_lines_.end())
      fail(keyword.number, 0,
           fmt::format("second {} section (the first starts on line {})", name, seen->second));
    section_lines_[name] = keyword.number;

    const auto n_types = static_cast<std::int64_t>(data_.n_types);
    std::int64_t count = 0;
    std::string what;
    if (name == "Bonds" || name == "Bond Coeffs") {
      const bool coeffs = name == "Bond Coeffs";
      count = coeffs ? data_.n_bond_types : n_bonds_;
      what = coeffs ? fmt::format("{} bond types", count) : fmt::format("{} bonds", count);
      if (count == 0)
        fail(keyword.number, keyword.tokens[0].column,
             fmt::format("a {} section, but the header declares no {}", name,
                         coeffs ? "bond types" : "bonds"),
             coeffs ? "add 'N bond types' to the header" : "add 'N bonds' to the header");
      if (coeffs) check_bond_style(keyword);
    } else if (name == "Masses" || name == "Pair Coeffs") {
      count = n_types;
      what = fmt::format("{} atom types", n_types);
    } else if (name == "PairIJ Coeffs") {
      count = n_types * (n_types + 1) / 2;
      what = fmt::format("every pair of {} atom types", n_types);
    } else {
      count = n_atoms_;
      what = fmt::format("{} atoms", n_atoms_);
    }
    if (name == "Atoms") check_atom_style(keyword);
    // write_lammps_data lists only the types whose mass is set, so Masses may be short.
    const std::vector<Line> lines = section_lines(keyword, name, count, what, name == "Masses");
    if (name == "Masses") {
      read_masses(lines);
    } else if (name == "Atoms") {
      read_atoms(lines);
    } else if (name == "Velocities") {
      read_velocities(lines);
    } else if (name == "Bonds") {
      read_bonds(lines);
    } else if (name == "Bond Coeffs") {
      read_bond_coeffs(lines);
    }
    // Pair coefficients belong to the force field, which macromd sets up itself.
    return after_section(name, count, what);
  }

  // The style the comment names ("Atoms # full"); none: inferred from the first line's columns.
  void check_atom_style(const Line& keyword) {
    const Line style = split_line(keyword.comment, keyword.number);
    if (style.blank()) return;
    style_ = atom_style_named(style.tokens[0].text);
    if (style_) return;
    const auto column = static_cast<int>(style.tokens[0].text.data() - keyword.comment_line.data());
    fail(keyword.number, column + 1,
         fmt::format("Atoms section style '{}' is not supported", style.tokens[0].text),
         "the styles read are atomic (id type x y z), bond and molecular (id molecule type x y "
         "z) and full (id molecule type charge x y z), each with optional ix iy iz");
  }

  void check_bond_style(const Line& keyword) const {
    const Line style = split_line(keyword.comment, keyword.number);
    if (style.blank() || style.tokens[0].text == "harmonic") return;
    const auto column = static_cast<int>(style.tokens[0].text.data() - keyword.comment_line.data());
    fail(keyword.number, column + 1,
         fmt::format("Bond Coeffs of bond style '{}' are not supported", style.tokens[0].text),
         "macromd's bonds are harmonic: 'Bond Coeffs # harmonic' (type K r0)");
  }

  [[nodiscard]] int parse_type(const Line& line, const Token& t) const {
    const auto type = parse_int<std::int64_t>(line, t, "atom type");
    if (type < 1 || type > data_.n_types)
      fail(line.number, t.column,
           fmt::format("atom type {} is outside 1..{} (the header's atom types)", type,
                       data_.n_types));
    return static_cast<int>(type);
  }

  [[nodiscard]] std::int64_t parse_id(const Line& line, const Token& t) const {
    const auto id = parse_int<std::int64_t>(line, t, "atom id");
    if (id < 1) fail(line.number, t.column, fmt::format("atom id {} must be positive", id));
    return id;
  }

  void read_masses(const std::vector<Line>& lines) {
    std::vector<int> given(data_.masses.size(), 0);
    for (const Line& line : lines) {
      check_columns(line, "Masses", 2, 2, "2 (type mass)");
      const int type = parse_type(line, line.tokens[0]);
      const double mass = parse_double(line, line.tokens[1], "mass");
      if (!(mass > 0.0))
        fail(line.number, line.tokens[1].column,
             fmt::format("mass of atom type {} must be positive, got {}", type, mass));
      int& first = given[static_cast<std::size_t>(type - 1)];
      if (first != 0)
        fail(line.number, line.tokens[0].column,
             fmt::format("mass of atom type {} is given twice (first on line {})", type, first));
      first = line.number;
      data_.masses[static_cast<std::size_t>(type - 1)] = mass;
      data_.mass_lines[static_cast<std::size_t>(type - 1)] = line.number;
    }
  }

  // Without a "# style" comment, the first line's columns tell the style (5, 6 or 7 before the
  // image flags); 6 is read as molecular, whose columns are bond's.
  [[nodiscard]] const AtomStyle& style_of(const Line& first) const {
    if (style_) return *style_;
    const std::size_t n = first.tokens.size();
    for (const AtomStyle& s : kAtomStyles)
      if (n == s.columns() || n == s.columns() + 3) return s.name == "bond" ? kAtomStyles[2] : s;
    fail(first.number, 0, fmt::format("Atoms line has {} columns, which is no style read here", n),
         "atomic: id type x y z; molecular: id molecule type x y z; full: id molecule type "
         "charge x y z; each with optional ix iy iz; or name the style: 'Atoms # full'");
  }

  void read_atoms(const std::vector<Line>& lines) {
    data_.atoms.reserve(lines.size());
    index_.reserve(lines.size());
    if (lines.empty()) return;
    const AtomStyle& style = style_of(lines.front());
    data_.atom_style = std::string(style.name);
    const std::size_t n = style.columns();
    const std::string layout = fmt::format(
        "{} (id {}type {}x y z) or {} (with ix iy iz) for {} style", n,
        style.molecule ? "molecule " : "", style.charge ? "charge " : "", n + 3, style.name);
    for (const Line& line : lines) {
      check_columns(line, "Atoms", n, n + 3, layout);
      LammpsAtom atom{};
      atom.line = line.number;
      std::size_t k = 0;
      atom.id = parse_id(line, line.tokens[k++]);
      if (style.molecule) {
        atom.molecule = parse_int<std::int64_t>(line, line.tokens[k++], "molecule id");
        if (atom.molecule < 0)
          fail(line.number, line.tokens[k - 1].column,
               fmt::format("molecule id {} must not be negative", atom.molecule));
      }
      atom.type = parse_type(line, line.tokens[k++]);
      if (style.charge) atom.charge = parse_double(line, line.tokens[k++], "charge");
      for (int d = 0; d < 3; ++d) atom.x[d] = parse_double(line, line.tokens[k++], kAxis[d]);
      if (line.tokens.size() == n + 3)
        for (int d = 0; d < 3; ++d)
          atom.image[d] = parse_int<int>(line, line.tokens[k++], kImageFlag[d]);
      const auto [it, inserted] =
          index_.try_emplace(atom.id, AtomRef{data_.atoms.size(), line.number});
      if (!inserted)
        fail(line.number, line.tokens[0].column,
             fmt::format("atom id {} appears twice in the Atoms section (first on line {})",
                         atom.id, it->second.line));
      data_.atoms.push_back(atom);
    }
  }

  // Velocities are matched to atoms at the end, so the two sections may come in either order.
  void read_velocities(const std::vector<Line>& lines) {
    velocities_.reserve(lines.size());
    for (const Line& line : lines) {
      check_columns(line, "Velocities", 4, 4, "4 (id vx vy vz)");
      PendingVelocity v{};
      v.id = parse_id(line, line.tokens[0]);
      v.line = line.number;
      v.column = line.tokens[0].column;
      for (int d = 0; d < 3; ++d) v.v[d] = parse_double(line, line.tokens[1 + d], kVelocity[d]);
      velocities_.push_back(v);
    }
  }

  void read_bonds(const std::vector<Line>& lines) {
    data_.bonds.reserve(lines.size());
    std::unordered_map<std::int64_t, int> seen;
    for (const Line& line : lines) {
      check_columns(line, "Bonds", 4, 4, "4 (id type atom1 atom2)");
      LammpsBond bond{};
      bond.line = line.number;
      bond.id = parse_int<std::int64_t>(line, line.tokens[0], "bond id");
      if (bond.id < 1)
        fail(line.number, line.tokens[0].column,
             fmt::format("bond id {} must be positive", bond.id));
      const auto [it, fresh] = seen.try_emplace(bond.id, line.number);
      if (!fresh)
        fail(line.number, line.tokens[0].column,
             fmt::format("bond id {} appears twice in the Bonds section (first on line {})",
                         bond.id, it->second));
      bond.type = parse_bond_type(line, line.tokens[1]);
      bond.a = parse_id(line, line.tokens[2]);
      bond.b = parse_id(line, line.tokens[3]);
      if (bond.a == bond.b)
        fail(line.number, line.tokens[3].column,
             fmt::format("bond {} joins atom {} to itself", bond.id, bond.a));
      data_.bonds.push_back(bond);
    }
  }

  [[nodiscard]] int parse_bond_type(const Line& line, const Token& t) const {
    const auto type = parse_int<std::int64_t>(line, t, "bond type");
    if (type < 1 || type > data_.n_bond_types)
      fail(line.number, t.column,
           fmt::format("bond type {} is outside 1..{} (the header's bond types)", type,
                       data_.n_bond_types));
    return static_cast<int>(type);
  }

  void read_bond_coeffs(const std::vector<Line>& lines) {
    data_.bond_coeffs.assign(static_cast<std::size_t>(data_.n_bond_types), LammpsBondCoeff{});
    for (const Line& line : lines) {
      check_columns(line, "Bond Coeffs", 3, 3, "3 (type K r0) for bond style harmonic");
      const int type = parse_bond_type(line, line.tokens[0]);
      LammpsBondCoeff& c = data_.bond_coeffs[static_cast<std::size_t>(type - 1)];
      if (c.line != 0)
        fail(line.number, line.tokens[0].column,
             fmt::format("Bond Coeffs give bond type {} twice (first on line {})", type, c.line));
      c.k_lammps = parse_double(line, line.tokens[1], "K");
      c.r0 = parse_double(line, line.tokens[2], "r0");
      if (!(c.k_lammps > 0.0))
        fail(line.number, line.tokens[1].column,
             fmt::format("K of bond type {} must be positive, got {}", type, c.k_lammps));
      if (c.r0 < 0.0)
        fail(line.number, line.tokens[2].column,
             fmt::format("r0 of bond type {} must not be negative, got {}", type, c.r0));
      c.line = line.number;
    }
  }

  void finish() {
    if (n_atoms_ > 0 && !section_lines_.contains("Atoms"))
      fail(header_lines_.at("atoms"), 0,
           fmt::format("the header says {} atoms but the file has no Atoms section", n_atoms_));
    if (n_bonds_ > 0 && !section_lines_.contains("Bonds"))
      fail(header_lines_.at("bonds"), 0,
           fmt::format("the header says {} bonds but the file has no Bonds section", n_bonds_));
    if (!data_.bonds.empty() && data_.atom_style == "atomic")
      fail(section_lines_.at("Bonds"), 1,
           "the file has bonds, but its Atoms are in atomic style, which has none",
           "bonded atoms are written in style bond, molecular or full (id molecule type ...)");
    for (const LammpsBond& bond : data_.bonds)
      for (const std::int64_t atom : {bond.a, bond.b})
        if (!index_.contains(atom)) {
          const Line line = split_line(text_[static_cast<std::size_t>(bond.line - 1)], bond.line);
          fail(bond.line, line.tokens[atom == bond.a ? 2 : 3].column,
               fmt::format("bond {} joins atom {}, which is not in the Atoms section", bond.id,
                           atom));
        }
    if (velocities_.empty()) return;
    data_.velocities.assign(data_.atoms.size(), {0.0, 0.0, 0.0});
    std::vector<int> given(data_.atoms.size(), 0);
    for (const PendingVelocity& v : velocities_) {
      const auto it = index_.find(v.id);
      if (it == index_.end())
        fail(
            v.line, v.column,
            fmt::format("Velocities line for atom id {}, which is not in the Atoms section", v.id));
      int& first = given[it->second.index];
      if (first != 0)
        fail(v.line, v.column,
             fmt::format("Velocities give atom id {} twice (first on line {})", v.id, first));
      first = v.line;
      data_.velocities[it->second.index] = v.v;
    }
  }

  struct AtomRef {
    std::size_t index;
    int line;
  };

  std::string path_;
  std::vector<std::string> text_;
  std::size_t next_ = 0;  // index into text_ of the next unread line
  LammpsData data_;
  std::int64_t n_atoms_ = 0;
  std::int64_t n_bonds_ = 0;
  const AtomStyle* style_ = nullptr;  // named by the Atoms comment; null: inferred
  std::unordered_map<std::string_view, int> header_lines_;  // keyword -> line number
  std::unordered_map<std::string, int> section_lines_;      // section name -> keyword line
  std::unordered_map<std::int64_t, AtomRef> index_;         // atom id -> position in atoms
  std::vector<PendingVelocity> velocities_;
};

[[nodiscard]] std::vector<std::string> read_lines(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError("cannot open LAMMPS data file: it is a directory", SourcePosition{path, 0, 0});
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(fmt::format("cannot open LAMMPS data file: {}", std::strerror(errno)),
                     SourcePosition{path, 0, 0});
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) {
    // Files edited on Windows end lines with "\r\n".
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(std::move(line));
  }
  if (in.bad())
    throw InputError("cannot read LAMMPS data file (I/O error)", SourcePosition{path, 0, 0});
  return lines;
}

}  // namespace

LammpsData read_lammps_data(const std::string& path) {
  return DataFileParser(path, read_lines(path)).parse();
}

void write_lammps_data(const std::string& path, const LammpsData& data) {
  if (!data.velocities.empty() && data.velocities.size() != data.atoms.size())
    throw std::invalid_argument(fmt::format("LammpsData has {} velocities for {} atoms",
                                            data.velocities.size(), data.atoms.size()));
  if (data.masses.size() > static_cast<std::size_t>(data.n_types))
    throw std::invalid_argument(fmt::format("LammpsData has {} masses for {} atom types",
                                            data.masses.size(), data.n_types));
  for (const LammpsAtom& a : data.atoms)
    if (a.type < 1 || a.type > data.n_types)
      throw std::invalid_argument(
          fmt::format("atom {} has type {} outside 1..{}", a.id, a.type, data.n_types));
  const AtomStyle* style = atom_style_named(data.atom_style);
  if (!style) throw std::invalid_argument("LammpsData has atom style " + data.atom_style);
  if (!data.bonds.empty() && !style->molecule)
    throw std::invalid_argument("LammpsData has bonds in atom style " + data.atom_style);
  for (const LammpsBond& b : data.bonds)
    if (b.type < 1 || b.type > data.n_bond_types)
      throw std::invalid_argument(
          fmt::format("bond {} has type {} outside 1..{}", b.id, b.type, data.n_bond_types));
  if (!data.bond_coeffs.empty() &&
      data.bond_coeffs.size() != static_cast<std::size_t>(data.n_bond_types))
    throw std::invalid_argument(fmt::format("LammpsData has {} bond coefficients for {} bond types",
                                            data.bond_coeffs.size(), data.n_bond_types));

  // A title spanning lines would turn its second line into a header line.
  std::string title = data.title;
  std::replace_if(
      title.begin(), title.end(), [](char c) { return c == '\n' || c == '\r'; }, ' ');

  // Formatted in memory and written by write_file_atomically: an fmt::ostream that fails on a
  // full disk throws again from its destructor, which ends the program.
  fmt::memory_buffer text;
  const auto out = std::back_inserter(text);
  fmt::format_to(out, "{}\n\n{} atoms\n{} atom types\n", title, data.atoms.size(), data.n_types);
  if (style->molecule)
    fmt::format_to(out, "{} bonds\n{} bond types\n", data.bonds.size(), data.n_bond_types);
  fmt::format_to(out, "\n");
  for (int d = 0; d < 3; ++d)
    fmt::format_to(out, "{:.17g} {:.17g} {}lo {}hi\n", data.lo[d], data.hi[d], kAxis[d], kAxis[d]);
  if (std::any_of(data.masses.begin(), data.masses.end(), [](double m) { return m > 0.0; })) {
    fmt::format_to(out, "\nMasses\n\n");
    for (std::size_t t = 0; t < data.masses.size(); ++t)
      if (data.masses[t] > 0.0) fmt::format_to(out, "{} {:.17g}\n", t + 1, data.masses[t]);
  }
  if (!data.bond_coeffs.empty()) {
    fmt::format_to(out, "\nBond Coeffs # harmonic\n\n");
    for (std::size_t t = 0; t < data.bond_coeffs.size(); ++t)
      fmt::format_to(out, "{} {:.17g} {:.17g}\n", t + 1, data.bond_coeffs[t].k_lammps,
                     data.bond_coeffs[t].r0);
  }
  fmt::format_to(out, "\nAtoms # {}\n\n", style->name);
  for (const LammpsAtom& a : data.atoms) {
    fmt::format_to(out, "{} ", a.id);
    if (style->molecule) fmt::format_to(out, "{} ", a.molecule);
    fmt::format_to(out, "{} ", a.type);
    if (style->charge) fmt::format_to(out, "{:.17g} ", a.charge);
    fmt::format_to(out, "{:.17g} {:.17g} {:.17g} {} {} {}\n", a.x[0], a.x[1], a.x[2], a.image[0],
                   a.image[1], a.image[2]);
  }
  if (!data.velocities.empty()) {
    fmt::format_to(out, "\nVelocities\n\n");
    for (std::size_t i = 0; i < data.atoms.size(); ++i) {
      const auto& v = data.velocities[i];
      fmt::format_to(out, "{} {:.17g} {:.17g} {:.17g}\n", data.atoms[i].id, v[0], v[1], v[2]);
    }
  }
  if (!data.bonds.empty()) {
    fmt::format_to(out, "\nBonds\n\n");
    for (const LammpsBond& b : data.bonds)
      fmt::format_to(out, "{} {} {} {}\n", b.id, b.type, b.a, b.b);
  }
  try {
    write_file_atomically(path, fmt::to_string(text));
  } catch (const RunError& e) {
    throw RunError(fmt::format("cannot write LAMMPS data file '{}': {}", path, e.what()));
  }
}

}  // namespace macromd
