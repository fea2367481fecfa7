// Validation of a scenario document (docs/scenario.md is the reference for every key checked
// here). Sections are read in dependency order: simulation (the dimension sizes every vector),
// box, species, pairs and stages, bodies (they name species), external fields (they name
// species and bodies), output.
#include "macromd/scenario/parse.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <utility>

#include "macromd/force/wall_kinds.hpp"
#include "macromd/scenario/overrides.hpp"
#include "macromd/scenario/pair_section.hpp"
#include "macromd/scenario/schema.hpp"
#include "macromd/scenario/step_limit.hpp"
#include "macromd/scenario/suggest.hpp"
#include "macromd/scenario/sweep_section.hpp"
#include "macromd/scenario/toml_parse.hpp"
#include "macromd/scenario/toml_reader.hpp"
#include "macromd/scenario/toml_text.hpp"

namespace macromd {

namespace {

using Names = std::vector<std::string>;

// Keys and names come from the schema (scenario/schema.cpp), where each is declared once.
const Names kSections = schema_top_sections();
const Names kSimulationKeys = schema_keys("simulation");
const Names kStageKeys = schema_keys("stage");
const Names kThermostatKeys = schema_keys("stage.thermostat");
const Names kThermostatTypes = schema_choices("stage.thermostat", "type");
const Names kBoxKeys = schema_keys("box");
const Names kBoundaries = schema_choices("box", "boundary");
const Names kSpeciesKeys = schema_keys("species");
const Names kBodyKeys = schema_keys("body");
const Names kBondKeys = schema_keys("body.bonds");
const Names kGravityKeys = schema_keys("gravity");
const Names kDragKeys = schema_keys("drag");
const Names kWallKeys = schema_keys("wall");
const Names kWallKinds = schema_choices("wall", "kind");
const Names kWallSides = schema_choices("wall", "side");
const Names kAxes = schema_choices("wall", "axis");
const Names kExplosionKeys = schema_keys("explosion");
const Names kExplosionModes = schema_choices("explosion", "mode");
const Names kRoles = schema_choices("body", "role");
const Names kShapeTypes = schema_choices("body.shape", "type");
const Names kShapeKeys = schema_keys("body.shape");
const Names kLatticeTypes = schema_choices("body.lattice", "type");
const Names kLatticeRows = schema_choices("body.lattice", "rows");
const Names kLatticeKeys = schema_keys("body.lattice");
const Names kImportFormats = schema_choices("body.import", "format");
const Names kImportKeys = schema_keys("body.import");
const Names kOutputKeys = schema_keys("output");
const Names kTrajectoryFormats = schema_choices("output.trajectory", "format");
const Names kTrajectoryKeys = schema_keys("output.trajectory");
const Names kImportMasses = schema_choices("body.import", "masses");
// Trajectory keys that the writer checks itself (io/trajectory_factory.hpp): passed on as TOML
// text.
const Names kTrajectoryOptionKeys = schema_passed_on_keys("output.trajectory");
const Names kTrajectoryColumns = schema_choices("output.trajectory", "columns");
const Names kDefaultTrajectoryColumns = {"id", "species", "position", "velocity"};
// [output] conventions of the thermo log (observe/thermo.hpp).
const Names kThermoNorms = schema_choices("output", "thermo_norm");
const Names kThermoComs = schema_choices("output", "thermo_com");
const Names kImageFormats = schema_choices("output.image", "format");
const Names kImageKeys = schema_keys("output.image");
// Image keys that the renderer checks itself (docs/rendering.md): passed on as TOML text.
const Names kRendererKeys = schema_passed_on_keys("output.image");
const Names kColorBy = schema_choices("output.image", "color_by");
const Names kColormaps = schema_choices("output.image", "colormap");
// Cell-averaged outputs (docs/fields.md): the parser checks the keys and `every`; the values
// are passed on as TOML text and checked by app/field_settings.cpp, which knows the box.
const Names kFieldKeys = schema_keys("output.field");
const Names kProfileKeys = schema_keys("output.profile");
const Names kProbeKeys = schema_keys("output.probe");
const Names kUnitsKeys = schema_keys("units");
const Names kCheckpointKeys = schema_keys("output.checkpoint");
const Names kUnitsDirectKeys = {"sigma", "epsilon", "mass"};
const Names kUnitsMacroKeys = {"body",    "size",        "spacing",
                               "density", "sound_speed", "youngs_modulus"};

// Keys each shape takes besides `type`.
const std::map<std::string, Names>& shape_keys() {
  static const std::map<std::string, Names> keys = {
      {"rectangle", {"lo", "hi"}},
      {"box", {"lo", "hi"}},
      {"disc", {"center", "radius"}},
      {"sphere", {"center", "radius"}},
      {"ring", {"center", "radius", "inner_radius"}},
      {"polygon", {"vertices"}},
      {"half-space", {"point", "normal"}},
      {"union", {"parts"}},
      {"difference", {"parts"}},
  };
  return keys;
}

bool contains(const Names& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// "\"a\", \"b\" or \"c\"": the choices of a key, for a hint.
std::string quoted_choices(const Names& names) {
  std::string text;
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (k > 0) text += k + 1 == names.size() ? " or " : ", ";
    text += '"' + names[k] + '"';
  }
  return text;
}

// The wall kinds that take `parameter` (epsilon, sigma, cutoff).
Names kinds_taking(std::string_view parameter) {
  Names names;
  for (const WallKindSpec& kind : wall_kinds())
    if (kind.takes(parameter)) names.emplace_back(kind.name);
  return names;
}

// Where a missing section is reported: the top of the file.
SourcePosition top_of(const std::string& file) { return {file, 1, 0}; }

double positive(const TableReader& r, std::string_view key, double fallback) {
  const double value = r.number(key).value_or(fallback);
  r.check(value > 0, key, fmt::format("must be > 0, got {}", value));
  return value;
}

std::optional<double> optional_positive(const TableReader& r, std::string_view key) {
  const auto value = r.number(key);
  if (value) r.check(*value > 0, key, fmt::format("must be > 0, got {}", *value));
  return value;
}

double non_negative(const TableReader& r, std::string_view key, double fallback) {
  const double value = r.number(key).value_or(fallback);
  r.check(value >= 0, key, fmt::format("must be >= 0, got {}", value));
  return value;
}

std::int64_t positive_integer(const TableReader& r, std::string_view key, std::int64_t fallback) {
  const std::int64_t value = r.integer(key).value_or(fallback);
  r.check(value > 0, key, fmt::format("must be > 0, got {}", value));
  return value;
}

bool is_safe_name(const std::string& name) {
  if (name.empty() || name == "." || name == "..") return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-';
  });
}

