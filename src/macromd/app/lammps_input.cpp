#include "macromd/app/lammps_input.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <vector>

#include "macromd/core/error.hpp"
#include "macromd/io/lammps_data.hpp"
#include "macromd/scenario/toml_text.hpp"

namespace macromd {
namespace {

namespace fs = std::filesystem;

struct Word {
  std::string text;
  int column;  // 1-based
};

struct Command {
  std::string file;
  int line = 0;
  std::vector<Word> words;
  [[nodiscard]] const std::string& name() const { return words[0].text; }
  [[nodiscard]] SourcePosition at(std::size_t word = 0) const {
    return {file, line, word < words.size() ? words[word].column : 0};
  }
  [[noreturn]] void fail(std::size_t word, const std::string& message,
                         std::string hint = {}) const {
    throw InputError(message, at(word), std::move(hint));
  }
  void need(std::size_t n, const std::string& usage) const {
    if (words.size() < n)
      fail(0, fmt::format("'{}' needs more arguments", name()), "usage: " + usage);
  }
  [[nodiscard]] double number(std::size_t k) const {
    need(k + 1, name() + " ...");
    try {
      std::size_t used = 0;
      const double v = std::stod(words[k].text, &used);
      if (used == words[k].text.size() && std::isfinite(v)) return v;
    } catch (const std::exception&) {
    }
    fail(k, fmt::format("expected a number, got '{}'", words[k].text));
  }
  [[nodiscard]] std::int64_t integer(std::size_t k) const {
    const double v = number(k);
    if (v != std::floor(v)) fail(k, fmt::format("expected an integer, got '{}'", words[k].text));
    return static_cast<std::int64_t>(v);
  }
};

// Commands read from a file (and the files it includes), with variables substituted.
class Reader {
 public:
  explicit Reader(std::map<std::string, std::string> variables)
      : variables_(std::move(variables)) {}

  std::vector<std::string> lines(const std::string& path, const SourcePosition& from) {
    std::ifstream in(path);
    if (!in) throw InputError(fmt::format("cannot read LAMMPS input '{}'", path), from);
    std::vector<std::string> out;
    for (std::string line; std::getline(in, line);) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      out.push_back(line);
    }
    return out;
  }

  // The value of `${name}` / `$x`.
  std::string lookup(const std::string& name, const SourcePosition& at) const {
    const auto it = variables_.find(name);
    if (it == variables_.end())
      throw InputError(fmt::format("variable '{}' is not defined", name), at,
                       "define it with 'variable NAME index VALUE' or -var NAME VALUE");
    return it->second;
  }

  std::string substitute(const std::string& text, const std::string& file, int line) const {
    std::string out;
    for (std::size_t i = 0; i < text.size(); ++i) {
      if (text[i] != '$' || i + 1 >= text.size()) {
        out += text[i];
        continue;
      }
      const SourcePosition at{file, line, static_cast<int>(i) + 1};
      if (text[i + 1] == '{') {
        const std::size_t end = text.find('}', i);
        if (end == std::string::npos) throw InputError("unterminated ${", at);
        out += lookup(text.substr(i + 2, end - i - 2), at);
        i = end;
      } else if (text[i + 1] == '(') {
        throw InputError("immediate variables $(...) are not translated", at);
      } else {
        out += lookup(std::string(1, text[i + 1]), at);
        ++i;
      }
    }
    return out;
  }

