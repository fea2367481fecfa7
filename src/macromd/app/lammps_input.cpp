#include "macromd/app/lammps_input.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <vector>

#include "macromd/app/lammps_lattice.hpp"
#include "macromd/core/error.hpp"
#include "macromd/force/wall_kinds.hpp"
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
  // A LAMMPS range of types or ids (utils::bounds): N, *, *N, N* or M*N, within 1..`largest`.
  [[nodiscard]] std::pair<std::int64_t, std::int64_t> bounds(std::size_t k, std::int64_t largest,
                                                             const char* what) const {
    need(k + 1, name() + " ...");
    const std::string& w = words[k].text;
    const std::size_t star = w.find('*');
    const auto part = [&](const std::string& text, std::int64_t empty) -> std::int64_t {
      if (text.empty()) return empty;
      if (text.find_first_not_of("0123456789") != std::string::npos || text.size() > 18)
        fail(k, fmt::format("expected N, *, *N, N* or M*N, got '{}'", w));
      return std::stoll(text);
    };
    const std::int64_t lo = part(star == std::string::npos ? w : w.substr(0, star), 1);
    const std::int64_t hi = star == std::string::npos ? lo : part(w.substr(star + 1), largest);
    if (w.empty() || lo < 1 || hi > largest || lo > hi)
      fail(k, fmt::format("{} {} is outside 1..{}", what, w, largest));
    return {lo, hi};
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

// One pair_coeff: the (sub)style and its numbers (lj/cut, mie/cut: eps sigma [gR gA]; morse: D0
// alpha r0; zero: none), with the cutoff it gives or the style's global one.
struct PairCoeff {
  std::string style;
  std::vector<double> values;
  double cutoff = 0.0;
};

// The pair styles translated, with the number of coefficients before the optional cutoff.
const std::map<std::string, std::size_t> kPairStyles = {
    {"lj/cut", 2}, {"mie/cut", 4}, {"morse", 3}, {"zero", 0}};

struct Fix {
  Command command;
  std::string group;
};

// Everything the script set up, gathered command by command, then written as a scenario.
class Translator {
 public:
  Translator(std::string scenario_dir, bool statistical)
      : scenario_dir_(std::move(scenario_dir)), statistical_(statistical) {}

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
      c.need(2, "atom_style atomic|bond|molecular|full");
      atom_style_ = c.words[1].text;
      if (atom_style_ != "atomic" && atom_style_ != "bond" && atom_style_ != "molecular" &&
          atom_style_ != "full")
        c.fail(1, fmt::format("atom_style {} is not translated", atom_style_),
               "atomic, bond, molecular or full");
    } else if (n == "lattice") {
      c.need(3, "lattice STYLE DENSITY");
      if (c.words.size() > 3)
        c.fail(3, "lattice keywords (origin, orient, ...) are not translated");
      const auto lattice = make_lammps_lattice(c.words[1].text, c.number(2), dimension_);
      if (!lattice)
        c.fail(1, fmt::format("lattice {} is not translated", c.words[1].text),
               "sc, bcc, fcc (3D) or sq, sq2, hex (2D)");
      if (c.number(2) <= 0.0) c.fail(2, "the lattice density must be positive");
      lattice_ = *lattice;
    } else if (n == "region") {
      region(c);
    } else if (n == "create_box") {
      create_box(c);
    } else if (n == "create_atoms") {
      create_atoms(c);
    } else if (n == "set") {
      set(c);
    } else if (n == "bond_style") {
      c.need(2, "bond_style harmonic");
      if (c.words[1].text != "harmonic" || c.words.size() > 2)
        c.fail(1, fmt::format("bond_style {} is not translated", c.words[1].text),
               "macromd's bonds are harmonic: bond_style harmonic");
      bond_style_ = true;
    } else if (n == "bond_coeff") {
      c.need(4, "bond_coeff TYPE K R0");
      const std::int64_t t = c.integer(1);
      if (data_ && (t < 1 || t > data_->n_bond_types))
        c.fail(1, fmt::format("bond type {} is outside 1..{}", t, data_ ? data_->n_bond_types : 0));
      if (c.number(2) <= 0.0) c.fail(2, "K must be positive");
      bond_coeffs_[static_cast<int>(t)] = {c.number(2), c.number(3), c.line};
    } else if (n == "special_bonds") {
      // macromd leaves bonded partners out of the pair loop and nothing else: lj 0 1 1.
      const bool ok = c.words.size() == 5 && c.words[1].text == "lj" && c.number(2) == 0.0 &&
                      c.number(3) == 1.0 && c.number(4) == 1.0;
      if (!ok)
        c.fail(1, "only 'special_bonds lj 0 1 1' is translated",
               "macromd excludes the pair interaction of bonded partners (1-2) and of no others");
      special_bonds_ = true;
    } else if (n == "read_data") {
      read_data(c);
    } else if (n == "mass") {
      need_data(c);
      c.need(3, "mass TYPE MASS");
      const auto [lo, hi] = c.bounds(1, data_->n_types, "type");
      for (auto u = lo; u <= hi; ++u) masses_[static_cast<int>(u)] = c.number(2);
    } else if (n == "group") {
      group(c);
    } else if (n == "pair_style") {
      pair_style(c);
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
      fix_modify(c);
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
      dump_ids_.insert(c.words[1].text);
    } else if (n == "dump_modify") {
      // Only how LAMMPS writes the lines (sort order, number format): macromd's dumps are sorted
      // by id and written with every digit. Keywords that change what is dumped are refused.
      c.need(4, "dump_modify ID sort id | format ...");
      if (!dump_ids_.contains(c.words[1].text))
        c.fail(1, fmt::format("no dump '{}' before this dump_modify", c.words[1].text));
      for (std::size_t k = 2; k < c.words.size(); ++k) {
        const std::string& key = c.words[k].text;
        if (key == "format") break;  // the rest of the line is the format
        if (key != "sort")
          c.fail(k, fmt::format("dump_modify {} is not translated", key),
                 "only 'sort' and 'format' (how lines are written) are");
        c.need(k + 2, "dump_modify ID sort id");
        ++k;
      }
    } else if (n == "write_dump") {
      c.need(4, "write_dump all atom|custom FILE ...");
      final_dumps_.push_back(fs::path(c.words[3].text).filename().string());
    } else {
      c.fail(0, fmt::format("LAMMPS command '{}' is not translated by macromd from-lammps", n),
             "see docs/from-lammps.md for the commands it knows");
    }
  }

  [[nodiscard]] LammpsTranslation scenario(const std::string& input) const;

 private:
  void need_data(const Command& c) const {
    if (!data_) c.fail(0, fmt::format("'{}' before read_data or create_box", c.name()));
  }

  // region ID block XLO XHI YLO YHI ZLO ZHI [units lattice|box]: bounds in lattice spacings by
  // default (LAMMPS), INF and EDGE allowed.
  void region(const Command& c) {
    c.need(3, "region ID block XLO XHI YLO YHI ZLO ZHI [units box|lattice]");
    if (c.words[2].text != "block")
      c.fail(2, fmt::format("region style {} is not translated", c.words[2].text), "block");
    c.need(9, "region ID block XLO XHI YLO YHI ZLO ZHI [units box|lattice]");
    bool lattice_units = true;
    for (std::size_t k = 9; k < c.words.size(); k += 2) {
      if (c.words[k].text != "units" || k + 1 >= c.words.size())
        c.fail(k, fmt::format("region keyword '{}' is not translated", c.words[k].text),
               "units box|lattice");
      lattice_units = c.words[k + 1].text == "lattice";
      if (!lattice_units && c.words[k + 1].text != "box")
        c.fail(k + 1, "units box or units lattice");
    }
    if (lattice_units && lattice_.style.empty())
      c.fail(2, "a region in lattice units (LAMMPS's default) needs a lattice command first",
             "add 'units box', or a lattice command before the region");
    LammpsBlock block;
    for (int d = 0; d < 3; ++d)
      for (int side = 0; side < 2; ++side) {
        const std::size_t k = 3 + 2 * static_cast<std::size_t>(d) + static_cast<std::size_t>(side);
        const std::string& w = c.words[k].text;
        double& bound = side == 0 ? block.lo[d] : block.hi[d];
        if (w == "INF" || w == "-INF") {  // LAMMPS: unbounded on that side, whichever sign
          bound = side == 0 ? -1e300 : 1e300;
        } else if (w == "EDGE") {
          if (!data_) c.fail(k, "EDGE needs a box (create_box or read_data) first");
          bound = side == 0 ? data_->lo[d] : data_->hi[d];
        } else {
          bound =
              c.number(k) * (lattice_units ? lattice_.spacing[static_cast<std::size_t>(d)] : 1.0);
        }
      }
    regions_[c.words[1].text] = block;
  }

  const LammpsBlock& region_named(const Command& c, std::size_t k) const {
    const auto it = regions_.find(c.words[k].text);
    if (it == regions_.end()) c.fail(k, fmt::format("no region '{}'", c.words[k].text));
    return it->second;
  }

  void create_box(const Command& c) {
    c.need(3, "create_box N REGION [bond/types M extra/bond/per/atom K ...]");
    if (data_) c.fail(0, "create_box after the box exists");
    const LammpsBlock& block = region_named(c, 2);
    LammpsData data;
    data.title = "atoms made by macromd from-lammps from " + c.file;
    data.n_types = static_cast<int>(c.integer(1));
    if (data.n_types < 1) c.fail(1, "create_box needs at least one atom type");
    for (int d = 0; d < 3; ++d) {
      if (std::abs(block.lo[d]) >= 1e299 || std::abs(block.hi[d]) >= 1e299)
        c.fail(2, "the box region must be finite");
      data.lo[d] = block.lo[d];
      data.hi[d] = block.hi[d];
    }
    for (std::size_t k = 3; k < c.words.size(); k += 2) {
      const std::string& key = c.words[k].text;
      if (key == "bond/types") {
        data.n_bond_types = static_cast<int>(c.integer(k + 1));
      } else if (key.rfind("extra/", 0) != 0) {
        c.fail(k, fmt::format("create_box keyword '{}' is not translated", key),
               "bond/types and extra/.../per/atom");
      }
    }
    data.masses.assign(static_cast<std::size_t>(data.n_types), 0.0);
    data.mass_lines.assign(static_cast<std::size_t>(data.n_types), 0);
    data.atom_style = atom_style_ == "bond" ? "molecular" : atom_style_;
    data_ = std::move(data);
    data_at_ = c.at(0);
    created_ = true;
    groups_["all"] = {};
  }

  void create_atoms(const Command& c) {
    need_data(c);
    c.need(3, "create_atoms TYPE box|region ID");
    if (lattice_.style.empty()) c.fail(0, "create_atoms needs a lattice command first");
    const int type = static_cast<int>(c.integer(1));
    if (type < 1 || type > data_->n_types)
      c.fail(1, fmt::format("type {} is outside 1..{}", type, data_->n_types));
    const LammpsBlock* region = nullptr;
    std::size_t next = 3;
    if (c.words[2].text == "region") {
      c.need(4, "create_atoms TYPE region ID");
      region = &region_named(c, 3);
      next = 4;
    } else if (c.words[2].text != "box") {
      c.fail(2, fmt::format("create_atoms style {} is not translated", c.words[2].text),
             "box or region ID");
    }
    if (c.words.size() > next) c.fail(next, "create_atoms keywords are not translated");
    std::int64_t id = 0;
    for (const LammpsAtom& a : data_->atoms) id = std::max(id, a.id);
    for (const auto& x : lammps_lattice_points(lattice_, data_->lo, data_->hi, periodic_, region)) {
      LammpsAtom atom{};
      atom.id = ++id;
      atom.type = type;
      atom.x = x;
      data_->atoms.push_back(atom);
      groups_["all"].insert(atom.id);
    }
    if (!data_->velocities.empty()) data_->velocities.resize(data_->atoms.size());
    modified_ = true;
  }

  // set group|atom|type|region WHO type N: the atoms' type (what LAMMPS's set does at that line).
  void set(const Command& c) {
    need_data(c);
    c.need(5, "set group|atom|type|region ID type N");
    const std::string& style = c.words[1].text;
    if (c.words[3].text != "type" || c.words.size() != 5)
      c.fail(3, fmt::format("set {} is not translated", c.words[3].text),
             c.words[3].text == "type/fraction" || c.words[3].text == "type/ratio"
                 ? "it draws atoms with LAMMPS's random generator; give the types in a data file"
                 : "only 'set ... type N'");
    const int type = static_cast<int>(c.integer(4));
    if (type < 1 || type > data_->n_types)
      c.fail(4, fmt::format("type {} is outside 1..{}", type, data_->n_types));
    std::set<std::int64_t> who;
    if (style == "group") {
      who = group_named(c, 2);
    } else if (style == "region") {
      const LammpsBlock& block = region_named(c, 2);
      for (const LammpsAtom& a : data_->atoms)
        if (block.contains(a.x)) who.insert(a.id);
    } else if (style == "atom" || style == "type") {
      // LAMMPS's set takes ranges with '*' (1*30), not group's ':'.
      std::int64_t largest = data_->n_types;
      if (style == "atom") {
        largest = 0;
        for (const LammpsAtom& a : data_->atoms) largest = std::max(largest, a.id);
      }
      const auto [lo, hi] = c.bounds(2, largest, style == "type" ? "type" : "atom id");
      for (const LammpsAtom& a : data_->atoms) {
        const std::int64_t key = style == "type" ? a.type : a.id;
        if (key >= lo && key <= hi) who.insert(a.id);
      }
    } else {
      c.fail(1, fmt::format("set {} is not translated", style), "group, atom, type or region");
    }
    for (LammpsAtom& a : data_->atoms)
      if (who.contains(a.id)) a.type = type;
    modified_ = true;
  }

  // pair_style STYLE CUTOFF, or hybrid STYLE CUTOFF STYLE CUTOFF ...
  void pair_style(const Command& c) {
    c.need(2, "pair_style STYLE CUTOFF");
    substyle_cutoffs_.clear();
    pair_style_at_ = c.at(0);
    hybrid_ = c.words[1].text == "hybrid";
    if (c.words[1].text == "hybrid/overlay")
      c.fail(1, "pair_style hybrid/overlay is not translated: macromd has one potential per pair",
             "pair_style hybrid");
    for (std::size_t k = hybrid_ ? 2 : 1; k < c.words.size(); k += 2) {
      const std::string& style = c.words[k].text;
      if (!kPairStyles.contains(style))
        c.fail(k, fmt::format("pair_style {} is not translated", style),
               "lj/cut, mie/cut, morse, zero, or hybrid of them");
      c.need(k + 2, "pair_style STYLE CUTOFF");
      substyle_cutoffs_[style] = c.number(k + 1);
      global_cutoff_ = std::max(global_cutoff_, c.number(k + 1));
      if (!hybrid_ && c.words.size() > 3) c.fail(3, "pair_style keywords are not translated");
    }
    if (substyle_cutoffs_.empty()) c.fail(1, "pair_style hybrid needs its substyles");
  }

  void read_data(const Command& c) {
    c.need(2, "read_data FILE");
    if (c.words.size() > 2) c.fail(2, "read_data keywords are not translated");
    fs::path path = c.words[1].text;
    if (path.is_relative()) path = fs::path(c.file).parent_path() / path;
    data_path_ = fs::absolute(path).lexically_normal();
    data_ = read_lammps_data(data_path_.string());
    data_at_ = c.at(0);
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
    } else if (style == "region") {
      const LammpsBlock& block = region_named(c, 3);
      for (const LammpsAtom& a : data_->atoms)
        if (block.contains(a.x)) members.insert(a.id);
    } else if (style == "subtract") {
      members = group_named(c, 3);
      for (std::size_t k = 4; k < c.words.size(); ++k)
        for (std::int64_t id : group_named(c, k)) members.erase(id);
    } else {
      c.fail(2, fmt::format("group style '{}' is not translated", style),
             "type, id (I or I:J), region or subtract");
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
    if (substyle_cutoffs_.empty()) c.fail(0, "pair_coeff before pair_style");
    c.need(3, "pair_coeff I J ...");
    const auto types = [&](std::size_t k) {
      const auto [lo, hi] = c.bounds(k, data_->n_types, "type");
      return std::pair<int, int>{static_cast<int>(lo), static_cast<int>(hi)};
    };
    const auto [i0, i1] = types(1);
    const auto [j0, j1] = types(2);
    std::size_t k = 3;
    PairCoeff p;
    if (hybrid_) {
      c.need(4, "pair_coeff I J SUBSTYLE ...");
      p.style = c.words[k].text;
      if (!substyle_cutoffs_.contains(p.style))
        c.fail(k, fmt::format("'{}' is not a substyle of the pair_style hybrid", p.style));
      ++k;
    } else {
      p.style = substyle_cutoffs_.begin()->first;
    }
    const std::size_t n = kPairStyles.at(p.style);
    c.need(k + n, fmt::format("pair_coeff I J {}{} coefficients", hybrid_ ? "SUBSTYLE " : "", n));
    for (std::size_t i = 0; i < n; ++i) p.values.push_back(c.number(k + i));
    p.cutoff = substyle_cutoffs_.at(p.style);
    if (c.words.size() > k + n) {
      if (p.style == "zero") c.fail(k + n, "pair_coeff of zero takes no coefficients");
      p.cutoff = c.number(k + n);
    }
    if (c.words.size() > k + n + 1) c.fail(k + n + 1, "too many pair_coeff arguments");
    // As LAMMPS's Pair::coeff: the pairs i <= j of the two ranges (pair_coeff * 2 sets 1-2 and
    // 2-2, not 2-3); a single I > J is the pair J I (newer LAMMPS reorders it; 2021's refuses).
    if (i0 == i1 && j0 == j1) {
      coeffs_[{std::min(i0, j0), std::max(i0, j0)}] = p;
      return;
    }
    for (int i = i0; i <= i1; ++i)
      for (int j = std::max(j0, i); j <= j1; ++j) coeffs_[{i, j}] = p;
  }

  void fix(const Command& c) {
    c.need(4, "fix ID GROUP STYLE ...");
    need_data(c);
    (void)group_named(c, 2);
    const std::string& style = c.words[3].text;
    static const std::set<std::string> known = {"nve",     "setforce",     "move",      "gravity",
                                                "viscous", "wall/reflect", "enforce2d", "langevin"};
    if (!known.contains(style) && wall_kind_of_lammps_fix(style) == nullptr)
      c.fail(3, fmt::format("fix {} is not translated by macromd from-lammps", style));
    fixes_.push_back({c, c.words[2].text});
  }

  // fix_modify ID energy yes|no virial yes|no: macromd always counts the energy of its walls and
  // gravity in potential_energy and the walls' virial in pressure; the choices are kept so that a
  // fix whose energy or virial LAMMPS leaves out (its default) is warned about.
  void fix_modify(const Command& c) {
    c.need(4, "fix_modify ID energy yes|no virial yes|no");
    const auto fix = std::find_if(fixes_.begin(), fixes_.end(), [&](const Fix& f) {
      return f.command.words[1].text == c.words[1].text;
    });
    if (fix == fixes_.end())
      c.fail(1, fmt::format("no fix '{}' before this fix_modify", c.words[1].text));
    for (std::size_t k = 2; k < c.words.size(); k += 2) {
      const std::string& key = c.words[k].text;
      if (key != "energy" && key != "virial")
        c.fail(k, fmt::format("fix_modify {} is not translated", key), "energy and virial are");
      c.need(k + 2, "fix_modify ID energy yes|no virial yes|no");
      const std::string& value = c.words[k + 1].text;
      if (value != "yes" && value != "no") c.fail(k + 1, "expected yes or no");
      fix_counts_[{c.words[1].text, key}] = value == "yes";
    }
  }

  void velocity(const Command& c) {
    c.need(3, "velocity GROUP set VX VY VZ");
    if (c.words[2].text == "create") {
      if (!statistical_)
        c.fail(2, "velocity create is not translated: LAMMPS's random generator is its own",
               "write the velocities to the data file (write_data) and read them with read_data, "
               "or accept a statistically equivalent start with --statistical");
      // --statistical: the free body's Maxwell-Boltzmann temperature (zero net momentum).
      c.need(5, "velocity GROUP create TEMP SEED");
      need_data(c);
      if (c.number(3) < 0.0) c.fail(3, "the temperature must not be negative");
      velocity_create_ = {c, c.words[1].text};
      create_temperature_ = c.number(3);
      (void)group_named(c, 1);
      return;
    }
    if (c.words[2].text != "set") c.fail(2, "only 'velocity GROUP set VX VY VZ' is translated");
    need_data(c);
    c.need(6, "velocity GROUP set VX VY VZ [sum no] [units box|lattice]");
    const std::array<double, 3> scale = units_scale(c, 6);
    bool sum = false;
    for (std::size_t k = 6; k + 1 < c.words.size(); k += 2) {
      if (c.words[k].text == "sum")
        sum = c.words[k + 1].text == "yes";
      else if (c.words[k].text != "units")
        c.fail(k, fmt::format("velocity keyword '{}' is not translated", c.words[k].text));
    }
    // Applied to the atoms now, as LAMMPS does; a tool's velocity is its fix move's.
    const std::set<std::int64_t>& members = group_named(c, 1);
    if (data_->velocities.empty()) data_->velocities.assign(data_->atoms.size(), {0.0, 0.0, 0.0});
    for (std::size_t i = 0; i < data_->atoms.size(); ++i) {
      if (!members.contains(data_->atoms[i].id)) continue;
      for (int d = 0; d < 3; ++d) {
        const std::size_t k = 3 + static_cast<std::size_t>(d);
        if (c.words[k].text == "NULL") continue;
        const double v = c.number(k) * scale[static_cast<std::size_t>(d)];
        data_->velocities[i][d] = sum ? data_->velocities[i][d] + v : v;
      }
    }
    modified_ = true;
    velocity_sets_.push_back({c, c.words[1].text});
  }

  // The factors of `units lattice` (LAMMPS's default, the lattice spacings) or `units box` (1)
  // named from word `from` on.
  [[nodiscard]] std::array<double, 3> units_scale(const Command& c, std::size_t from) const {
    bool lattice = true;
    std::size_t at = 0;
    for (std::size_t k = from; k + 1 < c.words.size(); ++k)
      if (c.words[k].text == "units") {
        lattice = c.words[k + 1].text == "lattice";
        at = k + 1;
        if (!lattice && c.words[k + 1].text != "box") c.fail(k + 1, "units box or units lattice");
      }
    if (!lattice) return {1.0, 1.0, 1.0};
    if (lattice_.style.empty())
      c.fail(
          at ? at : 0,
          fmt::format("{} in units lattice (LAMMPS's default) needs a lattice command", c.name()),
          "add 'units box', or a lattice command before it");
    return lattice_.spacing;
  }

  std::string scenario_dir_;
  bool statistical_ = false;  // --statistical: velocity create becomes a temperature
  std::optional<Fix> velocity_create_;
  double create_temperature_ = 0.0;
  std::string atom_style_ = "atomic";
  LammpsLattice lattice_;  // style empty: no lattice command yet
  std::map<std::string, LammpsBlock> regions_;
  bool created_ = false, modified_ = false;  // atoms made or changed by the script
  bool bond_style_ = false, special_bonds_ = false;
  std::map<int, LammpsBondCoeff> bond_coeffs_;
  std::map<std::string, double> substyle_cutoffs_;  // pair substyle -> global cutoff
  bool hybrid_ = false;
  int dimension_ = 3;
  std::array<bool, 3> periodic_{true, true, true};
  fs::path data_path_;
  std::optional<LammpsData> data_;
  // Where the atom types were declared (read_data or create_box) and the pair style set: the
  // positions of errors found only once the whole input is read (a type without a mass, a pair
  // without pair_coeff).
  SourcePosition data_at_, pair_style_at_;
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
  std::set<std::string> dump_ids_;
  std::map<std::pair<std::string, std::string>, bool> fix_counts_;  // (fix ID, energy|virial)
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