// A list of distinct names, each from `allowed`, at least one.
Names name_list(const TableReader& r, std::string_view key, const Names& allowed,
                std::string_view noun, const Names& fallback) {
  const auto value = r.strings(key);
  if (!value) return fallback;
  r.check(!value->empty(), key, fmt::format("must list at least one {}", noun),
          fmt::format("known: {}", join(allowed)));
  const auto* array = r.find(key)->as_array();
  for (std::size_t i = 0; i < value->size(); ++i) {
    const std::string& name = (*value)[i];
    const std::string path = fmt::format("{}[{}]", r.key_path(key), i);
    if (!contains(allowed, name)) {
      fail_at((*array)[i], path, fmt::format("unknown {} '{}'", noun, name),
              suggestion_hint(name, allowed, "expected one of"));
    }
    if (std::find(value->begin(), value->begin() + static_cast<std::ptrdiff_t>(i), name) !=
        value->begin() + static_cast<std::ptrdiff_t>(i)) {
      fail_at((*array)[i], path, fmt::format("'{}' is listed twice", name));
    }
  }
  return *value;
}

constinit ImportResolver import_resolver = nullptr;

class Validator {
 public:
  Validator(const toml::table& document, std::string file, std::filesystem::path base_dir)
      : root_(document, "", "the scenario"),
        file_(std::move(file)),
        base_dir_(std::move(base_dir)) {}

  Scenario run() {
    root_.allow_only(kSections);
    scenario_.file = file_;
    read_simulation();
    read_box();
    read_species();
    read_pairs();
    read_stages();
    read_bodies();
    if (import_resolver != nullptr) {
      import_resolver(scenario_);
    } else if (!scenario_.box.from.empty()) {
      throw InputError("box.from: this program cannot read imported files at load time",
                       scenario_.box.origin.of("from"), "write [box] lo and hi");
    }
    read_thermostat_bodies();
    read_gravity();
    read_drag();
    read_walls();
    read_explosions();
    read_output();
    read_units();
    scenario_.sweeps = read_sweep_sections(root_);
    return std::move(scenario_);
  }

 private:
  [[nodiscard]] std::size_t dim() const {
    return static_cast<std::size_t>(scenario_.simulation.dimension);
  }

  // The tables of a required [[key]], at least one.
  std::vector<TableReader> required_tables(const std::string& key, std::string_view what) const {
    if (!root_.has(key)) {
      throw InputError(fmt::format("missing required section [[{}]]", key), top_of(file_),
                       fmt::format("a scenario needs at least one {}", what));
    }
    auto tables = root_.tables(key);
    root_.check(!tables.empty(), key, fmt::format("needs at least one {}", what));
    return tables;
  }

  // Reads `name` (default `fallback`; required when there is none), renames `r` after it so
  // that messages say "body 'slab'", rejects keys not in `allowed`, and checks that the name
  // is not among `seen`.
  std::string read_name(TableReader& r, std::string_view kind, const std::string& fallback,
                        const Names& allowed, std::map<std::string, SourcePosition>& seen) const {
    const std::optional<std::string> written = r.string("name");
    const std::string name = written.value_or(fallback);
    // Every other character is kept and quoted where a format needs it (CSV as RFC 4180); a
    // line break or NUL would end a header line or a C string early in some reader. Checked
    // before the table takes the name, so that the message is one line.
    r.check(name.find_first_of(std::string_view("\n\r\0", 3)) == std::string::npos, "name",
            "must not contain a line break or NUL");
    if (!name.empty()) r.rename(fmt::format("{} '{}'", kind, name));
    r.allow_only(allowed);
    if (fallback.empty()) r.require("name");
    r.check(!name.empty(), "name", "must not be empty");
    const auto [it, inserted] = seen.emplace(name, r.key_position("name"));
    if (!inserted) {
      r.fail("name", fmt::format("duplicate {} name '{}'", kind, name),
             it->second.line > 0 ? fmt::format("first used at line {}", it->second.line) : "");
    }
    return name;
  }

  // Throws at `node` unless `name` is a species defined in [[species]].
  void check_species(const toml::node& node, std::string_view path, const std::string& name) const {
    if (std::any_of(scenario_.species.begin(), scenario_.species.end(),
                    [&](const SpeciesSection& s) { return s.name == name; })) {
      return;
    }
    fail_at(node, path, fmt::format("unknown species '{}'", name),
            suggestion_hint(name, species_names(), "known species"));
  }

  [[nodiscard]] Names species_names() const {
    Names names;
    for (const auto& s : scenario_.species) names.push_back(s.name);
    return names;
  }

  void read_simulation() {
    if (!root_.has("simulation")) {
      throw InputError("missing required section [simulation]", top_of(file_),
                       "start the file with [simulation] and dimension = 2 or 3");
    }
    const TableReader r = root_.sub("simulation", "[simulation]");
    r.allow_only(kSimulationKeys);
    SimulationSection& s = scenario_.simulation;
    r.require("dimension", "dimension = 2 or dimension = 3");
    const std::int64_t dimension = *r.integer("dimension");
    r.check(dimension == 2 || dimension == 3, "dimension",
            fmt::format("must be 2 or 3, got {}", dimension));
    s.dimension = static_cast<int>(dimension);
    s.name = r.string("name").value_or(s.name);
    r.check(is_safe_name(s.name), "name", fmt::format("'{}' is not a safe directory name", s.name),
            "use only letters, digits, '.', '_' and '-'");
    const std::int64_t seed = r.integer("seed").value_or(static_cast<std::int64_t>(s.seed));
    r.check(seed >= 0, "seed", fmt::format("must be >= 0, got {}", seed));
    s.seed = static_cast<std::uint64_t>(seed);
    s.timestep = positive(r, "timestep", s.timestep);
    s.skin = non_negative(r, "skin", s.skin);
    s.cutoff = positive(r, "cutoff", s.cutoff);
    s.min_start_distance = positive(r, "min_start_distance", s.min_start_distance);
    s.allow_close_start = r.boolean("allow_close_start").value_or(s.allow_close_start);
    s.perturb = non_negative(r, "perturb", s.perturb);
    s.origin = r.origin();
  }