  static std::vector<Word> split(const std::string& text) {
    std::vector<Word> words;
    std::size_t i = 0;
    while (i < text.size()) {
      while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
      if (i >= text.size()) break;
      const std::size_t start = i;
      if (text[i] == '"' || text[i] == '\'') {
        const char quote = text[i];
        const std::size_t end = text.find(quote, i + 1);
        const std::size_t stop = end == std::string::npos ? text.size() : end;
        words.push_back({text.substr(i + 1, stop - i - 1), static_cast<int>(start) + 1});
        i = stop + 1;
        continue;
      }
      while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i]))) ++i;
      words.push_back({text.substr(start, i - start), static_cast<int>(start) + 1});
    }
    return words;
  }

  // Reads `path`, calling `handle` for each command in order; `include` recurses here.
  template <class Handle>
  void read(const std::string& path, const SourcePosition& from, Handle&& handle) {
    const std::vector<std::string> text = lines(path, from);
    for (std::size_t k = 0; k < text.size(); ++k) {
      const int number = static_cast<int>(k) + 1;
      std::string line = text[k];
      // '&' at the end joins the next line.
      while (!line.empty() && line.back() == '&' && k + 1 < text.size()) {
        line.pop_back();
        line += ' ' + text[++k];
      }
      if (const std::size_t hash = line.find('#'); hash != std::string::npos) line.resize(hash);
      Command c{path, number, split(substitute(line, path, number))};
      if (c.words.empty()) continue;
      if (c.name() == "include") {
        c.need(2, "include FILE");
        fs::path inc = c.words[1].text;
        if (inc.is_relative()) inc = fs::path(path).parent_path() / inc;
        read(inc.string(), c.at(1), handle);
        continue;
      }
      if (c.name() == "variable") {
        c.need(4, "variable NAME index|string|equal VALUE");
        const std::string& style = c.words[2].text;
        if (style != "index" && style != "string" && style != "equal")
          c.fail(2, fmt::format("variable style '{}' is not translated", style),
                 "use index, string or equal with a number");
        if (style == "equal") (void)c.number(3);
        // LAMMPS: an index variable set on the command line (-var) wins over the script's.
        if (style == "index" && variables_.contains(c.words[1].text)) continue;
        variables_[c.words[1].text] = c.words[3].text;
        continue;
      }
      handle(c);
    }
  }

 private:
  std::map<std::string, std::string> variables_;
};

constexpr std::array<const char*, 3> kAxes = {"x", "y", "z"};

int axis_of(const Command& c, std::size_t k, char letter) {
  const std::string& w = c.words[k].text;
  if (w.size() == 3 && w[0] >= 'x' && w[0] <= 'z' && w[1] == letter) return w[0] - 'x';
  c.fail(k, fmt::format("expected xlo/xhi/ylo/yhi/zlo/zhi, got '{}'", w));
}

struct PairCoeff {
  double epsilon, sigma;
  std::optional<double> cutoff;
};

struct Fix {
  Command command;
  std::string group;
};

// Everything the script set up, gathered command by command, then written as a scenario.
class Translator {
 public:
  explicit Translator(std::string scenario_dir) : scenario_dir_(std::move(scenario_dir)) {}

  void handle(const Command& c) {
    const std::string& n = c.name();
    if (n == "units") {
      c.need(2, "units lj");
      if (c.words[1].text != "lj")
        c.fail(1, fmt::format("units {} is not translated: macromd works in reduced (lj) units",
                              c.words[1].text));
    } else if (n == "dimension") {
      dimension_ = static_cast<int>(c.integer(1));
      if (dimension_ != 2 && dimension_ != 3) c.fail(1, "dimension must be 2 or 3");
    } else if (n == "boundary") {
      c.need(4, "boundary X Y Z");
      for (int d = 0; d < 3; ++d) {
        const std::string& b = c.words[1 + d].text;
        if (b == "p")
          periodic_[d] = true;
        else if (b == "f")
          periodic_[d] = false;
        else
          c.fail(1 + d, fmt::format("boundary '{}' is not translated", b),
                 "p (periodic) or f (fixed; reflecting with fix wall/reflect)");
      }
    } else if (n == "atom_style") {
      c.need(2, "atom_style atomic");
      if (c.words[1].text != "atomic")
        c.fail(1,
               fmt::format("atom_style {} is not translated (bonds are not read yet)",
                           c.words[1].text),
               "atom_style atomic");
    } else if (n == "read_data") {
      read_data(c);
    } else if (n == "mass") {
      need_data(c);
      masses_[static_cast<int>(c.integer(1))] = c.number(2);
    } else if (n == "group") {
      group(c);
    } else if (n == "pair_style") {
      c.need(3, "pair_style lj/cut CUTOFF");
      if (c.words[1].text != "lj/cut")
        c.fail(1, fmt::format("pair_style {} is not translated: only lj/cut, until macromd's pair "
                              "potential registry ([[pair]] potential = ...) is on this branch",
                              c.words[1].text));
      global_cutoff_ = c.number(2);
    } else if (n == "pair_coeff") {
      pair_coeff(c);
    } else if (n == "pair_modify") {
      c.need(3, "pair_modify shift yes");
      if (c.words[1].text != "shift" || c.words[2].text != "yes" || c.words.size() != 3)
        c.fail(1, "only 'pair_modify shift yes' is translated",
               "macromd's Lennard-Jones is shifted to zero at the cutoff");
      shift_ = true;
    } else if (n == "neighbor") {
      c.need(3, "neighbor SKIN bin");
      skin_ = c.number(1);
    } else if (n == "neigh_modify") {
      // macromd rebuilds when a particle has moved skin/2 (LAMMPS's check yes every 1 delay 0):
      // the choice of steps changes summation order only, never which pairs interact.
    } else if (n == "timestep") {
      timestep_ = c.number(1);
    } else if (n == "fix") {
      fix(c);
    } else if (n == "fix_modify") {
      // energy/virial of walls: macromd always counts them (docs/file-formats.md).
    } else if (n == "velocity") {
      velocity(c);
    } else if (n == "thermo") {
      thermo_ = c.integer(1);
    } else if (n == "thermo_style") {
      // macromd's thermo.csv has its own columns (temperature, pressure, energies, ...).
    } else if (n == "thermo_modify") {
      for (std::size_t k = 1; k < c.words.size(); ++k) {
        if (c.words[k].text == "norm") {
          c.need(k + 2, "thermo_modify norm yes|no");
          norm_ = c.words[k + 1].text == "yes";
          ++k;
        } else if (c.words[k].text == "format") {
          k = c.words.size();  // output formatting only
        } else {
          c.fail(k, fmt::format("thermo_modify {} is not translated", c.words[k].text));
        }
      }
    } else if (n == "run") {
      need_data(c);
      stages_.push_back(c.integer(1));
    } else if (n == "dump") {
      c.need(6, "dump ID all atom|custom N FILE ...");
      if (c.words[2].text != "all") c.fail(2, "only dumps of group all are translated");
      dumps_.push_back({c.integer(4), fs::path(c.words[5].text).filename().string()});
    } else if (n == "write_dump") {
      c.need(4, "write_dump all atom|custom FILE ...");
      final_dumps_.push_back(fs::path(c.words[3].text).filename().string());
    } else {
      c.fail(0, fmt::format("LAMMPS command '{}' is not translated by macromd from-lammps", n),
             "see docs/from-lammps.md for the commands it knows");
    }
  }

