#include "macromd/app/field_settings.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>

#include "macromd/analysis/field_accumulator.hpp"
#include "macromd/render/colormap.hpp"
#include "macromd/scenario/output_options.hpp"
#include "macromd/scenario/suggest.hpp"

namespace macromd {
namespace {

using Names = std::vector<std::string>;
const Names kFieldGroups = {"all",      "number_density", "mass_density", "fractions",
                            "velocity", "temperature",    "pressure",     "pe_density"};
const Names kAxes = {"x", "y", "z"};
constexpr double kMinCellInSigma = 0.1;
constexpr double kMaxCells = 2e7;

bool contains(const Names& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

bool is_safe_name(const std::string& name) {
  if (name.empty() || name == "." || name == "..") return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-';
  });
}

Names species_names(const Scenario& s) {
  Names out;
  for (const auto& sp : s.species) out.push_back(sp.name);
  return out;
}

double smallest_sigma(const Scenario& s) {
  double sigma = s.species.front().sigma;
  for (const auto& sp : s.species) sigma = std::min(sigma, sp.sigma);
  for (const auto& p : s.pairs)
    if (const auto s = p.value("sigma")) sigma = std::min(sigma, *s);
  return sigma;
}

// The options every windowed output has: name, samples, min_samples, fields. `every` was
// checked by the parser; a window must fit in the run, or nothing would ever be written.
struct Common {
  std::string name;
  std::int64_t samples = 1, min_samples = 1;
  FieldSelection fields;
};

Common read_common(OutputOptions& o, const OutputSpec& spec, const Scenario& scenario,
                   const std::string& default_name) {
  Common c;
  c.name = o.string("name").value_or(default_name);
  o.check(is_safe_name(c.name), "name", fmt::format("'{}' is not a safe directory name", c.name),
          "use letters, digits, '.', '_' and '-'");
  c.samples = o.integer("samples").value_or(1);
  o.check(c.samples > 0, "samples",
          fmt::format("must be > 0, got {}: an empty averaging window", c.samples));
  c.min_samples = o.integer("min_samples").value_or(1);
  o.check(c.min_samples >= 1, "min_samples", fmt::format("must be >= 1, got {}", c.min_samples));
  const std::int64_t span = spec.every * c.samples;
  o.check(span <= scenario.total_steps(), "samples",
          fmt::format("a window of {} snapshots every {} steps spans {} steps, longer than the "
                      "run ({} steps): no window would ever be complete",
                      c.samples, spec.every, span, scenario.total_steps()),
          "sample more often, or average fewer snapshots");

  const Names groups = o.strings("fields").value_or(Names{"all"});
  o.check(!groups.empty(), "fields", "must list at least one field",
          fmt::format("known fields: {}", join(kFieldGroups)));
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const std::string& g = groups[i];
    if (!contains(kFieldGroups, g))
      o.fail(
          "fields", fmt::format("unknown field '{}'", g),
          suggestion_hint(g, kFieldGroups, "known fields") +
              (closest_match(g, kFieldGroups) ? fmt::format(" known fields: {}", join(kFieldGroups))
                                              : ""));
    if (std::find(groups.begin(), groups.begin() + static_cast<std::ptrdiff_t>(i), g) !=
        groups.begin() + static_cast<std::ptrdiff_t>(i))
      o.fail("fields", fmt::format("'{}' is listed twice", g));
  }
  if (!contains(groups, "all")) {
    FieldSelection& f = c.fields;
    f.number_density = contains(groups, "number_density");
    f.mass_density = contains(groups, "mass_density");
    f.fractions = contains(groups, "fractions");
    f.velocity = contains(groups, "velocity");
    f.temperature = contains(groups, "temperature");
    f.pressure = contains(groups, "pressure");
    f.pe_density = contains(groups, "pe_density");
  }
  return c;
}

void allow_only(const OutputOptions& o, const OutputSpec& spec, const Names& known) {
  for (const auto& [key, text] : spec.options)
    if (!contains(known, key))
      o.fail(key, "unknown option", suggestion_hint(key, known, "known options"));
}

// A point given in the scenario: inside the box (faces included).
void check_inside(const OutputOptions& o, const std::string& key, const std::vector<double>& r,
                  const Scenario& s) {
  for (std::size_t a = 0; a < r.size(); ++a)
    if (r[a] < s.box.lo[a] || r[a] > s.box.hi[a])
      o.fail(key, fmt::format("{} = {} is outside the box [{}, {}]", kAxes[a], r[a], s.box.lo[a],
                              s.box.hi[a]));
}