  void read_box() {
    if (!root_.has("box")) {
      throw InputError("missing required section [box]", top_of(file_),
                       "add [box] with hi = [...]");
    }
    const TableReader r = root_.sub("box", "[box]");
    r.allow_only(kBoxKeys);
    BoxSection& box = scenario_.box;
    box.from = r.string("from").value_or("");
    if (r.has("from")) r.check(!box.from.empty(), "from", "must name an imported body");
    // With `from`, lo and hi come from the body's file (import_resolution.cpp); written ones
    // are checked against it there.
    if (!box.from.empty() && !r.has("hi")) {
      if (r.has("lo"))
        r.fail_key("lo", "with from, give both lo and hi (checked against the file) or neither");
    } else {
      box.lo = r.vector("lo", dim()).value_or(std::vector<double>(dim(), 0.0));
      r.require("hi", box.from.empty() ? "" : "or leave out lo too, to take both from the file");
      box.hi = *r.vector("hi", dim());
    }
    double volume = 1.0;
    for (std::size_t axis = 0; axis < box.hi.size() && axis < box.lo.size(); ++axis) {
      r.check(
          box.hi[axis] > box.lo[axis], "hi",
          fmt::format("hi[{}] = {} must be > lo[{}] = {}", axis, box.hi[axis], axis, box.lo[axis]));
      // Finite corners can still overflow: hi - lo, and the volume the densities divide by.
      const double length = box.hi[axis] - box.lo[axis];
      r.check(std::isfinite(length), "hi",
              fmt::format("hi[{0}] - lo[{0}] = {1} - ({2}) overflows a double", axis, box.hi[axis],
                          box.lo[axis]),
              "a box of at most about 1e300 on a side");
      volume *= length;
    }
    r.check(std::isfinite(volume), "hi",
            fmt::format("the box's {} overflows a double", dim() == 2 ? "area" : "volume"),
            "make the box smaller");
    box.boundary.assign(dim(), "periodic");
    if (const auto* node = r.find("boundary")) {
      const std::string path = r.key_path("boundary");
      auto check_name = [&](const toml::node& n, const std::string& at) {
        const std::string name = string_of(n, at);
        if (!contains(kBoundaries, name)) {
          fail_at(n, at, fmt::format("unknown boundary '{}'", name),
                  suggestion_hint(name, kBoundaries, "expected one of"));
        }
        return name;
      };
      if (const auto* array = node->as_array()) {
        if (array->size() != dim()) {
          fail_at(*node, path,
                  fmt::format("expected one boundary or an array of {}, got {} value{}", dim(),
                              array->size(), array->size() == 1 ? "" : "s"));
        }
        for (std::size_t axis = 0; axis < dim(); ++axis) {
          box.boundary[axis] = check_name((*array)[axis], fmt::format("{}[{}]", path, axis));
        }
      } else if (node->is_string()) {
        box.boundary.assign(dim(), check_name(*node, path));
      } else {
        fail_at(*node, path,
                fmt::format("expected a boundary name or an array of {}, got {}", dim(),
                            describe(*node)));
      }
    }
    box.origin = r.origin();
  }

  void read_species() {
    std::map<std::string, SourcePosition> seen;
    for (auto& r : required_tables("species", "species")) {
      SpeciesSection s;
      s.name = read_name(r, "species", "", kSpeciesKeys, seen);
      s.mass = positive(r, "mass", s.mass);
      s.epsilon = positive(r, "epsilon", s.epsilon);
      s.sigma = positive(r, "sigma", s.sigma);
      s.origin = r.origin();
      scenario_.species.push_back(std::move(s));
    }
  }

  void read_pairs() {
    std::map<std::pair<std::string, std::string>, SourcePosition> seen;
    for (auto& r : root_.tables("pair")) {
      r.require("species", "species = [\"a\", \"b\"]");
      const auto names = *r.strings("species");
      if (names.size() == 2) r.rename(fmt::format("pair ({}, {})", names[0], names[1]));
      r.check(names.size() == 2, "species",
              fmt::format("expected an array of 2 species names, got {}", names.size()));
      const auto* array = r.find("species")->as_array();
      for (std::size_t i = 0; i < 2; ++i) {
        check_species((*array)[i], fmt::format("{}[{}]", r.key_path("species"), i), names[i]);
      }
      PairSection p = read_pair_section(r, names[0], names[1], scenario_);
      p.a = names[0];
      p.b = names[1];
      const auto key = std::minmax(p.a, p.b);
      const auto [it, inserted] = seen.emplace(key, r.key_position("species"));
      if (!inserted) {
        r.fail("species", fmt::format("the pair ({}, {}) is given twice", key.first, key.second),
               it->second.line > 0 ? fmt::format("first at line {}", it->second.line) : "");
      }
      p.origin = r.origin();
      scenario_.pairs.push_back(std::move(p));
    }
  }

  void read_stages() {
    std::map<std::string, SourcePosition> seen;
    const double dt = scenario_.simulation.timestep;
    std::int64_t total_steps = 0;
    auto tables = required_tables("stage", "stage");
    for (std::size_t i = 0; i < tables.size(); ++i) {
      TableReader& r = tables[i];
      StageSection s;
      s.name = read_name(r, "stage", fmt::format("stage{}", i + 1), kStageKeys, seen);
      if (r.has("steps") && r.has("time")) {
        const auto keys = r.keys();  // report at the one written second
        const bool time_first = std::find(keys.begin(), keys.end(), "time") <
                                std::find(keys.begin(), keys.end(), "steps");
        r.fail_key(time_first ? "steps" : "time", "give either steps or time, not both");
      }
      if (const auto steps = r.integer("steps")) {
        r.check(*steps > 0, "steps", fmt::format("must be > 0, got {}", *steps));
        // Step numbers are 64-bit: a count near 2^63 would overflow when added to the step
        // the stage starts at, and the stage would be skipped as if it had run.
        r.check(*steps <= kMaxTotalSteps, "steps",
                fmt::format("{} is too many steps: at most {} over the whole run", *steps,
                            kMaxTotalSteps));
        s.steps = *steps;
      } else if (const auto time = r.number("time")) {
        r.check(*time > 0, "time", fmt::format("must be > 0, got {}", *time));
        const double steps = std::round(*time / dt);
        r.check(steps >= 1, "time", fmt::format("{} is less than one timestep ({})", *time, dt));
        r.check(steps <= static_cast<double>(kMaxTotalSteps), "time",
                fmt::format("{} is too many timesteps: at most {} over the whole run", steps,
                            kMaxTotalSteps));
        s.steps = static_cast<std::int64_t>(steps);
        s.time = *time;
      } else {
        r.fail_table("needs a length: steps or time", "steps = 10000, or time = 50.0");
      }
      s.tools_move = r.boolean("tools_move").value_or(s.tools_move);
      if (r.has("thermostat")) {
        const TableReader t = r.sub("thermostat");
        t.allow_only(kThermostatKeys);
        t.require("temperature");
        s.thermostat_type =
            t.choice("type", kThermostatTypes, "thermostat type").value_or("rescale");
        s.thermostat_temperature = non_negative(t, "temperature", 0.0);
        if (s.thermostat_type == "langevin") {
          if (t.has("every"))
            t.fail_key("every", "a Langevin thermostat acts every step",
                       "its strength is set by damping, the friction time");
          if (t.has("bodies"))
            t.fail_key("bodies", "a Langevin thermostat acts on every free body",
                       "use the velocity-rescaling thermostat to choose bodies");
          t.require("damping", "for example damping = 1.0 (tau)");
          s.thermostat_damping = positive(t, "damping", 0.0);
        } else {
          if (t.has("damping"))
            t.fail_key("damping", "only a Langevin thermostat has a damping time",
                       "type = \"langevin\", or every = N for velocity rescaling");
          s.thermostat_every = positive_integer(t, "every", 10);
        }
      }
      r.check(s.steps <= kMaxTotalSteps - total_steps, r.has("steps") ? "steps" : "time",
              fmt::format("the stages add up to more than {} steps", kMaxTotalSteps));
      total_steps += s.steps;
      s.origin = r.origin();
      scenario_.stages.push_back(std::move(s));
    }
  }