  std::string scenario(const std::string& input) const;

 private:
  void need_data(const Command& c) const {
    if (!data_) c.fail(0, fmt::format("'{}' before read_data", c.name()));
  }

  void read_data(const Command& c) {
    c.need(2, "read_data FILE");
    if (c.words.size() > 2) c.fail(2, "read_data keywords are not translated");
    fs::path path = c.words[1].text;
    if (path.is_relative()) path = fs::path(c.file).parent_path() / path;
    data_path_ = fs::absolute(path).lexically_normal();
    data_ = read_lammps_data(data_path_.string());
    for (int t = 1; t <= data_->n_types; ++t)
      if (data_->masses[static_cast<std::size_t>(t - 1)] > 0)
        masses_[t] = data_->masses[static_cast<std::size_t>(t - 1)];
    std::set<std::int64_t> all;
    for (const LammpsAtom& a : data_->atoms) all.insert(a.id);
    groups_["all"] = all;
  }

  void group(const Command& c) {
    need_data(c);
    c.need(4, "group NAME type|id|subtract ...");
    const std::string& style = c.words[2].text;
    std::set<std::int64_t> members;
    if (style == "type" || style == "id") {
      for (std::size_t k = 3; k < c.words.size(); ++k) {
        const std::string& w = c.words[k].text;
        const std::size_t colon = w.find(':');
        std::int64_t lo = 0, hi = 0;
        try {
          lo = std::stoll(w.substr(0, colon));
          hi = colon == std::string::npos ? lo : std::stoll(w.substr(colon + 1));
        } catch (const std::exception&) {
          c.fail(k, fmt::format("expected I or I:J, got '{}'", w));
        }
        for (const LammpsAtom& a : data_->atoms) {
          const std::int64_t key = style == "type" ? a.type : a.id;
          if (key >= lo && key <= hi) members.insert(a.id);
        }
      }
    } else if (style == "subtract") {
      members = group_named(c, 3);
      for (std::size_t k = 4; k < c.words.size(); ++k)
        for (std::int64_t id : group_named(c, k)) members.erase(id);
    } else {
      c.fail(2, fmt::format("group style '{}' is not translated", style),
             "type, id (I or I:J) or subtract");
    }
    groups_[c.words[1].text] = members;
  }