// "output.field 'maps'": the kind and the name as written (its TOML text unquoted).
std::string label_of(const OutputSpec& spec, std::string_view kind, std::string_view fallback) {
  const auto it = spec.options.find("name");
  std::string name = it != spec.options.end() ? it->second : std::string(fallback);
  if (name.size() >= 2 && (name.front() == '"' || name.front() == '\'') &&
      name.back() == name.front())
    name = name.substr(1, name.size() - 2);
  return fmt::format("output.{} '{}'", kind, name);
}

}  // namespace

const std::vector<std::string>& known_field_groups() { return kFieldGroups; }

FieldOutputSettings read_field_settings(const OutputSpec& spec, const Scenario& scenario) {
  const int dim = scenario.simulation.dimension;
  OutputOptions o(spec, label_of(spec, "field", "fields"));
  allow_only(o, spec,
             {"name", "samples", "min_samples", "fields", "cell_size", "images", "arrows",
              "colormap", "size", "slice_axis", "slice_position", "range", "outline"});
  FieldOutputSettings out;
  const Common c = read_common(o, spec, scenario, "fields");
  out.name = c.name;
  FieldAveragerSettings& a = out.averager;
  a.every = spec.every;
  a.samples = c.samples;
  a.min_samples = c.min_samples;
  a.fields = c.fields;

  a.cell_size.assign(static_cast<std::size_t>(dim), 2.0);
  if (const toml::node* n = o.node("cell_size")) {
    if (n->is_array())
      a.cell_size = *o.numbers("cell_size", static_cast<std::size_t>(dim));
    else
      a.cell_size.assign(static_cast<std::size_t>(dim), *o.number("cell_size"));
  }
  const double smallest = kMinCellInSigma * smallest_sigma(scenario);
  for (int d = 0; d < dim; ++d) {
    const double h = a.cell_size[d];
    const double length = scenario.box.hi[d] - scenario.box.lo[d];
    o.check(h >= smallest, "cell_size",
            fmt::format("{} along {} is smaller than a tenth of the smallest sigma ({})", h,
                        kAxes[d], smallest),
            "cells that small hold almost no particles: use cells of a few sigma");
    o.check(h <= length, "cell_size",
            fmt::format("{} along {} is larger than the box ({})", h, kAxes[d], length),
            fmt::format("at most {} along {}", length, kAxes[d]));
  }

  // Each cell costs about 100 bytes of sums per output (and a row in every file).
  double cells = 1.0;
  for (int d = 0; d < dim; ++d)
    cells *= std::max(1.0, std::round((scenario.box.hi[d] - scenario.box.lo[d]) / a.cell_size[d]));
  o.check(cells <= kMaxCells, "cell_size",
          fmt::format("makes {:.3g} cells, more than {:.3g}", cells, kMaxCells),
          "use larger cells");

  FieldMapSettings& m = out.maps;
  Names columns = field_column_names(dim, a.fields, species_names(scenario));
  columns.insert(columns.begin(), "samples");
  if (a.fields.velocity) columns.push_back("speed");
  m.images = o.strings("images").value_or(Names{});
  for (const auto& image : m.images)
    if (!contains(columns, image))
      o.fail("images", fmt::format("'{}' is not a field this output writes", image),
             fmt::format("it writes: {}", join(columns)));
  m.arrows = o.boolean("arrows").value_or(false);
  o.check(!m.arrows || a.fields.velocity, "arrows",
          "velocity arrows need the velocity field: add \"velocity\" to fields");
  o.check(!m.arrows || !m.images.empty(), "arrows", "arrows are drawn over images: list some");
  if (const auto map = o.string("colormap")) {
    if (!Colormap::named(*map)) {
      const Names names(Colormap::names().begin(), Colormap::names().end());
      o.fail("colormap", fmt::format("unknown colormap '{}'", *map),
             suggestion_hint(*map, names, "expected one of"));
    }
    m.colormap = *map;
  }
  if (o.has("range")) {
    const auto range = *o.numbers("range", 2);
    o.check(range[0] < range[1], "range",
            fmt::format("expected [min, max] with min < max, got [{}, {}]", range[0], range[1]));
    m.range = std::array<double, 2>{range[0], range[1]};
  }
  a.outline = o.strings("outline").value_or(Names{});
  for (const auto& body : a.outline) {
    Names bodies;
    for (const auto& b : scenario.bodies) bodies.push_back(b.name);
    if (!contains(bodies, body))
      o.fail("outline", fmt::format("no body named '{}'", body),
             suggestion_hint(body, bodies, "bodies:"));
  }
  o.check(a.outline.empty() || !m.images.empty(), "outline",
          "outlines are drawn over images: list some");
  o.check(a.outline.empty() || dim == 2, "outline", "applies to 2D runs only; this one is 3D");
  if (o.has("size")) {
    const auto size = *o.numbers("size", 2);
    for (int k = 0; k < 2; ++k) {
      o.check(
          size[k] == std::floor(size[k]) && size[k] >= 64 && size[k] <= 8192, "size",
          fmt::format("expected [width, height], whole pixels in 64 ... 8192, got {}", size[k]));
      m.size[k] = static_cast<int>(size[k]);
    }
  }
  if (dim == 2) {
    for (const char* key : {"slice_axis", "slice_position"})
      o.check(!o.has(key), key, "applies to 3D runs only; this one is 2D");
  } else {
    if (const auto axis = o.string("slice_axis")) {
      const auto it = std::find(kAxes.begin(), kAxes.end(), *axis);
      if (it == kAxes.end())
        o.fail("slice_axis", fmt::format("unknown axis '{}'", *axis), "expected x, y or z");
      m.slice_axis = static_cast<int>(it - kAxes.begin());
    }
    if (const auto at = o.number("slice_position")) {
      const int ax = m.slice_axis;
      o.check(*at >= scenario.box.lo[ax] && *at <= scenario.box.hi[ax], "slice_position",
              fmt::format("{} is outside the box along {} [{}, {}]", *at, kAxes[ax],
                          scenario.box.lo[ax], scenario.box.hi[ax]));
      m.slice_position = *at;
    }
  }
  return out;
}