  ShapeSpec read_shape(const TableReader& r) const {
    r.allow_only(kShapeKeys);
    r.require("type", fmt::format("one of: {}", join(kShapeTypes)));
    ShapeSpec shape;
    shape.type = *r.choice("type", kShapeTypes, "shape type");
    const bool two_d = dim() == 2;
    const std::string& type = shape.type;
    if (!two_d && (type == "rectangle" || type == "disc" || type == "ring" || type == "polygon")) {
      r.fail("type", fmt::format("a {} is 2D, but this scenario is 3D", type),
             type == "rectangle" ? "use type = \"box\""
             : type == "disc"    ? "use type = \"sphere\""
                                 : "");
    }
    if (two_d && (type == "box" || type == "sphere")) {
      r.fail("type", fmt::format("a {} is 3D, but this scenario is 2D", type),
             type == "box" ? "use type = \"rectangle\"" : "use type = \"disc\"");
    }
    const Names& keys = shape_keys().at(type);
    for (const auto& key : r.keys()) {
      if (key != "type" && !contains(keys, key)) {
        r.fail_key(key, fmt::format("a {} shape has no '{}'", type, key),
                   fmt::format("a {} takes {}", type, join(keys)));
      }
    }
    for (const auto& key : keys) r.require(key);
    if (type == "rectangle" || type == "box") {
      shape.lo = *r.vector("lo", dim());
      shape.hi = *r.vector("hi", dim());
      for (std::size_t axis = 0; axis < dim(); ++axis) {
        r.check(shape.hi[axis] > shape.lo[axis], "hi",
                fmt::format("hi[{}] = {} must be > lo[{}] = {}", axis, shape.hi[axis], axis,
                            shape.lo[axis]));
      }
    } else if (type == "disc" || type == "sphere" || type == "ring") {
      shape.center = *r.vector("center", dim());
      shape.radius = positive(r, "radius", 0.0);
      if (type == "ring") {
        shape.inner_radius = non_negative(r, "inner_radius", 0.0);
        r.check(shape.inner_radius < shape.radius, "inner_radius",
                fmt::format("must be < radius ({}), got {}", shape.radius, shape.inner_radius));
      }
    } else if (type == "polygon") {
      const auto* node = r.find("vertices");
      const auto* array = node->as_array();
      if (array == nullptr) {
        r.fail("vertices",
               fmt::format("expected an array of [x, y] points, got {}", describe(*node)));
      }
      r.check(array->size() >= 3, "vertices",
              fmt::format("a polygon needs at least 3 vertices, got {}", array->size()));
      double twice_area = 0.0;
      for (std::size_t i = 0; i < array->size(); ++i) {
        shape.vertices.push_back(
            vector_of((*array)[i], fmt::format("{}[{}]", r.key_path("vertices"), i), 2));
      }
      for (std::size_t i = 0; i < shape.vertices.size(); ++i) {
        const auto& p = shape.vertices[i];
        const auto& q = shape.vertices[(i + 1) % shape.vertices.size()];
        twice_area += p[0] * q[1] - q[0] * p[1];
      }
      r.check(twice_area != 0.0, "vertices", "the vertices enclose no area");
    } else if (type == "half-space") {
      shape.point = *r.vector("point", dim());
      shape.normal = *r.vector("normal", dim());
      r.check(
          std::any_of(shape.normal.begin(), shape.normal.end(), [](double x) { return x != 0; }),
          "normal", "must not be zero");
    } else {  // union, difference
      const auto parts = r.tables("parts");
      const std::size_t needed = type == "union" ? 1 : 2;
      r.check(parts.size() >= needed, "parts",
              fmt::format("a {} needs at least {} part{}, got {}", type, needed,
                          needed == 1 ? "" : "s", parts.size()),
              type == "difference" ? "the first part minus the others" : "");
      for (const auto& part : parts) shape.parts.push_back(read_shape(part));
    }
    shape.origin = r.origin();
    return shape;
  }

  LatticeSpec read_lattice(const TableReader& r) const {
    r.allow_only(kLatticeKeys);
    LatticeSpec lattice;
    const bool two_d = dim() == 2;
    lattice.type = r.choice("type", kLatticeTypes, "lattice type").value_or(two_d ? "hex" : "fcc");
    const std::string& type = lattice.type;
    if (two_d && (type == "fcc" || type == "bcc" || type == "sc")) {
      r.fail("type", fmt::format("'{}' is a 3D lattice, but this scenario is 2D", type),
             "in 2D use hex, square or random");
    }
    if (!two_d && (type == "hex" || type == "square")) {
      r.fail("type", fmt::format("'{}' is a 2D lattice, but this scenario is 3D", type),
             "in 3D use fcc, bcc, sc or random");
    }
    std::vector<std::string> given;
    for (const auto& key : r.keys()) {
      if (key == "spacing" || key == "density" || key == "count") given.push_back(key);
    }
    if (given.empty()) {
      r.fail_table("needs one of spacing, density or count", "for example spacing = 1.12");
    }
    if (given.size() > 1) {
      r.fail_key(given[1],
                 fmt::format("give only one of spacing, density or count (also got {})", given[0]));
    }
    lattice.spacing = optional_positive(r, "spacing");
    lattice.density = optional_positive(r, "density");
    lattice.count = r.integer("count");
    if (lattice.count) {
      r.check(*lattice.count > 0, "count", fmt::format("must be > 0, got {}", *lattice.count));
    }
    if (r.has("min_distance")) {
      if (type != "random") r.fail_key("min_distance", "only a random lattice has a min_distance");
      lattice.min_distance = positive(r, "min_distance", lattice.min_distance);
    }
    lattice.origin_point = r.vector("origin", dim()).value_or(std::vector<double>{});
    if (r.has("rows")) {
      if (type != "hex") r.fail_key("rows", "only a hex lattice has rows");
      lattice.rows = *r.choice("rows", kLatticeRows, "row direction");
    }
    lattice.origin = r.origin();
    return lattice;
  }