  const std::set<std::int64_t>& group_named(const Command& c, std::size_t k) const {
    const auto it = groups_.find(c.words[k].text);
    if (it == groups_.end()) c.fail(k, fmt::format("no group '{}'", c.words[k].text));
    return it->second;
  }

  void pair_coeff(const Command& c) {
    need_data(c);
    c.need(5, "pair_coeff I J EPSILON SIGMA [CUTOFF]");
    const auto types = [&](std::size_t k) {
      if (c.words[k].text == "*") return std::pair<int, int>{1, data_->n_types};
      const int t = static_cast<int>(c.integer(k));
      if (t < 1 || t > data_->n_types)
        c.fail(k, fmt::format("type {} is outside 1..{}", t, data_->n_types));
      return std::pair<int, int>{t, t};
    };
    const auto [i0, i1] = types(1);
    const auto [j0, j1] = types(2);
    PairCoeff p{c.number(3), c.number(4), std::nullopt};
    if (c.words.size() > 5) p.cutoff = c.number(5);
    if (c.words.size() > 6) c.fail(6, "too many pair_coeff arguments");
    for (int i = i0; i <= i1; ++i)
      for (int j = j0; j <= j1; ++j) coeffs_[{std::min(i, j), std::max(i, j)}] = p;
  }

  void fix(const Command& c) {
    c.need(4, "fix ID GROUP STYLE ...");
    need_data(c);
    (void)group_named(c, 2);
    const std::string& style = c.words[3].text;
    static const std::set<std::string> known = {
        "nve", "setforce", "move", "gravity", "viscous", "wall/reflect", "wall/lj93", "enforce2d"};
    if (style == "langevin")
      c.fail(3,
             "fix langevin is not translated: LAMMPS's random numbers are its own, so no run "
             "could agree with it step by step",
             "use a [[stage]] thermostat = { type = \"langevin\", ... } for a statistically "
             "equivalent run");
    if (!known.contains(style))
      c.fail(3, fmt::format("fix {} is not translated by macromd from-lammps", style));
    fixes_.push_back({c, c.words[2].text});
  }

  void velocity(const Command& c) {
    c.need(3, "velocity GROUP set VX VY VZ");
    if (c.words[2].text == "create")
      c.fail(2, "velocity create is not translated: LAMMPS's random generator is its own",
             "write the velocities to the data file (write_data) and read them with read_data");
    if (c.words[2].text != "set") c.fail(2, "only 'velocity GROUP set VX VY VZ' is translated");
    bool box_units = false;
    for (std::size_t k = 6; k + 1 < c.words.size(); k += 2)
      if (c.words[k].text == "units") box_units = c.words[k + 1].text == "box";
    if (!box_units)
      c.fail(2, "velocity set with units lattice (LAMMPS's default) is not translated",
             "add 'units box'");
    velocity_sets_.push_back({c, c.words[1].text});
  }

  std::string scenario_dir_;
  int dimension_ = 3;
  std::array<bool, 3> periodic_{true, true, true};
  fs::path data_path_;
  std::optional<LammpsData> data_;
  std::map<int, double> masses_;
  std::map<std::string, std::set<std::int64_t>> groups_;
  double global_cutoff_ = 0.0;
  std::map<std::pair<int, int>, PairCoeff> coeffs_;
  bool shift_ = false;
  double skin_ = 0.3, timestep_ = 0.005;
  std::vector<Fix> fixes_;
  std::vector<Fix> velocity_sets_;
  std::int64_t thermo_ = 0;
  bool norm_ = true;  // the lj-units default
  std::vector<std::int64_t> stages_;
  std::vector<std::pair<std::int64_t, std::string>> dumps_;
  std::vector<std::string> final_dumps_;
};

// "[1, [3, 7]]" from a set of ids.
std::string id_ranges(const std::set<std::int64_t>& ids) {
  std::string out;
  for (auto it = ids.begin(); it != ids.end();) {
    const std::int64_t first = *it;
    std::int64_t last = first;
    for (++it; it != ids.end() && *it == last + 1; ++it) last = *it;
    out += fmt::format("{}[{}, {}]", out.empty() ? "" : ", ", first, last);
  }
  return "[" + out + "]";
}

struct Body {
  std::string name, role;
  std::set<std::int64_t> ids;
  std::vector<double> velocity;
};

