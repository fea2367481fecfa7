#include "macromd/io/import_resolution.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "macromd/core/error.hpp"
#include "macromd/io/extxyz.hpp"
#include "macromd/scenario/parse.hpp"

namespace macromd {
namespace {

constexpr const char* kAxis[3] = {"x", "y", "z"};

struct FileBox {
  std::array<double, 3> lo{}, hi{};
};

FileBox box_of_extxyz(const ImportSpec& import) {
  const std::vector<XyzFrame> frames = read_extxyz(import.resolved_file);
  if (frames.empty() || !frames.front().has_lattice)
    throw InputError(
        fmt::format("{}: the file gives no Lattice, so it has no box to take", import.file),
        import.origin.of("file"), "write [box] lo and hi instead of from");
  const XyzFrame& f = frames.front();
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      if (a != b && f.lattice[3 * a + b] != 0.0)
        throw InputError(
            fmt::format("{}: the Lattice is not orthogonal; macromd boxes are", import.file),
            import.origin.of("file"));
  FileBox box;
  if (const auto it = f.info.find("Origin"); it != f.info.end()) {
    std::istringstream in(it->second);
    for (double& x : box.lo) in >> x;
  }
  for (int d = 0; d < 3; ++d) box.hi[d] = box.lo[d] + f.lattice[4 * d];
  return box;
}

const BodySection& body_named(const Scenario& s, const std::string& name) {
  for (const BodySection& b : s.bodies)
    if (b.name == name) return b;
  std::string names;
  for (const BodySection& b : s.bodies)
    if (b.import) names += (names.empty() ? "" : ", ") + b.name;
  throw InputError(fmt::format("box.from: there is no body '{}'", name), s.box.origin.of("from"),
                   names.empty() ? "no body is imported" : "imported bodies: " + names);
}

void box_from_body(Scenario& s, const std::map<std::string, LammpsData>& files) {
  BoxSection& box = s.box;
  const BodySection& body = body_named(s, box.from);
  if (!body.import)
    throw InputError(fmt::format("box.from: body '{}' is not imported, so it has no file to take "
                                 "the box from",
                                 body.name),
                     box.origin.of("from"));
  FileBox file;
  if (body.import->format == "lammps-data") {
    const LammpsData& data = files.at(body.import->resolved_file);
    file.lo = data.lo;
    file.hi = data.hi;
  } else {
    file = box_of_extxyz(*body.import);
  }
  const int dim = s.simulation.dimension;
  if (box.hi.empty()) {
    box.lo.assign(file.lo.begin(), file.lo.begin() + dim);
    box.hi.assign(file.hi.begin(), file.hi.begin() + dim);
    return;
  }
  for (int d = 0; d < dim; ++d) {
    const bool periodic = box.boundary[d] == "periodic";
    const bool same = box.lo[d] == file.lo[d] && box.hi[d] == file.hi[d];
    const bool holds = box.lo[d] <= file.lo[d] && box.hi[d] >= file.hi[d];
    if (periodic ? same : holds) continue;
    throw InputError(
        fmt::format("box spans [{}, {}] along {}, but {} (body '{}') has [{:.17g}, {:.17g}]{}",
                    box.lo[d], box.hi[d], kAxis[d], body.import->file, body.name, file.lo[d],
                    file.hi[d],
                    periodic ? ": a periodic box must be the file's exactly"
                             : ": the box must hold the file's"),
        box.origin.of("hi"), "leave out lo and hi to take the file's box");
  }
}

void apply_masses(Scenario& s, const std::map<std::string, LammpsData>& files) {
  // species -> (mass, where it was set) for masses = "file", so that two types disagreeing on
  // one species are refused.
  std::map<int, std::pair<double, std::string>> set_by_file;
  for (const BodySection& body : s.bodies) {
    if (!body.import || body.import->format != "lammps-data") continue;
    const ImportSpec& import = *body.import;
    const LammpsData& data = files.at(import.resolved_file);
    std::vector<char> used(static_cast<std::size_t>(data.n_types), 0);
    for (const LammpsAtom& a : data.atoms)
      if (import_selects(import, a)) used[static_cast<std::size_t>(a.type - 1)] = 1;
    for (int t = 1; t <= data.n_types; ++t) {
      const double mass = data.masses[static_cast<std::size_t>(t - 1)];
      const int species = species_of_type(s, import, t);
      if (!used[static_cast<std::size_t>(t - 1)] || mass <= 0.0 || species < 0) continue;
      SpeciesSection& sp = s.species[static_cast<std::size_t>(species)];
      const std::string line =
          fmt::format("{}:{}", import.file, data.mass_lines[static_cast<std::size_t>(t - 1)]);
      if (import.masses == "file") {
        const auto [it, first] = set_by_file.try_emplace(species, mass, line);
        if (!first && it->second.first != mass)
          throw InputError(fmt::format("import.masses = \"file\": {} gives species '{}' mass {}, "
                                       "but {} gave it {}",
                                       line, sp.name, mass, it->second.second, it->second.first),
                           import.origin.of("masses"),
                           "map the types to different species with species_map");
        sp.mass = mass;
      } else if (mass != sp.mass) {
        s.warnings.push_back(fmt::format(
            "{}: warning: type {} has mass {} in the file, but species '{}' (body '{}') weighs "
            "{}, which is what the run uses",
            line, t, mass, sp.name, body.name, sp.mass));
      }
    }
  }
}

// Linked in wherever models are built (setup/build_model uses import_selects), so every
// program that loads scenarios to run them resolves their imports.
[[maybe_unused]] const bool kRegistered = (set_import_resolver(&resolve_imports), true);

}  // namespace

bool import_selects(const ImportSpec& import, const LammpsAtom& atom) {
  if (!import.types.empty() &&
      std::find(import.types.begin(), import.types.end(), atom.type) == import.types.end())
    return false;
  if (import.ids.empty()) return true;
  return std::any_of(import.ids.begin(), import.ids.end(), [&](const auto& range) {
    return atom.id >= range.first && atom.id <= range.second;
  });
}

int species_of_type(const Scenario& scenario, const ImportSpec& import, int type) {
  const std::string label = std::to_string(type);
  const auto find = [&](const std::string& name) {
    for (std::size_t i = 0; i < scenario.species.size(); ++i)
      if (scenario.species[i].name == name) return static_cast<int>(i);
    return -1;
  };
  if (const auto it = import.species_map.find(label); it != import.species_map.end())
    return find(it->second);
  if (const int s = find(label); s >= 0) return s;
  if (type >= 1 && type <= static_cast<int>(scenario.species.size())) return type - 1;
  return -1;
}

void resolve_imports(Scenario& scenario) {
  // Each LAMMPS data file is read once here, whichever bodies share it.
  std::map<std::string, LammpsData> files;
  for (const BodySection& body : scenario.bodies)
    if (body.import && body.import->format == "lammps-data" &&
        !files.contains(body.import->resolved_file))
      files.emplace(body.import->resolved_file, read_lammps_data(body.import->resolved_file));
  if (!scenario.box.from.empty()) box_from_body(scenario, files);
  apply_masses(scenario, files);
}

}  // namespace macromd