  ImportSpec read_import(const TableReader& r) const {
    r.allow_only(kImportKeys);
    ImportSpec spec;
    r.require("format", "format = \"lammps-data\" or \"extxyz\"");
    spec.format = *r.choice("format", kImportFormats, "import format");
    r.require("file");
    spec.file = *r.string("file");
    r.check(!spec.file.empty(), "file", "must not be empty");
    std::filesystem::path path(spec.file);
    if (path.is_relative()) path = base_dir_ / path;
    spec.resolved_file = std::filesystem::absolute(path).lexically_normal().string();
    std::error_code ec;
    if (std::filesystem::is_directory(spec.resolved_file, ec)) {
      r.fail("file", fmt::format("cannot read '{}': Is a directory", spec.file));
    }
    std::ifstream probe(spec.resolved_file);
    if (!probe) {
      r.fail("file", fmt::format("cannot read '{}': {}", spec.file, std::strerror(errno)),
             fmt::format("looked for {}", spec.resolved_file));
    }
    if (r.has("species_map")) {
      const TableReader map = r.sub("species_map");
      for (const auto& [key, value] : map.table()) {
        const std::string label(key.str());
        const std::string path_of_value = map.key_path(toml_string(label));
        const std::string name = string_of(value, path_of_value);
        check_species(value, path_of_value, name);
        spec.species_map.emplace(label, name);
      }
    }
    spec.velocities = r.boolean("velocities").value_or(spec.velocities);
    read_import_selection(r, spec);
    spec.masses = r.choice("masses", kImportMasses, "masses").value_or(spec.masses);
    if (spec.format != "lammps-data" && r.has("masses"))
      r.fail_key("masses", "only a LAMMPS data file has masses");
    for (const char* key : {"bond_types", "keep_ids", "unwrap"})
      if (spec.format != "lammps-data" && r.has(key))
        r.fail_key(key, "only a LAMMPS data file has atom ids, image flags and bonds");
    spec.keep_ids = r.boolean("keep_ids").value_or(spec.keep_ids);
    spec.unwrap = r.boolean("unwrap").value_or(spec.unwrap);
    if (r.has("bond_types")) read_bond_types(r.sub("bond_types"), spec);
    spec.origin = r.origin();
    return spec;
  }

  // import.bond_types = { "1" = { stiffness = 100.0, rest_length = 1.0 } }: keys are bond types.
  void read_bond_types(const TableReader& r, ImportSpec& spec) const {
    static const Names kKeys = {"stiffness", "rest_length", "damping", "break_strain",
                                "exclude_lj"};
    for (const std::string& label : r.keys()) {
      int type = 0;
      const auto [ptr, ec] = std::from_chars(label.data(), label.data() + label.size(), type);
      if (ec != std::errc() || ptr != label.data() + label.size() || type < 1)
        r.fail_key(label, fmt::format("'{}' is not a bond type (a positive integer)", label),
                   "e.g. bond_types = { \"1\" = { stiffness = 100.0, rest_length = 1.0 } }");
      const TableReader t = r.sub(label);
      t.allow_only(kKeys);
      BondTypeSpec b;
      if (t.has("stiffness")) b.stiffness = positive(t, "stiffness", 1.0);
      if (t.has("rest_length")) b.rest_length = non_negative(t, "rest_length", 0.0);
      b.damping = non_negative(t, "damping", b.damping);
      if (t.has("break_strain")) b.break_strain = non_negative(t, "break_strain", 0.0);
      b.exclude_lj = t.boolean("exclude_lj").value_or(b.exclude_lj);
      b.origin = t.origin();
      spec.bond_types[type] = b;
    }
  }

  // import.types = [1, 3] and import.ids = [7, [10, 20]] (single ids and inclusive ranges).
  void read_import_selection(const TableReader& r, ImportSpec& spec) const {
    for (const char* key : {"types", "ids"}) {
      if (!r.has(key)) continue;
      if (spec.format != "lammps-data")
        r.fail_key(key, "atoms are selected by type or id in LAMMPS data files only");
      const toml::node& node = *r.find(key);
      const std::string path = r.key_path(key);
      const auto* array = node.as_array();
      if (!array || array->empty())
        fail_at(node, path, fmt::format("expected a non-empty array, got {}", describe(node)),
                std::string(key) == "ids" ? "e.g. ids = [1, [10, 20]] (ranges are inclusive)"
                                          : "e.g. types = [1, 2]");
      for (std::size_t i = 0; i < array->size(); ++i) {
        const toml::node& item = (*array)[i];
        const std::string at = fmt::format("{}[{}]", path, i);
        const auto positive_integer = [&](const toml::node& n, const std::string& where) {
          const auto value = n.value<std::int64_t>();
          if (!n.is_integer() || !value || *value < 1)
            fail_at(n, where, fmt::format("expected a positive integer, got {}", describe(n)));
          return *value;
        };
        if (std::string(key) == "types") {
          spec.types.push_back(static_cast<int>(positive_integer(item, at)));
          continue;
        }
        if (const auto* range = item.as_array()) {
          if (range->size() != 2)
            fail_at(item, at, "a range of ids is [first, last]", "e.g. [10, 20]");
          const std::int64_t first = positive_integer((*range)[0], at + "[0]");
          const std::int64_t last = positive_integer((*range)[1], at + "[1]");
          if (last < first)
            fail_at(item, at, fmt::format("range [{}, {}] ends before it starts", first, last));
          spec.ids.emplace_back(first, last);
        } else {
          const std::int64_t id = positive_integer(item, at);
          spec.ids.emplace_back(id, id);
        }
      }
    }
  }

  void read_bodies() {
    std::map<std::string, SourcePosition> seen;
    auto tables = required_tables("body", "body");
    for (std::size_t i = 0; i < tables.size(); ++i) {
      TableReader& r = tables[i];
      BodySection b;
      b.name = read_name(r, "body", fmt::format("body{}", i + 1), kBodyKeys, seen);
      if (r.has("shape") && r.has("import")) {
        r.fail_key("import", "a body has either a shape (with a lattice) or an import, not both");
      }
      if (r.has("import")) {
        if (r.has("species")) {
          r.fail_key("species", "an imported body takes its species from the file",
                     "map the file's types with import.species_map");
        }
        if (r.has("lattice"))
          r.fail_key("lattice", "an imported body has no lattice (only a shape has)");
        b.import = read_import(r.sub("import"));
      } else if (r.has("shape")) {
        r.require("species");
        const std::string species = *r.string("species");
        check_species(*r.find("species"), r.key_path("species"), species);
        b.species = species;
        b.shape = read_shape(r.sub("shape"));
        r.require("lattice", "for example lattice = { type = \"hex\", spacing = 1.12 }");
        b.lattice = read_lattice(r.sub("lattice"));
      } else {
        r.fail_table("needs a shape (with a species and a lattice) or an import",
                     "for example shape = { type = \"disc\", center = [0, 0], radius = 5 }");
      }
      b.role = r.choice("role", kRoles, "role").value_or(b.role);
      b.velocity = r.vector("velocity", dim()).value_or(std::vector<double>(dim(), 0.0));
      b.temperature = non_negative(r, "temperature", b.temperature);
      // Zero is harmless (and older resolved files write it for every body).
      if (b.role != "free" && b.temperature > 0.0) {
        r.fail_key("temperature",
                   fmt::format("a {} body does not move by Newton's equations, so it has no "
                               "temperature",
                               b.role),
                   "give temperatures to free bodies only");
      }
      if (b.role == "tool") {
        if (!r.has("velocity")) {
          r.fail_table("a kinematic tool needs a velocity",
                       "velocity = [...], the velocity it moves with (zeros to hold still)");
        }
        b.start = non_negative(r, "start", b.start);
        if (const auto stop = r.number("stop")) {
          r.check(*stop > b.start, "stop",
                  fmt::format("must be > start ({}), got {}", b.start, *stop));
          b.stop = stop;
        }
      } else {
        for (const char* key : {"start", "stop"}) {
          if (r.has(key)) {
            r.fail_key(key,
                       fmt::format("only a tool (role = \"tool\") has a {} time; this body is {}",
                                   key, b.role));
          }
        }
      }
      b.allow_overlap = r.boolean("allow_overlap").value_or(b.allow_overlap);
      if (r.has("bonds")) b.bonds = read_bonds(r.sub("bonds"));
      b.origin = r.origin();
      scenario_.bodies.push_back(std::move(b));
    }
  }