std::string Translator::scenario(const std::string& input) const {
  const SourcePosition end{input, 0, 0};
  if (!data_) throw InputError("the input has no read_data: nothing to translate", end);
  if (stages_.empty()) throw InputError("the input has no run command", end);
  if (global_cutoff_ == 0.0) throw InputError("the input has no pair_style lj/cut", end);
  if (!shift_)
    throw InputError("the input has no 'pair_modify shift yes'", end,
                     "macromd's Lennard-Jones is shifted to zero at the cutoff; add it to the "
                     "input, or the energies will differ by the shift");
  const int dim = dimension_;
  std::vector<std::string> boundary(static_cast<std::size_t>(dim), "periodic");
  for (int d = 0; d < dim; ++d)
    if (!periodic_[d]) boundary[static_cast<std::size_t>(d)] = "open";

  // Bodies by what moves the atoms; every atom in exactly one.
  std::map<std::int64_t, std::string> owner;
  std::vector<Body> bodies;
  std::set<std::int64_t> integrated;
  std::string walls;
  std::vector<std::pair<const Fix*, std::string>>
      fields;  // gravity/drag: fix, text before the selection
  const auto claim = [&](const Fix& f, const std::string& role, std::vector<double> v) {
    Body b{f.group, role, groups_.at(f.group), std::move(v)};
    for (std::int64_t id : b.ids) {
      const auto [it, fresh] = owner.emplace(id, b.name);
      if (!fresh)
        f.command.fail(2, fmt::format("atom {} of group '{}' is already moved as part of '{}'", id,
                                      f.group, it->second));
    }
    bodies.push_back(std::move(b));
  };
  for (const Fix& f : fixes_) {
    const Command& c = f.command;
    const std::string& style = c.words[3].text;
    const std::set<std::int64_t>& members = groups_.at(f.group);
    if (style == "nve") {
      integrated.insert(members.begin(), members.end());
    } else if (style == "setforce") {
      c.need(7, "fix ID GROUP setforce 0 0 0");
      for (std::size_t k = 4; k < 7; ++k)
        if (c.words[k].text == "NULL" || c.number(k) != 0.0)
          c.fail(k, "only setforce 0 0 0 (a group held in place) is translated");
      for (std::size_t i = 0; i < data_->atoms.size(); ++i)
        if (members.contains(data_->atoms[i].id) && !data_->velocities.empty())
          for (double v : data_->velocities[i])
            if (v != 0.0)
              c.fail(2, fmt::format("atom {} of group '{}' has a velocity in the data file: "
                                    "LAMMPS moves it on at that speed, macromd's fixed bodies "
                                    "stand still",
                                    data_->atoms[i].id, f.group));
      claim(f, "fixed", {});
    } else if (style == "move") {
      c.need(8, "fix ID GROUP move linear VX VY VZ units box");
      if (c.words[4].text != "linear") c.fail(4, "only fix move linear is translated");
      bool box_units = false;
      for (std::size_t k = 8; k + 1 < c.words.size(); k += 2)
        if (c.words[k].text == "units") box_units = c.words[k + 1].text == "box";
      if (!box_units)
        c.fail(3,
               "fix move with units lattice (LAMMPS's default) needs a lattice, which a "
               "read_data input does not define",
               "add 'units box'");
      std::vector<double> v;
      for (int d = 0; d < dim; ++d) {
        if (c.words[5 + d].text == "NULL")
          c.fail(5 + d, "NULL velocity components are not translated");
        v.push_back(c.number(5 + static_cast<std::size_t>(d)));
      }
      claim(f, "tool", v);
    } else if (style == "gravity") {
      c.need(9, "fix ID GROUP gravity MAGNITUDE vector X Y Z");
      if (c.words[5].text != "vector")
        c.fail(5, "only 'gravity MAGNITUDE vector X Y Z' is translated");
      const double g = c.number(4);
      std::array<double, 3> u{c.number(6), c.number(7), c.number(8)};
      const double len = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
      if (len == 0.0) c.fail(6, "the gravity vector is zero");
      std::vector<double> gv;
      for (int d = 0; d < dim; ++d) gv.push_back(g * u[static_cast<std::size_t>(d)] / len);
      fields.emplace_back(&f, fmt::format("\n[[gravity]]\ng = {}\n", toml_floats(gv)));
    } else if (style == "viscous") {
      c.need(5, "fix ID GROUP viscous GAMMA");
      fields.emplace_back(&f, fmt::format("\n[[drag]]\ngamma = {}\n", toml_float(c.number(4))));
    } else if (style == "wall/reflect") {
      std::array<int, 3> sides{};
      for (std::size_t k = 4; k + 1 < c.words.size(); k += 2) {
        const int a = axis_of(c, k, c.words[k].text[1] == 'l' ? 'l' : 'h');
        if (c.words[k + 1].text != "EDGE") c.fail(k + 1, "only walls at EDGE are translated");
        if (a >= dim || periodic_[a]) c.fail(k, "a reflecting wall needs boundary f on its axis");
        sides[a] |= c.words[k].text[1] == 'l' ? 1 : 2;
      }
      for (int d = 0; d < dim; ++d) {
        if (sides[d] == 3) boundary[static_cast<std::size_t>(d)] = "reflecting";
        if (sides[d] == 1 || sides[d] == 2)
          c.fail(4, fmt::format("a reflecting wall on one side of {} only is not translated",
                                kAxes[d]));
      }
    } else if (style == "wall/lj93") {
      c.need(8, "fix ID all wall/lj93 FACE EDGE|COORD EPSILON SIGMA CUTOFF");
      const std::string& face = c.words[4].text;
      const int a = axis_of(c, 4, face[1] == 'l' ? 'l' : 'h');
      if (a >= dim || periodic_[a]) c.fail(4, "a wall needs boundary f on its axis");
      const bool lo = face[1] == 'l';
      const double position =
          c.words[5].text == "EDGE" ? (lo ? data_->lo[a] : data_->hi[a]) : c.number(5);
      if (c.words.size() > 8) c.fail(8, "fix wall/lj93 keywords are not translated");
      walls += fmt::format(
          "\n[[wall]]\nname = {}\naxis = {}\nposition = {}\nside = {}\nkind = \"lj93\"\n"
          "epsilon = {}\nsigma = {}\ncutoff = {}\n",
          toml_string(c.words[1].text + "_" + face), toml_string(kAxes[a]), toml_float(position),
          toml_string(lo ? "lo" : "hi"), toml_float(c.number(6)), toml_float(c.number(7)),
          toml_float(c.number(8)));
    }
    // enforce2d: a 2D scenario has no z.
  }
  for (const Fix& v : velocity_sets_) {
    const auto tool = std::find_if(bodies.begin(), bodies.end(), [&](const Body& b) {
      return b.role == "tool" && b.name == v.group;
    });
    if (tool == bodies.end())
      v.command.fail(1, "velocity set is translated only for a group moved by fix move",
                     "give free atoms their velocities in the data file");
  }
  std::set<std::string> nve_groups;
  for (const Fix& f : fixes_)
    if (f.command.words[3].text == "nve") nve_groups.insert(f.group);
  Body free{nve_groups.size() == 1 && *nve_groups.begin() != "all" ? *nve_groups.begin() : "free",
            "free",
            {},
            {}};
  Body held{"unintegrated", "fixed", {}, {}};
  for (const LammpsAtom& a : data_->atoms) {
    if (owner.contains(a.id)) continue;
    (integrated.contains(a.id) ? free : held).ids.insert(a.id);
  }
  if (!held.ids.empty()) bodies.push_back(held);
  if (!free.ids.empty()) bodies.insert(bodies.begin(), free);

  std::string out = fmt::format(
      "# Translated by `macromd from-lammps` from {}.\n# Atoms are numbered in body order; the "
      "data file's ids select them (import.ids).\n\n[simulation]\nname = {}\ndimension = {}\n"
      "timestep = {}\nskin = {}\ncutoff = {}\n",
      input, toml_string(fs::path(input).stem().string()), dim, toml_float(timestep_),
      toml_float(skin_), toml_float(global_cutoff_));
  for (std::size_t s = 0; s < stages_.size(); ++s)
    out += fmt::format("\n[[stage]]\nname = \"run{}\"\nsteps = {}\n", s + 1, stages_[s]);
  out += fmt::format("\n[box]\nfrom = {}\nboundary = {}\n", toml_string(bodies.front().name),
                     toml_strings(boundary));
  for (int t = 1; t <= data_->n_types; ++t) {
    const auto m = masses_.find(t);
    if (m == masses_.end())
      throw InputError(fmt::format("atom type {} has no mass (give it in Masses or with mass)", t),
                       end);
    const auto self = coeffs_.find({t, t});
    if (self == coeffs_.end())
      throw InputError(fmt::format("atom type {} has no pair_coeff {} {}", t, t, t), end);
    out += fmt::format("\n[[species]]\nname = \"type{}\"\nmass = {}\nepsilon = {}\nsigma = {}\n", t,
                       toml_float(m->second), toml_float(self->second.epsilon),
                       toml_float(self->second.sigma));
  }
  for (int i = 1; i <= data_->n_types; ++i)
    for (int j = i; j <= data_->n_types; ++j) {
      const auto p = coeffs_.find({i, j});
      if (p == coeffs_.end())
        throw InputError(fmt::format("types {} and {} have no pair_coeff (LAMMPS would mix them; "
                                     "give it explicitly)",
                                     i, j),
                         end);
      out += fmt::format(
          "\n[[pair]]\nspecies = [\"type{}\", \"type{}\"]\nepsilon = {}\nsigma = {}\ncutoff = {}\n",
          i, j, toml_float(p->second.epsilon), toml_float(p->second.sigma),
          toml_float(p->second.cutoff.value_or(global_cutoff_)));
    }
  const fs::path data = fs::relative(data_path_, fs::absolute(scenario_dir_));
  std::string species_map;
  for (int t = 1; t <= data_->n_types; ++t)
    species_map += fmt::format("{}\"{}\" = \"type{}\"", t > 1 ? ", " : "", t, t);
  for (const Body& b : bodies) {
    out +=
        fmt::format("\n[[body]]\nname = {}\nrole = {}\n", toml_string(b.name), toml_string(b.role));
    if (b.role == "tool") out += fmt::format("velocity = {}\n", toml_floats(b.velocity));
    out += fmt::format(
        "import = {{ format = \"lammps-data\", file = {}, species_map = {{ {} }}, ids = {}, "
        "masses = \"species\" }}\n",
        toml_string(data.string()), species_map, id_ranges(b.ids));
  }
  // A field on a group acts on the free bodies that make up the group (LAMMPS's fixes on moved
  // or unintegrated atoms change nothing there, and macromd's fields act on free bodies only).
  for (const auto& [f, text] : fields) {
    out += text;
    if (f->group == "all") continue;
    const std::set<std::int64_t>& members = groups_.at(f->group);
    std::set<std::int64_t> covered;
    std::string names;
    for (const Body& b : bodies) {
      if (b.role != "free") continue;
      const bool inside = std::all_of(b.ids.begin(), b.ids.end(),
                                      [&](std::int64_t id) { return members.contains(id); });
      if (!inside) continue;
      covered.insert(b.ids.begin(), b.ids.end());
      names += (names.empty() ? "" : ", ") + toml_string(b.name);
    }
    for (std::int64_t id : members)
      if (!covered.contains(id) && owner.contains(id) == false && !held.ids.contains(id))
        f->command.fail(2, fmt::format("group '{}' is only part of the free atoms: macromd's "
                                       "fields act on whole bodies",
                                       f->group));
    if (names.empty()) f->command.fail(2, fmt::format("group '{}' holds no free atoms", f->group));
    out += fmt::format("bodies = [{}]\n", names);
  }
  out += walls;
  out += fmt::format("\n[output]\nthermo = {}\nthermo_norm = {}\nthermo_com = \"kept\"\n", thermo_,
                     toml_string(norm_ ? "per-particle" : "extensive"));
  for (const auto& [every, file] : dumps_)
    out += fmt::format("\n[[output.trajectory]]\nformat = \"lammps-dump\"\nevery = {}\nfile = {}\n",
                       every, toml_string(file));
  std::int64_t total = 0;
  for (std::int64_t s : stages_) total += s;
  for (const std::string& file : final_dumps_)
    out += fmt::format("\n[[output.trajectory]]\nformat = \"lammps-dump\"\nevery = {}\nfile = {}\n",
                       std::max<std::int64_t>(total, 1), toml_string(file));
  return out;
}

}  // namespace

std::string translate_lammps_input(const std::string& input_path,
                                   const std::map<std::string, std::string>& variables,
                                   const std::string& scenario_dir) {
  Reader reader(variables);
  Translator translator(scenario_dir);
  reader.read(input_path, SourcePosition{input_path, 0, 0},
              [&](const Command& c) { translator.handle(c); });
  return translator.scenario(input_path);
}

}  // namespace macromd