LammpsTranslation Translator::scenario(const std::string& input) const {
  const SourcePosition end{input, 0, 0};
  if (!data_)
    throw InputError("the input has no read_data or create_box: nothing to translate", end);
  if (stages_.empty()) throw InputError("the input has no run command", end);
  if (substyle_cutoffs_.empty()) throw InputError("the input has no pair_style", end);
  const bool all_zero = std::all_of(coeffs_.begin(), coeffs_.end(),
                                    [](const auto& kv) { return kv.second.style == "zero"; });
  if (!shift_ && !all_zero)
    throw InputError("the input has no 'pair_modify shift yes'", pair_style_at_,
                     "macromd's pair potentials are shifted to zero at the cutoff; add it to the "
                     "input, or the energies will differ by the shift");
  if (!data_->bonds.empty()) {
    if (!bond_style_)
      throw InputError("the atoms have bonds but the input has no 'bond_style harmonic'", data_at_);
    if (!special_bonds_)
      throw InputError(
          "the atoms have bonds but the input has no 'special_bonds lj 0 1 1'", data_at_,
          "LAMMPS's default (lj 0 0 0) also leaves out 1-3 and 1-4 pairs, which macromd does "
          "not: write special_bonds lj 0 1 1");
  }
  const int dim = dimension_;
  std::vector<std::string> boundary(static_cast<std::size_t>(dim), "periodic");
  for (int d = 0; d < dim; ++d)
    if (!periodic_[d]) boundary[static_cast<std::size_t>(d)] = "open";

  // Bodies by what moves the atoms; every atom in exactly one.
  std::map<std::int64_t, std::string> owner;
  std::vector<Body> bodies;
  std::set<std::int64_t> integrated;
  std::string walls, langevin;
  const Fix* langevin_fix = nullptr;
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
      c.need(8, "fix ID GROUP move linear VX VY VZ [units box|lattice]");
      if (c.words[4].text != "linear") c.fail(4, "only fix move linear is translated");
      for (std::size_t k = 8; k < c.words.size(); k += 2)
        if (c.words[k].text != "units")
          c.fail(k, fmt::format("fix move keyword '{}' is not translated", c.words[k].text));
      const std::array<double, 3> scale = units_scale(c, 8);
      std::vector<double> v;
      for (int d = 0; d < dim; ++d) {
        if (c.words[5 + d].text == "NULL")
          c.fail(5 + d, "NULL velocity components are not translated");
        v.push_back(c.number(5 + static_cast<std::size_t>(d)) * scale[static_cast<std::size_t>(d)]);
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
    } else if (const WallKindSpec* kind = wall_kind_of_lammps_fix(style)) {
      c.need(9, fmt::format("fix ID all {} FACE EDGE|COORD EPSILON SIGMA CUTOFF", style));
      const std::string& face = c.words[4].text;
      const int a = axis_of(c, 4, face[1] == 'l' ? 'l' : 'h');
      if (a >= dim || periodic_[a]) c.fail(4, "a wall needs boundary f on its axis");
      const bool lo = face[1] == 'l';
      const double position =
          c.words[5].text == "EDGE" ? (lo ? data_->lo[a] : data_->hi[a]) : c.number(5);
      if (c.words.size() > 9) c.fail(9, fmt::format("fix {} keywords are not translated", style));
      walls += fmt::format(
          "\n[[wall]]\nname = {}\naxis = {}\nposition = {}\nside = {}\nkind = {}\n"
          "epsilon = {}\n",
          toml_string(c.words[1].text + "_" + face), toml_string(kAxes[a]), toml_float(position),
          toml_string(lo ? "lo" : "hi"), toml_string(kind->name), toml_float(c.number(6)));
      // LAMMPS reads SIGMA of every wall style; the kinds whose law ignores it drop it.
      if (kind->has_sigma) walls += fmt::format("sigma = {}\n", toml_float(c.number(7)));
      walls += fmt::format("cutoff = {}\n", toml_float(c.number(8)));
    }
    if (style == "langevin") {
      c.need(8, "fix ID GROUP langevin TSTART TSTOP DAMP SEED");
      if (c.number(4) != c.number(5))
        c.fail(5, "fix langevin with TSTART != TSTOP is not translated");
      if (c.words.size() > 8) c.fail(8, "fix langevin keywords are not translated");
      langevin =
          fmt::format("thermostat = {{ type = \"langevin\", temperature = {}, damping = {} }}\n",
                      toml_float(c.number(4)), toml_float(c.number(6)));
      langevin_fix = &f;
    }
    // enforce2d: a 2D scenario has no z.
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

  // A thermostat acts on every free body: the langevin group must hold every free atom.
  if (langevin_fix && langevin_fix->group != "all") {
    const std::set<std::int64_t>& members = groups_.at(langevin_fix->group);
    for (std::int64_t id : free.ids)
      if (!members.contains(id))
        langevin_fix->command.fail(2, fmt::format("fix langevin on group '{}', which leaves out "
                                                  "free atom {}: macromd's thermostat acts on "
                                                  "every free body",
                                                  langevin_fix->group, id));
  }
  std::string out = fmt::format(
      "# Translated by `macromd from-lammps` from {}.\n# Particles keep the atom ids of the data "
      "file (import.keep_ids), which select them (import.ids).\n",
      input);
  if (langevin_fix)
    out += fmt::format(
        "# {}:{}: fix langevin is a stage thermostat here: statistically equivalent only "
        "(LAMMPS's random numbers are its own).\n",
        langevin_fix->command.file, langevin_fix->command.line);
  out += fmt::format(
      "\n[simulation]\nname = {}\ndimension = {}\ntimestep = {}\nskin = {}\ncutoff = {}\n",
      toml_string(fs::path(input).stem().string()), dim, toml_float(timestep_), toml_float(skin_),
      toml_float(global_cutoff_));
  for (std::size_t s = 0; s < stages_.size(); ++s)
    out +=
        fmt::format("\n[[stage]]\nname = \"run{}\"\nsteps = {}\n{}", s + 1, stages_[s], langevin);
  out += fmt::format("\n[box]\nfrom = {}\nboundary = {}\n", toml_string(bodies.front().name),
                     toml_strings(boundary));
  for (int t = 1; t <= data_->n_types; ++t) {
    const auto m = masses_.find(t);
    if (m == masses_.end())
      throw InputError(fmt::format("atom type {} has no mass (give it in Masses or with mass)", t),
                       data_at_);
    const auto self = coeffs_.find({t, t});
    if (self == coeffs_.end())
      throw InputError(fmt::format("atom type {} has no pair_coeff {} {}", t, t, t),
                       pair_style_at_);
    // A species' epsilon and sigma are its own LJ or Mie pair's; 1 for other potentials.
    const bool lj_like = self->second.style == "lj/cut" || self->second.style == "mie/cut";
    out += fmt::format("\n[[species]]\nname = \"type{}\"\nmass = {}\nepsilon = {}\nsigma = {}\n", t,
                       toml_float(m->second), toml_float(lj_like ? self->second.values[0] : 1.0),
                       toml_float(lj_like ? self->second.values[1] : 1.0));
  }
  for (int i = 1; i <= data_->n_types; ++i)
    for (int j = i; j <= data_->n_types; ++j) {
      const auto p = coeffs_.find({i, j});
      if (p == coeffs_.end())
        throw InputError(fmt::format("types {} and {} have no pair_coeff (LAMMPS would mix them; "
                                     "give it explicitly)",
                                     i, j),
                         pair_style_at_);
      const PairCoeff& c = p->second;
      out += fmt::format("\n[[pair]]\nspecies = [\"type{}\", \"type{}\"]\n", i, j);
      if (c.style == "lj/cut") {
        out += fmt::format("epsilon = {}\nsigma = {}\ncutoff = {}\n", toml_float(c.values[0]),
                           toml_float(c.values[1]), toml_float(c.cutoff));
      } else if (c.style == "mie/cut") {
        out += fmt::format(
            "potential = \"mie\"\nepsilon = {}\nsigma = {}\nn = {}\nm = {}\ncutoff = {}\n",
            toml_float(c.values[0]), toml_float(c.values[1]), toml_float(c.values[2]),
            toml_float(c.values[3]), toml_float(c.cutoff));
      } else if (c.style == "morse") {
        out += fmt::format("potential = \"morse\"\nd0 = {}\nalpha = {}\nr0 = {}\ncutoff = {}\n",
                           toml_float(c.values[0]), toml_float(c.values[1]),
                           toml_float(c.values[2]), toml_float(c.cutoff));
      } else {
        out += "potential = \"none\"\n";
      }
    }
  // Atoms the script made or changed (create_atoms, set, velocity set) go to a data file of
  // their own, written next to the scenario; otherwise the bodies import the script's file.
  LammpsTranslation result;
  fs::path data_file = data_path_;
  if (created_ || modified_) {
    result.data = *data_;
    for (int t = 1; t <= data_->n_types; ++t)
      if (masses_.contains(t)) result.data->masses[static_cast<std::size_t>(t - 1)] = masses_.at(t);
    result.data_name = fs::path(input).stem().string() + ".from-lammps.data";
    data_file = fs::absolute(scenario_dir_) / result.data_name;
  }
  const fs::path data = fs::relative(data_file, fs::absolute(scenario_dir_));
  std::string species_map;
  for (int t = 1; t <= data_->n_types; ++t)
    species_map += fmt::format("{}\"{}\" = \"type{}\"", t > 1 ? ", " : "", t, t);
  // Bond types: bond_coeff of the script, else the file's Bond Coeffs (k = 2 K).
  std::string bond_types;
  if (!data_->bonds.empty()) {
    for (int t = 1; t <= data_->n_bond_types; ++t) {
      std::optional<std::pair<double, double>> kr;
      if (const auto it = bond_coeffs_.find(t); it != bond_coeffs_.end())
        kr = {it->second.k_lammps, it->second.r0};
      else if (!data_->bond_coeffs.empty() &&
               data_->bond_coeffs[static_cast<std::size_t>(t - 1)].line != 0)
        kr = {data_->bond_coeffs[static_cast<std::size_t>(t - 1)].k_lammps,
              data_->bond_coeffs[static_cast<std::size_t>(t - 1)].r0};
      if (!kr)
        throw InputError(fmt::format("bond type {} has no bond_coeff (nor Bond Coeffs in the data "
                                     "file)",
                                     t),
                         data_at_);
      bond_types +=
          fmt::format("{}\"{}\" = {{ stiffness = {}, rest_length = {} }}", t > 1 ? ", " : "", t,
                      toml_float(2.0 * kr->first), toml_float(kr->second));
    }
    bond_types = fmt::format(", bond_types = {{ {} }}", bond_types);
  }
  for (const Body& b : bodies) {
    out +=
        fmt::format("\n[[body]]\nname = {}\nrole = {}\n", toml_string(b.name), toml_string(b.role));
    if (b.role == "tool") out += fmt::format("velocity = {}\n", toml_floats(b.velocity));
    const bool created = velocity_create_ && b.role == "free";
    if (created) out += fmt::format("temperature = {}\n", toml_float(create_temperature_));
    out += fmt::format(
        "import = {{ format = \"lammps-data\", file = {}, species_map = {{ {} }}, ids = {}, "
        "masses = \"species\", keep_ids = true{}{} }}\n",
        toml_string(data.string()), species_map, id_ranges(b.ids), bond_types,
        created ? ", velocities = false" : "");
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
  // LAMMPS's setup at each run computes fix viscous from the whole-step velocity, its steps from
  // the half-step one (force/drag.hpp does the latter throughout): runs after the first differ.
  const bool drag = std::any_of(fixes_.begin(), fixes_.end(),
                                [](const Fix& f) { return f.command.words[3].text == "viscous"; });
  if (drag && stages_.size() > 1)
    result.warnings.push_back(fmt::format(
        "{}: warning: fix viscous with {} run commands: LAMMPS's setup of each run computes the "
        "drag from the whole-step velocity, so from the second run on it differs from macromd "
        "(and from one LAMMPS run of the same length) by O(gamma dt)",
        input, stages_.size()));
  // LAMMPS leaves a fix's energy out of pe (and a wall's virial out of the pressure) unless
  // fix_modify says yes; macromd always counts them.
  for (const Fix& f : fixes_) {
    const std::string& style = f.command.words[3].text;
    const std::string& id = f.command.words[1].text;
    std::vector<std::string> left_out;
    const auto counted = [&](const char* what) {
      const auto it = fix_counts_.find({id, what});
      return it != fix_counts_.end() && it->second;
    };
    const bool wall = wall_kind_of_lammps_fix(style) != nullptr;
    if ((wall || style == "gravity") && !counted("energy"))
      left_out.push_back("its energy from pe");
    if (wall && !counted("virial")) left_out.push_back("its virial from press");
    if (!left_out.empty())
      result.warnings.push_back(fmt::format(
          "{}:{}: warning: fix {} ({}): without 'fix_modify {} energy yes{}' LAMMPS leaves {}, "
          "which macromd's potential_energy and pressure include",
          f.command.file, f.command.line, id, style, id, wall ? " virial yes" : "",
          fmt::join(left_out, " and ")));
  }
  // fix move gives a tool its velocity at the first step; step 0's thermo counts the atoms'
  // own velocity, which macromd's tool already has.
  for (const Body& b : bodies) {
    if (b.role != "tool") continue;
    const bool set = std::any_of(velocity_sets_.begin(), velocity_sets_.end(),
                                 [&](const Fix& v) { return v.group == b.name; });
    if (!set)
      result.warnings.push_back(fmt::format(
          "{}: warning: tool '{}' has no 'velocity {} set' of its fix move velocity: LAMMPS's "
          "step-0 thermo counts it at rest, macromd's at its velocity",
          input, b.name, b.name));
  }
  if (velocity_create_) {
    // The group must be the free atoms: macromd gives a body a temperature, not a group.
    const std::set<std::int64_t>& members = groups_.at(velocity_create_->group);
    if (members != free.ids)
      velocity_create_->command.fail(1, fmt::format("velocity create on group '{}', which is not "
                                                    "exactly the free atoms (the nve atoms no "
                                                    "other fix moves)",
                                                    velocity_create_->group));
    result.warnings.push_back(fmt::format(
        "{}:{}: warning: velocity create becomes the free body's temperature (Maxwell-Boltzmann, "
        "zero net momentum): statistically equivalent only, LAMMPS's random numbers are its own",
        velocity_create_->command.file, velocity_create_->command.line));
  }
  if (langevin_fix)
    result.warnings.push_back(fmt::format(
        "{}:{}: warning: fix langevin becomes a stage thermostat: statistically equivalent only, "
        "LAMMPS's random numbers are its own",
        langevin_fix->command.file, langevin_fix->command.line));
  result.scenario = std::move(out);
  return result;
}

}  // namespace

LammpsTranslation translate_lammps_input(const std::string& input_path,
                                         const std::map<std::string, std::string>& variables,
                                         const std::string& scenario_dir, bool statistical) {
  Reader reader(variables);
  Translator translator(scenario_dir, statistical);
  reader.read(input_path, SourcePosition{input_path, 0, 0},
              [&](const Command& c) { translator.handle(c); });
  return translator.scenario(input_path);
}

}  // namespace macromd