  BondSpec read_bonds(const TableReader& r) const {
    r.allow_only(kBondKeys);
    r.require("stiffness", "for example stiffness = 50.0 (epsilon / sigma^2)");
    BondSpec bonds;
    bonds.factor = r.number("factor").value_or(bonds.factor);
    r.check(bonds.factor > 1.0, "factor", fmt::format("must be > 1, got {}", bonds.factor),
            "bonds join particles closer than factor x the body's spacing; 1.2 bonds nearest "
            "neighbours");
    bonds.stiffness = positive(r, "stiffness", bonds.stiffness);
    bonds.damping = non_negative(r, "damping", bonds.damping);
    if (const auto strain = r.number("break_strain")) {
      r.check(*strain >= 0, "break_strain", fmt::format("must be >= 0, got {}", *strain),
              "leave it out for bonds that never break");
      bonds.break_strain = strain;
    }
    bonds.exclude_lj = r.boolean("exclude_lj").value_or(bonds.exclude_lj);
    // Bodies written above this one (body_names() holds only those so far).
    bonds.join = name_list(r, "join", body_names(), "body", {});
    bonds.origin = r.origin();
    return bonds;
  }

  [[nodiscard]] Names body_names() const {
    Names names;
    for (const auto& b : scenario_.bodies) names.push_back(b.name);
    return names;
  }

  // thermostat.bodies of each stage, once the bodies are known: free bodies only.
  void read_thermostat_bodies() {
    std::size_t index = 0;
    for (const auto& r : root_.tables("stage")) {
      StageSection& stage = scenario_.stages[index++];
      if (!r.has("thermostat")) continue;
      const TableReader t = r.sub("thermostat");
      stage.thermostat_bodies = name_list(t, "bodies", body_names(), "body", {});
      for (const std::string& name : stage.thermostat_bodies)
        for (const auto& body : scenario_.bodies)
          if (body.name == name)
            t.check(body.role == "free", "bodies",
                    fmt::format("body '{}' is {}: only free bodies have a temperature to hold",
                                name, body.role),
                    "list only free bodies");
    }
  }

  // species = [...] and bodies = [...] of an external field: names defined above, each once.
  SelectionSpec read_selection(const TableReader& r) const {
    SelectionSpec select;
    select.species = name_list(r, "species", species_names(), "species", {});
    select.bodies = name_list(r, "bodies", body_names(), "body", {});
    return select;
  }

  void read_gravity() {
    for (const auto& r : root_.tables("gravity")) {
      r.allow_only(kGravityKeys);
      r.require("g", dim() == 2 ? "for example g = [0, -1]" : "for example g = [0, 0, -1]");
      const auto* array = r.find("g")->as_array();
      if (array != nullptr && array->size() > dim()) {
        r.fail("g",
               fmt::format("has {} components, but the scenario is {}D: gravity in a dimension "
                           "the scenario lacks",
                           array->size(), dim()),
               fmt::format("give {} components, one per axis", dim()));
      }
      GravitySection gravity;
      gravity.g = *r.vector("g", dim());
      gravity.select = read_selection(r);
      gravity.origin = r.origin();
      scenario_.gravity.push_back(std::move(gravity));
    }
  }

  void read_drag() {
    for (const auto& r : root_.tables("drag")) {
      r.allow_only(kDragKeys);
      r.require("gamma", "for example gamma = 0.1 (m / tau)");
      DragSection drag;
      drag.gamma = non_negative(r, "gamma", 0.0);
      drag.select = read_selection(r);
      drag.origin = r.origin();
      scenario_.drag.push_back(std::move(drag));
    }
  }

  void read_walls() {
    std::map<std::string, SourcePosition> seen;
    auto tables = root_.tables("wall");
    for (std::size_t i = 0; i < tables.size(); ++i) {
      TableReader& r = tables[i];
      WallSection w;
      w.name = read_name(r, "wall", fmt::format("wall{}", i + 1), kWallKeys, seen);
      r.require("axis", dim() == 2 ? "axis = \"x\" or \"y\"" : "axis = \"x\", \"y\" or \"z\"");
      const std::string axis = *r.choice("axis", kAxes, "axis");
      w.axis = axis == "x" ? 0 : axis == "y" ? 1 : 2;
      r.check(static_cast<std::size_t>(w.axis) < dim(), "axis",
              fmt::format("the scenario is {}D: it has no {} axis", dim(), axis),
              dim() == 2 ? "use x or y" : "");
      r.check(scenario_.box.boundary[w.axis] != "periodic", "axis",
              fmt::format("the box is periodic along {}: particles would come round to the "
                          "wall's other side",
                          axis),
              fmt::format("make [box] boundary along {} reflecting or open", axis));
      r.require("position");
      w.position = *r.number("position");
      const double lo = scenario_.box.lo[w.axis], hi = scenario_.box.hi[w.axis];
      r.check(w.position >= lo && w.position <= hi, "position",
              fmt::format("{} is outside the box, which spans [{}, {}] along {}", w.position, lo,
                          hi, axis));
      w.side = r.choice("side", kWallSides, "wall side").value_or(w.side);
      r.require("kind", fmt::format("kind = {}", quoted_choices(kWallKinds)));
      w.kind = *r.choice("kind", kWallKinds, "wall kind");
      const WallKindSpec& kind = *find_wall_kind(w.kind);
      for (const char* key : {"epsilon", "sigma", "cutoff"})
        if (r.has(key) && !kind.takes(key))
          r.fail_key(key,
                     kind.reflects()
                         ? fmt::format("a reflecting wall has no {}; it only mirrors", key)
                         : fmt::format("a {} wall has no {}", w.kind, key),
                     fmt::format("kind = {} take it", quoted_choices(kinds_taking(key))));
      if (kind.takes("epsilon")) w.epsilon = positive(r, "epsilon", w.epsilon);
      if (kind.takes("sigma")) w.sigma = positive(r, "sigma", w.sigma);
      if (kind.takes("cutoff")) w.cutoff = optional_positive(r, "cutoff");
      w.velocity = r.number("velocity").value_or(0.0);
      w.start = non_negative(r, "start", w.start);
      if (const auto stop = r.number("stop")) {
        r.check(*stop > w.start, "stop",
                fmt::format("must be > start ({}), got {}", w.start, *stop));
        w.stop = stop;
      }
      w.species = name_list(r, "species", species_names(), "species", {});
      w.origin = r.origin();
      scenario_.walls.push_back(std::move(w));
    }
  }