ProfileSettings read_profile_settings(const OutputSpec& spec, const Scenario& scenario) {
  const auto dim = static_cast<std::size_t>(scenario.simulation.dimension);
  OutputOptions o(spec, label_of(spec, "profile", "profile"));
  allow_only(o, spec,
             {"name", "samples", "min_samples", "fields", "start", "end", "bins", "width"});
  ProfileSettings out;
  const Common c = read_common(o, spec, scenario, "profile");
  out.name = c.name;
  out.every = spec.every;
  out.samples = c.samples;
  out.min_samples = c.min_samples;
  out.fields = c.fields;
  for (const char* key : {"start", "end", "bins", "width"})
    o.check(o.has(key), key, "missing required option");
  out.start = *o.numbers("start", dim);
  out.end = *o.numbers("end", dim);
  check_inside(o, "start", out.start, scenario);
  check_inside(o, "end", out.end, scenario);
  double length2 = 0.0;
  for (std::size_t a = 0; a < dim; ++a) length2 += std::pow(out.end[a] - out.start[a], 2);
  o.check(length2 > 0.0, "end", "the line has zero length: end equals start");
  out.bins = *o.integer("bins");
  o.check(out.bins > 0, "bins", fmt::format("must be > 0, got {}", out.bins));
  out.width = *o.number("width");
  o.check(out.width > 0.0, "width", fmt::format("must be > 0, got {}", out.width));
  return out;
}

ProbeSettings read_probe_settings(const OutputSpec& spec, const Scenario& scenario) {
  const auto dim = static_cast<std::size_t>(scenario.simulation.dimension);
  OutputOptions o(spec, label_of(spec, "probe", "probe"));
  allow_only(o, spec, {"name", "samples", "min_samples", "fields", "points", "radius"});
  ProbeSettings out;
  const Common c = read_common(o, spec, scenario, "probe");
  out.name = c.name;
  out.every = spec.every;
  out.samples = c.samples;
  out.min_samples = c.min_samples;
  out.fields = c.fields;
  for (const char* key : {"points", "radius"}) o.check(o.has(key), key, "missing required option");
  out.points = *o.points("points", dim);
  o.check(!out.points.empty(), "points", "must list at least one point");
  out.radius = *o.number("radius");
  o.check(out.radius > 0.0, "radius", fmt::format("must be > 0, got {}", out.radius));
  // The probe's volume is its whole disc or ball: it must not stick out of the box.
  for (const auto& p : out.points)
    for (std::size_t a = 0; a < dim; ++a)
      o.check(p[a] - out.radius >= scenario.box.lo[a] && p[a] + out.radius <= scenario.box.hi[a],
              "points",
              fmt::format("the probe at {} = {} with radius {} reaches outside the box [{}, {}]",
                          kAxes[a], p[a], out.radius, scenario.box.lo[a], scenario.box.hi[a]),
              "move it inward or make the radius smaller");
  return out;
}

}  // namespace macromd