  void read_explosions() {
    std::map<std::string, SourcePosition> seen;
    auto tables = root_.tables("explosion");
    for (std::size_t i = 0; i < tables.size(); ++i) {
      TableReader& r = tables[i];
      ExplosionSection e;
      e.name = read_name(r, "explosion", fmt::format("explosion{}", i + 1), kExplosionKeys, seen);
      e.time = non_negative(r, "time", e.time);
      r.require("region",
                "for example region = { type = \"disc\", center = [20, 20], radius = 5 }");
      e.region = read_shape(r.sub("region"));
      const bool round =
          e.region.type == "disc" || e.region.type == "sphere" || e.region.type == "ring";
      e.mode = r.choice("mode", kExplosionModes, "explosion mode").value_or(e.mode);
      if (r.has("center") && e.mode == "thermal") {
        r.fail_key("center", "a thermal explosion has no center: it heats the region evenly");
      } else if (r.has("center")) {
        e.center = *r.vector("center", dim());
      } else if (round) {
        e.center = e.region.center;
      } else if (e.mode == "radial") {
        r.fail_table(fmt::format("a radial explosion in a {} region needs a center", e.region.type),
                     "center = [...], the point the blast pushes away from");
      }
      r.require("energy", "for example energy = 500.0 (epsilon)");
      e.energy = positive(r, "energy", 0.0);
      e.origin = r.origin();
      scenario_.explosions.push_back(std::move(e));
    }
  }

  // Common to every output: format (default the first of `formats`) and a required `every`.
  OutputSpec read_output_spec(const TableReader& r, const Names& keys, const Names& formats,
                              std::string_view kind) const {
    r.allow_only(keys);
    OutputSpec spec;
    spec.format =
        r.choice("format", formats, fmt::format("{} format", kind)).value_or(formats.front());
    r.require("every", "every = 1000 (steps between outputs)");
    spec.every = positive_integer(r, "every", 0);
    return spec;
  }

  // An output whose values its writer checks (fields, profiles, probes; docs/fields.md): keys
  // and `every` are checked here, every other key is passed on as TOML text, and the window
  // keys every one of them has get their defaults written in, so that the resolved scenario
  // shows them.
  OutputSpec read_checked_later(const TableReader& t, const Names& keys, std::string format,
                                std::string_view default_name) const {
    t.allow_only(keys);
    t.require("every", "every = 10 (steps between samples)");
    OutputSpec spec;
    spec.format = std::move(format);
    spec.every = positive_integer(t, "every", 0);
    // As toml++ prints them, so that defaults and written values read back alike.
    const auto text_of = [](const toml::node& node) {
      std::ostringstream text;
      node.visit([&text](const auto& value) { text << value; });
      return text.str();
    };
    for (const std::string& key : t.keys())
      if (key != "every") spec.options[key] = text_of(*t.find(key));
    spec.options.try_emplace("name", text_of(toml::value<std::string>(std::string(default_name))));
    spec.options.try_emplace("samples", "1");
    spec.options.try_emplace("min_samples", "1");
    spec.options.try_emplace("fields", text_of(toml::array{"all"}));
    spec.origin = t.origin();
    return spec;
  }

  void read_output() {
    OutputSection& out = scenario_.output;
    if (!root_.has("output")) {
      out.origin.table = top_of(file_);
      return;
    }
    const TableReader r = root_.sub("output", "[output]");
    r.allow_only(kOutputKeys);
    out.thermo_norm =
        r.choice("thermo_norm", kThermoNorms, "thermo_norm").value_or(out.thermo_norm);
    out.thermo_com = r.choice("thermo_com", kThermoComs, "thermo_com").value_or(out.thermo_com);
    if (r.has("thermo_bodies")) {
      Names bodies;
      for (const BodySection& b : scenario_.bodies) bodies.push_back(b.name);
      out.thermo_bodies = name_list(r, "thermo_bodies", bodies, "body", {});
    }
    out.thermo = r.integer("thermo").value_or(out.thermo);
    r.check(out.thermo >= 0, "thermo", fmt::format("must be >= 0, got {}", out.thermo),
            "0 logs only the first and last step");
    out.contact_distance = positive(r, "contact_distance", out.contact_distance);
    out.fragments = r.boolean("fragments").value_or(out.fragments);
    for (const auto& t : r.tables("trajectory")) {
      OutputSpec spec = read_output_spec(t, kTrajectoryKeys, kTrajectoryFormats, "trajectory");
      spec.columns =
          name_list(t, "columns", kTrajectoryColumns, "column", kDefaultTrajectoryColumns);
      for (const std::string& key : kTrajectoryOptionKeys)
        if (const auto* node = t.find(key)) {
          std::ostringstream text;
          node->visit([&text](const auto& value) { text << value; });
          spec.options[key] = text.str();
        }
      spec.origin = t.origin();
      out.trajectories.push_back(std::move(spec));
    }
    for (const auto& t : r.tables("image")) {
      OutputSpec spec = read_output_spec(t, kImageKeys, kImageFormats, "image");
      for (const std::string& key : kRendererKeys)
        if (const auto* node = t.find(key)) {
          std::ostringstream text;
          node->visit([&text](const auto& value) { text << value; });
          spec.options[key] = text.str();
        }
      spec.columns = {t.choice("color_by", kColorBy, "colour quantity").value_or("species")};
      spec.options["colormap"] =
          toml_string(t.choice("colormap", kColormaps, "colormap").value_or("viridis"));
      std::vector<std::int64_t> size = {800, 600};
      if (const auto* node = t.find("size")) {
        const auto* array = node->as_array();
        if (array == nullptr || array->size() != 2) {
          t.fail("size",
                 fmt::format("expected [width, height] in pixels, got {}",
                             array ? fmt::format("{} values", array->size()) : describe(*node)));
        }
        for (std::size_t i = 0; i < 2; ++i) {
          const std::string path = fmt::format("{}[{}]", t.key_path("size"), i);
          size[i] = integer_of((*array)[i], path);
          if (size[i] <= 0) fail_at((*array)[i], path, fmt::format("must be > 0, got {}", size[i]));
        }
      }
      spec.options["size"] = fmt::format("[{}, {}]", size[0], size[1]);
      spec.origin = t.origin();
      out.images.push_back(std::move(spec));
    }
    for (const auto& t : r.tables("field")) {
      out.fields.push_back(read_checked_later(t, kFieldKeys, "csv+vti", "fields"));
      out.fields.back().options.try_emplace("cell_size", "2.0");  // as toml++ prints 2.0
    }
    for (const auto& t : r.tables("profile"))
      out.profiles.push_back(read_checked_later(t, kProfileKeys, "csv", "profile"));
    for (const auto& t : r.tables("probe"))
      out.probes.push_back(read_checked_later(t, kProbeKeys, "csv", "probe"));
    if (r.has("checkpoint")) read_checkpoint(r.sub("checkpoint", "[output.checkpoint]"));
    out.origin = r.origin();
  }

  void read_checkpoint(const TableReader& r) {
    CheckpointSettings& c = scenario_.output.checkpoint;
    r.allow_only(kCheckpointKeys);
    c.every = r.integer("every").value_or(c.every);
    r.check(c.every >= 0, "every", fmt::format("must be >= 0, got {}", c.every),
            "0 writes no checkpoint by steps");
    c.minutes = non_negative(r, "minutes", c.minutes);
    c.keep = r.integer("keep").value_or(c.keep);
    r.check(c.keep >= 1, "keep", fmt::format("must be >= 1, got {}", c.keep));
    c.origin = r.origin();
  }

  // [units]: either sigma, epsilon and mass, or a macroscopic description of one body (size or
  // spacing, density, sound_speed or youngs_modulus). Whether `size` fits the body's shape is
  // checked where shapes are known (setup/scenario_units.cpp).
  void read_units() {
    if (!root_.has("units")) return;
    const TableReader r = root_.sub("units", "[units]");
    r.allow_only(kUnitsKeys);
    UnitsSection u;
    std::string direct_key, macro_key;
    for (const std::string& key : r.keys()) {
      if (direct_key.empty() && contains(kUnitsDirectKeys, key)) direct_key = key;
      if (macro_key.empty() && contains(kUnitsMacroKeys, key)) macro_key = key;
    }
    if (!direct_key.empty() && !macro_key.empty())
      r.fail_key(macro_key,
                 fmt::format("over-determined: {} is given already, so the units are set directly",
                             direct_key),
                 "give either sigma, epsilon and mass, or a description of a body (size or "
                 "spacing, density, sound_speed or youngs_modulus), not both");
    if (r.has("thickness")) {
      if (dim() != 2) r.fail_key("thickness", "only a 2D scenario has a thickness");
      u.thickness = optional_positive(r, "thickness");
    }
    if (direct_key.empty() && macro_key.empty())
      r.fail_table("needs sigma, epsilon and mass, or a description of a body",
                   "for example sigma = 2.5e-4, epsilon = 0.02, mass = 3.6e-8; or size = 0.1, "
                   "density = 2700, sound_speed = 6420");
    if (!direct_key.empty()) {
      for (const char* key : {"sigma", "epsilon", "mass"})
        r.require(key, "sigma (m), epsilon (J) and mass (kg) are given together");
      u.sigma = optional_positive(r, "sigma");
      u.epsilon = optional_positive(r, "epsilon");
      u.mass = optional_positive(r, "mass");
      u.origin = r.origin();
      scenario_.units = std::move(u);
      return;
    }
    const auto exactly_one = [&](const char* a, const char* b, const std::string& hint) {
      if (r.has(a) && r.has(b))
        r.fail_key(b, fmt::format("over-determined: give {} or {}, not both", a, b));
      if (!r.has(a) && !r.has(b)) r.fail_table(fmt::format("needs {} or {}", a, b), hint);
    };
    exactly_one("size", "spacing", "size = 0.1 (m, the body's extent along x)");
    r.require("density", "density = 2700 (kg/m^3)");
    exactly_one("sound_speed", "youngs_modulus",
                "sound_speed = 6420 (m/s) or youngs_modulus = 70e9 (Pa)");
    u.body = units_body(r);
    if (const toml::node* node = r.find("size")) {
      if (node->is_array()) {
        u.size = *r.vector("size", dim());
      } else {
        u.size = {*r.number("size")};
      }
      for (double x : u.size)
        r.check(x > 0, "size", fmt::format("must be > 0, got {}", x), "the body's size in m");
    }
    u.spacing = optional_positive(r, "spacing");
    u.density = optional_positive(r, "density");
    u.sound_speed = optional_positive(r, "sound_speed");
    u.youngs_modulus = optional_positive(r, "youngs_modulus");
    u.origin = r.origin();
    scenario_.units = std::move(u);
  }

  // units.body, or the first free body that fills a shape; it must be a hex (2D) or fcc (3D)
  // crystal filled by spacing or density, the lattices whose elastic constants are known.
  std::string units_body(const TableReader& r) const {
    const BodySection* body = nullptr;
    if (const auto name = r.string("body")) {
      for (const auto& b : scenario_.bodies)
        if (b.name == *name) body = &b;
      if (body == nullptr)
        r.fail("body", fmt::format("unknown body '{}'", *name),
               suggestion_hint(*name, body_names(), "known bodies"));
    } else {
      for (const auto& b : scenario_.bodies)
        if (body == nullptr && b.role == "free" && b.shape) body = &b;
      if (body == nullptr)
        r.fail_table("no free body filled from a shape to describe",
                     "name one with body = \"...\"");
    }
    const std::string crystal = dim() == 2 ? "hex" : "fcc";
    const std::string at = fmt::format("body '{}'", body->name);
    std::string problem;
    if (!body->lattice) {
      problem =
          fmt::format("{} is imported; a material is matched on a {} crystal body", at, crystal);
    } else if (body->lattice->type != crystal || body->lattice->count) {
      problem = fmt::format(
          "{} is a {} fill{}; a material is matched on a {} lattice filled by spacing or density",
          at, body->lattice->type, body->lattice->count ? " by count" : "", crystal);
    }
    for (const PairSection& pair : scenario_.pairs)  // the crystal's elasticity is LJ's
      if (problem.empty() && pair.a == body->species && pair.b == body->species &&
          pair.potential != "lj")
        problem = fmt::format(
            "{}: the pair ({}, {}) uses potential '{}', but units are derived only from a "
            "Lennard-Jones (\"lj\") crystal",
            at, pair.a, pair.b, pair.potential);
    if (!problem.empty()) {
      const std::string hint = "or give sigma, epsilon and mass directly";
      if (r.has("body")) r.fail("body", problem, hint);
      r.fail_table(problem, "name another with body = \"...\", " + hint);
    }
    return body->name;
  }

  TableReader root_;
  std::string file_;
  std::filesystem::path base_dir_;
  Scenario scenario_;
};

}  // namespace

void set_import_resolver(ImportResolver resolver) { import_resolver = resolver; }

Scenario parse_scenario(std::string_view text, const std::string& source_name,
                        const std::string& base_dir, const std::vector<Override>& overrides) {
  toml::table document;
  try {
    document = parse_toml(text, source_name);
  } catch (const toml::parse_error& error) {
    const auto& begin = error.source().begin;
    throw InputError(fmt::format("TOML syntax error: {}", error.description()),
                     {source_name, static_cast<int>(begin.line), static_cast<int>(begin.column)});
  }
  for (const auto& override : overrides) apply_override(document, override);
  return Validator(document, source_name, base_dir.empty() ? "." : base_dir).run();
}

Scenario load_scenario(const std::string& path, const std::vector<Override>& overrides) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError(fmt::format("cannot read scenario '{}': Is a directory", path));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(fmt::format("cannot read scenario '{}': {}", path, std::strerror(errno)));
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) {
    throw InputError(fmt::format("cannot read scenario '{}': {}", path, std::strerror(errno)));
  }
  const std::string base_dir = std::filesystem::path(path).parent_path().string();
  return parse_scenario(text.str(), path, base_dir, overrides);
}

}  // namespace macromd
