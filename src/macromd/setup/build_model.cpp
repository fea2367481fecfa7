#include "macromd/setup/build_model.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <unordered_map>

#include "macromd/core/error.hpp"
#include "macromd/force/bond_force.hpp"
#include "macromd/force/drag.hpp"
#include "macromd/force/gravity.hpp"
#include "macromd/force/make_pair_force.hpp"
#include "macromd/force/potentials.hpp"
#include "macromd/force/wall_force.hpp"
#include "macromd/force/wall_kinds.hpp"
#include "macromd/integrate/explosion.hpp"
#include "macromd/io/extxyz.hpp"
#include "macromd/io/import_resolution.hpp"
#include "macromd/io/lammps_data.hpp"
#include "macromd/scene/bonds.hpp"
#include "macromd/scene/fill.hpp"
#include "macromd/scene/perturb.hpp"
#include "macromd/scene/shape.hpp"
#include "macromd/scene/velocities.hpp"
#include "macromd/setup/imported_bonds.hpp"

namespace macromd {
namespace {

template <int D>
Vec<D> to_vec(const std::vector<double>& v) {
  Vec<D> r{};
  for (int d = 0; d < D && d < static_cast<int>(v.size()); ++d) r[d] = v[d];
  return r;
}

Boundary boundary_named(const std::string& name) {
  if (name == "periodic") return Boundary::kPeriodic;
  if (name == "reflecting") return Boundary::kReflecting;
  return Boundary::kOpen;
}

template <int D>
Box<D> make_box(const BoxSection& box) {
  Box<D> b;
  b.lo = to_vec<D>(box.lo);
  b.hi = to_vec<D>(box.hi);
  for (int d = 0; d < D; ++d) b.boundary[d] = boundary_named(box.boundary[d]);
  return b;
}

}  // namespace

PairTable make_pair_table(const Scenario& scenario) {
  std::vector<Species> species;
  for (const SpeciesSection& s : scenario.species)
    species.push_back(Species{s.name, s.mass, s.epsilon, s.sigma});
  PairTable table(species, scenario.simulation.cutoff);
  for (const PairSection& p : scenario.pairs) {
    const int a = table.find(p.a), b = table.find(p.b);
    try {
      // The parser has resolved these once already; only a Scenario made in code can fail here.
      table.set(a, b,
                resolve_pair(p.potential, p.parameters, table(a, b), scenario.simulation.cutoff,
                             p.allow_short_cutoff));
    } catch (const ParameterError& e) {
      throw InputError(fmt::format("pair ({}, {}).{}: {}", p.a, p.b, e.key, e.what()),
                       p.origin.of(e.key), e.hint);
    }
  }
  return table;
}

namespace {

template <int D>
Group<D> make_group(const BodySection& body) {
  Group<D> g;
  g.name = body.name;
  if (body.role == "fixed") {
    g.motion = Motion::kFixed;
  } else if (body.role == "tool") {
    g.motion = Motion::kKinematic;
    g.velocity = to_vec<D>(body.velocity);
    g.start_time = body.start;
    if (body.stop) g.stop_time = *body.stop;
  }
  return g;
}

// A particle to add: position, velocity and species, before ids are given; for an atom of a
// LAMMPS data file also its id there and its image flags.
template <int D>
struct Seed {
  Vec<D> r;
  Vec<D> v;
  int species;
  std::int64_t file_id = 0;
  std::array<int, D> image{};
};

// Each LAMMPS data file read once, however many bodies import it.
using DataFiles = std::map<std::string, LammpsData>;

const LammpsData& data_file(DataFiles& files, const ImportSpec& import) {
  auto it = files.find(import.resolved_file);
  if (it == files.end())
    it = files.emplace(import.resolved_file, read_lammps_data(import.resolved_file)).first;
  return it->second;
}

int species_for_label(const PairTable& pairs, const ImportSpec& import, const std::string& label,
                      int fallback_index) {
  const auto mapped = import.species_map.find(label);
  if (mapped != import.species_map.end()) return pairs.find(mapped->second);
  if (const int s = pairs.find(label); s >= 0) return s;
  if (fallback_index >= 0 && fallback_index < pairs.size()) return fallback_index;
  throw InputError(fmt::format("{}: the file's species '{}' is not a species of the scenario",
                               import.file, label),
                   import.origin.of("file"),
                   "map it with species_map = { \"" + label + "\" = \"NAME\" }");
}

// Atoms of a data file already taken by a body: (file, id) -> body name. Bodies that share a
// file must select disjoint atoms.
using TakenAtoms = std::map<std::pair<std::string, std::int64_t>, std::string>;

template <int D>
std::vector<Seed<D>> import_lammps(const PairTable& pairs, const BodySection& body,
                                   const LammpsData& data, TakenAtoms* taken) {
  const ImportSpec& import = *body.import;
  std::vector<Seed<D>> out;
  out.reserve(data.atoms.size());
  for (std::size_t k = 0; k < data.atoms.size(); ++k) {
    const LammpsAtom& atom = data.atoms[k];
    if (!import_selects(import, atom)) continue;
    if (taken) {
      const auto [it, fresh] = taken->try_emplace({import.resolved_file, atom.id}, body.name);
      if (!fresh)
        throw InputError(
            fmt::format("body '{}' selects atom {} of {} (line {}), which body '{}' has taken",
                        body.name, atom.id, import.file, atom.line, it->second),
            import.origin.of(import.ids.empty() ? "file" : "ids"),
            "bodies that share a file select disjoint atoms with import.ids or import.types");
    }
    Seed<D> s{};
    s.file_id = atom.id;
    for (int d = 0; d < D; ++d) {
      s.r[d] = atom.x[d];
      s.image[d] = atom.image[d];
      if (import.unwrap) {  // LAMMPS's unwrapped x + ix * Lx, Lx of the file's box
        s.r[d] = atom.x[d] + atom.image[d] * (data.hi[d] - data.lo[d]);
        s.image[d] = 0;
      }
    }
    if (D == 2 && atom.x[2] != 0.0)
      throw InputError(fmt::format("{}: atom {} has z = {}, but the scenario is 2D", import.file,
                                   atom.id, atom.x[2]),
                       import.origin.of("file"), "a 2D data file has z = 0 for every atom");
    if (import.velocities && !data.velocities.empty())
      for (int d = 0; d < D; ++d) s.v[d] = data.velocities[k][d];
    s.species = species_for_label(pairs, import, std::to_string(atom.type), atom.type - 1);
    out.push_back(s);
  }
  return out;
}

template <int D>
std::vector<Seed<D>> import_extxyz(const PairTable& pairs, const ImportSpec& import) {
  const std::vector<XyzFrame> frames = read_extxyz(import.resolved_file);
  if (frames.empty())
    throw InputError(fmt::format("{}: the file holds no frame", import.file),
                     import.origin.of("file"));
  const XyzFrame& frame = frames.front();
  const XyzColumn* pos = frame.find("pos");
  const XyzColumn* species = frame.find("species");
  const XyzColumn* velo = frame.find("velo");
  if (!pos || pos->type != 'R' || pos->width < D)
    throw InputError(fmt::format("{}: no real 'pos' column with {} components", import.file, D),
                     import.origin.of("file"));
  std::vector<Seed<D>> out(frame.n);
  for (std::size_t i = 0; i < frame.n; ++i) {
    for (int d = 0; d < D; ++d) out[i].r[d] = pos->real[i * pos->width + d];
    if (import.velocities && velo && velo->type == 'R' && velo->width >= D)
      for (int d = 0; d < D; ++d) out[i].v[d] = velo->real[i * velo->width + d];
    const std::string label =
        species && species->type == 'S' ? species->text[i] : std::string(pairs.species()[0].name);
    out[i].species = species_for_label(pairs, import, label, -1);
  }
  return out;
}

template <int D>
std::string describe(const Bounds<D>& b) {
  std::string lo, hi;
  for (int d = 0; d < D; ++d) {
    lo += fmt::format("{}{}", d ? ", " : "", b.lo[d]);
    hi += fmt::format("{}{}", d ? ", " : "", b.hi[d]);
  }
  return fmt::format("[{}] to [{}]", lo, hi);
}

// Particles of a shape body, with the body's species and zero velocity.
template <int D>
std::vector<Seed<D>> fill_body(const Scenario& scenario, const BodySection& body,
                               std::size_t body_index, const Box<D>& box, const PairTable& pairs,
                               const Shape<D>& shape) {
  const Bounds<D> box_bounds{box.lo, box.hi};
  const Bounds<D> extent = shape.bounds();
  // A bounded shape must lie in the box; an unbounded one (a half-space) is clipped by it.
  for (int d = 0; d < D; ++d) {
    const bool finite = std::isfinite(extent.lo[d]) && std::isfinite(extent.hi[d]);
    if (finite && (extent.lo[d] < box.lo[d] || extent.hi[d] > box.hi[d]))
      throw InputError(fmt::format("body '{}' extends outside the box: its shape spans {}, the "
                                   "box {}",
                                   body.name, describe(extent), describe(box_bounds)),
                       body.shape->origin.table, "move or shrink the shape, or enlarge the box");
  }
  std::array<bool, D> periodic;
  for (int d = 0; d < D; ++d) periodic[d] = box.periodic(d);
  const std::vector<Vec<D>> points = fill_shape(shape, *body.lattice, box_bounds,
                                                scenario.simulation.seed, body_index + 1, periodic);
  std::vector<Seed<D>> out;
  out.reserve(points.size());
  const int species = pairs.find(body.species);
  for (const Vec<D>& r : points) out.push_back({r, Vec<D>{}, species});
  return out;
}

// Where each body's particles are: name -> [first, last).
using BodyRanges = std::map<std::string, std::pair<std::size_t, std::size_t>>;

// The bonds of particles [first, last) of `body` (scene/bonds.hpp), and to the bodies it joins
// (all in `ranges`), checked against the box.
template <int D>
std::vector<Bond> make_bonds(const Scenario& scenario, const BodySection& body,
                             const System<D>& system, std::size_t first, std::size_t last,
                             const BodyRanges& ranges) {
  const BondSpec& spec = *body.bonds;
  const SourcePosition where = spec.origin.of("factor");
  const double spacing = nearest_neighbour_spacing(system.particles, first, last, system.box);
  if (!(spacing > 0.0))
    throw InputError(fmt::format("body '{}' has bonds but {}", body.name,
                                 last - first < 2 ? "a single particle"
                                                  : "its particles sit on top of each other"),
                     spec.origin.table);
  const double reach = spec.factor * spacing;
  for (int d = 0; d < D; ++d)
    if (system.box.periodic(d) && reach >= 0.5 * system.box.length(d))
      throw InputError(
          fmt::format("bonds of body '{}' reach {:.4g} (factor {} x spacing {:.4g}), not less "
                      "than half the periodic box along {} ({})",
                      body.name, reach, spec.factor, spacing, kAxisName[d],
                      0.5 * system.box.length(d)),
          where, "use a smaller factor or a larger box");
  Bond prototype;
  prototype.stiffness = spec.stiffness;
  prototype.damping = spec.damping;
  if (spec.break_strain) prototype.break_strain = *spec.break_strain;
  prototype.exclude_lj = spec.exclude_lj;
  std::vector<Bond> bonds =
      bond_neighbours(system.particles, first, last, system.box, reach, prototype);
  for (const std::string& other : spec.join) {
    const auto [other_first, other_last] = ranges.at(other);
    std::vector<Bond> across = bond_across(system.particles, first, last, other_first, other_last,
                                           system.box, reach, prototype);
    if (across.empty())
      throw InputError(fmt::format("body '{}' joins body '{}', but no particle of one is within "
                                   "{:.4g} (factor {} x spacing {:.4g}) of the other",
                                   body.name, other, reach, spec.factor, spacing),
                       spec.origin.of("join"), "move the bodies together, or raise the factor");
    bonds.insert(bonds.end(), across.begin(), across.end());
  }
  // A bond across a periodic face reaches its partner through the ghost layer, cutoff + skin
  // wide (bond_force.hpp). The body's ids are consecutive from p.id[first].
  const double layer = system.pairs.max_cutoff() + scenario.simulation.skin;
  const auto& p = system.particles;
  for (const Bond& b : bonds) {
    const std::size_t i = first + static_cast<std::size_t>(b.a - p.id[first]);
    const std::size_t j = first + static_cast<std::size_t>(b.b - p.id[first]);
    if (norm(p.position(i) - p.position(j)) > b.rest_length * (1.0 + 1e-9) &&
        b.rest_length >= layer)
      throw InputError(
          fmt::format("a bond of body '{}' crosses a periodic face and is {:.4g} long, not "
                      "shorter than the ghost layer (largest cutoff + skin = {:.4g})",
                      body.name, b.rest_length, layer),
          where, "use a smaller factor, or a larger skin");
  }
  return bonds;
}

// An imported bond that crosses a periodic face reaches its partner through the ghost layer
// (cutoff + skin wide, force/bond_force.hpp), so it must be shorter than that layer.
template <int D>
void check_imported_bonds(const Scenario& scenario, const System<D>& system,
                          const std::vector<Bond>& bonds) {
  const auto& p = system.particles;
  std::unordered_map<std::int64_t, std::size_t> index;
  for (std::size_t i = 0; i < p.n_local(); ++i) index.emplace(p.id[i], i);
  const double layer = system.pairs.max_cutoff() + scenario.simulation.skin;
  for (const Bond& b : bonds) {
    const std::size_t i = index.at(b.a), j = index.at(b.b);
    Vec<D> r = p.position(i) - p.position(j);
    const double direct = norm(r);
    for (int d = 0; d < D; ++d)
      if (system.box.periodic(d))
        r[d] -= system.box.length(d) * std::round(r[d] / system.box.length(d));
    const double nearest = norm(r);
    if (nearest < direct && nearest >= layer)
      throw InputError(
          fmt::format("the bond between particles {} and {} crosses a periodic face and is "
                      "{:.4g} long, not shorter than the ghost layer (largest cutoff + skin = "
                      "{:.4g})",
                      b.a, b.b, nearest, layer),
          scenario.simulation.origin.of("skin"), "use a larger skin or a longer cutoff");
  }
}

Selection make_selection(const SelectionSpec& spec, const Scenario& scenario,
                         const PairTable& pairs) {
  Selection s;
  for (const std::string& name : spec.species) s.species.push_back(pairs.find(name));
  for (const std::string& name : spec.bodies)
    for (std::size_t b = 0; b < scenario.bodies.size(); ++b)
      if (scenario.bodies[b].name == name) s.groups.push_back(static_cast<int>(b));
  return s;
}

Wall make_wall(const WallSection& w, const Scenario& scenario, const PairTable& pairs) {
  Wall wall;
  wall.name = w.name;
  wall.axis = w.axis;
  wall.position = w.position;
  wall.side = w.side == "lo" ? WallSide::kLo : w.side == "hi" ? WallSide::kHi : WallSide::kBoth;
  wall.law = find_wall_kind(w.kind)->law;  // the parser took only registered kinds
  wall.epsilon = w.epsilon;
  wall.sigma = w.sigma;
  wall.cutoff = w.cutoff.value_or(scenario.simulation.cutoff * w.sigma);
  wall.velocity = w.velocity;
  wall.start_time = w.start;
  if (w.stop) wall.stop_time = *w.stop;
  if (!w.species.empty()) {
    wall.species.assign(static_cast<std::size_t>(pairs.size()), 0);
    for (const std::string& name : w.species) wall.species[pairs.find(name)] = 1;
  }
  return wall;
}

// Free particles must start on the side of a one-sided wall that it acts on (a particle on the
// other side would never feel it), and away from a soft wall's singular core.
template <int D>
void check_wall_start(const WallSection& spec, const Wall& wall, const System<D>& system,
                      const SimulationSection& sim) {
  const auto& p = system.particles;
  const bool singular = find_wall_kind(spec.kind)->singular;
  for (std::size_t i = 0; i < p.n_local(); ++i) {
    if (system.groups[p.group[i]].motion != Motion::kFree || !wall.acts_on(p.species[i])) continue;
    const double d = p.x[wall.axis][i] - wall.position;
    const bool wrong =
        (wall.side == WallSide::kLo && d < 0.0) || (wall.side == WallSide::kHi && d > 0.0);
    const std::string axis = kAxisName[wall.axis];
    if (wrong)
      throw InputError(
          fmt::format("wall '{}': particle {} of body '{}' starts at {} = {}, on the side of the "
                      "wall it does not act on (side = \"{}\" acts on particles {} {} = {})",
                      wall.name, p.id[i], system.groups[p.group[i]].name, axis, p.x[wall.axis][i],
                      spec.side, spec.side == "lo" ? "above" : "below", axis, wall.position),
          spec.origin.of("position"), "move the wall, or give it side = \"both\"");
    const double limit = sim.min_start_distance * wall.sigma;
    if (singular && !sim.allow_close_start && std::abs(d) < limit)
      throw InputError(
          fmt::format("wall '{}': particle {} of body '{}' starts {:.4g} from the wall, closer "
                      "than {} sigma ({:.4g}): the wall would throw it away",
                      wall.name, p.id[i], system.groups[p.group[i]].name, std::abs(d),
                      sim.min_start_distance, limit),
          spec.origin.of("position"), "move the wall or the body");
  }
}

// The explosion of a scenario table, refused when its region holds no free particle at the
// start (a blast that would find nothing to push is a mistake in the file).
template <int D>
Explosion<D> make_explosion(const ExplosionSection& e, int index, const System<D>& system,
                            const SimulationSection& sim) {
  Explosion<D> blast;
  blast.name = e.name;
  blast.time = e.time;
  blast.region = make_shape<D>(e.region);
  blast.center = to_vec<D>(e.center);
  blast.energy = e.energy;
  blast.mode = e.mode == "thermal" ? ExplosionMode::kThermal : ExplosionMode::kRadial;
  blast.index = index;
  const std::size_t members = explosion_members(system, blast).size();
  const std::size_t needed = blast.mode == ExplosionMode::kThermal ? 2 : 1;
  if (members < needed)
    throw InputError(
        fmt::format("explosion '{}': its region holds {} free particle{} at the "
                    "start{}",
                    e.name, members, members == 1 ? "" : "s",
                    members == 0 ? ", so there is nothing to push" : "; a thermal blast needs two"),
        e.region.origin.table, "move or enlarge the region so that it covers part of a free body");
  // The blast tried on a copy of the starting state: a speed that crosses more than half the
  // neighbour skin in one step would stop the run as unstable the moment it goes off.
  System<D> trial = system;
  const auto start_velocities = trial.particles.v;
  explode(trial, blast, start_velocities, sim.seed);
  double fastest = 0.0;
  for (std::size_t i = 0; i < trial.particles.n_local(); ++i)
    fastest = std::max(fastest, norm(trial.particles.velocity(i)));
  const double limit = 0.5 * sim.skin;
  if (fastest * sim.timestep > limit)
    throw InputError(
        fmt::format("explosion '{}': energy {} gives particles speeds up to {:.4g}, which move "
                    "{:.4g} in one step of {}, more than half the neighbour skin ({}): the run "
                    "would stop as unstable",
                    e.name, e.energy, fastest, fastest * sim.timestep, sim.timestep, limit),
        e.origin.of("energy"),
        fmt::format("use a timestep below {:.3g}, a larger skin, or less energy", limit / fastest));
  return blast;
}

template <int D>
void check_timestep(const Scenario& scenario, const System<D>& system, const EngineSettings& es) {
  // The neighbour list tolerates skin/2 of motion between checks: a first step that moves a
  // particle further would miss pairs, and the run would stop at once as unstable.
  const auto& p = system.particles;
  double fastest = 0.0;
  std::int64_t fastest_id = 0;
  for (std::size_t i = 0; i < p.n_local(); ++i) {
    const Group<D>& g = system.groups[p.group[i]];
    double v2 = 0.0;
    for (int d = 0; d < D; ++d) {
      const double u = g.motion == Motion::kKinematic ? g.velocity[d] : p.v[d][i];
      v2 += u * u;
    }
    if (v2 > fastest * fastest) {
      fastest = std::sqrt(v2);
      fastest_id = p.id[i];
    }
  }
  const double limit = 0.5 * es.skin;
  if (fastest * es.dt > limit)
    throw InputError(
        fmt::format("simulation.timestep: a step of {} moves particle {} (speed {:.4g}) by "
                    "{:.4g}, more than half the neighbour skin ({})",
                    es.dt, fastest_id, fastest, fastest * es.dt, limit),
        scenario.simulation.origin.of("timestep"),
        fmt::format("use a timestep below {:.3g} or a larger skin", limit / fastest));
}

}  // namespace

template <int D>
Model<D> build_model(const Scenario& scenario) {
  Model<D> model;
  System<D>& system = model.system;
  system.box = make_box<D>(scenario.box);
  system.pairs = make_pair_table(scenario);
  system.groups.clear();

  std::vector<std::unique_ptr<Shape<D>>> shapes(scenario.bodies.size());
  std::map<std::string, int> imports_of_file;
  for (const BodySection& body : scenario.bodies)
    if (body.import) ++imports_of_file[body.import->resolved_file];
  TakenAtoms taken;
  DataFiles files;
  // With import.keep_ids, particles keep their file ids and the others are numbered after the
  // largest of them; ids_taken finds a file id that two bodies would both keep.
  std::int64_t next_id = 1;
  for (const BodySection& body : scenario.bodies)
    if (body.import && body.import->keep_ids)
      for (const LammpsAtom& a : data_file(files, *body.import).atoms)
        if (import_selects(*body.import, a)) next_id = std::max(next_id, a.id + 1);
  std::map<std::int64_t, std::string> ids_taken;
  // Per data file: file atom id -> its particle id and body, for the file's Bonds.
  std::map<std::string, std::unordered_map<std::int64_t, ImportedAtom>> imported;
  BodyRanges ranges;
  for (std::size_t b = 0; b < scenario.bodies.size(); ++b) {
    const BodySection& body = scenario.bodies[b];
    system.groups.push_back(make_group<D>(body));
    std::vector<Seed<D>> seeds;
    if (body.import) {
      const bool shared = imports_of_file[body.import->resolved_file] > 1;
      seeds = body.import->format == "lammps-data"
                  ? import_lammps<D>(system.pairs, body, data_file(files, *body.import),
                                     shared ? &taken : nullptr)
                  : import_extxyz<D>(system.pairs, *body.import);
    } else {
      shapes[b] = make_shape<D>(*body.shape);
      seeds = fill_body(scenario, body, b, system.box, system.pairs, *shapes[b]);
    }
    // Overlap with earlier shape bodies: an error, or carved out when allowed.
    std::vector<Seed<D>> kept;
    kept.reserve(seeds.size());
    for (const Seed<D>& s : seeds) {
      std::size_t inside = scenario.bodies.size();
      for (std::size_t e = 0; e < b && inside == scenario.bodies.size(); ++e)
        if (shapes[e] && shapes[e]->contains(s.r)) inside = e;
      if (inside == scenario.bodies.size()) {
        kept.push_back(s);
      } else if (!body.allow_overlap) {
        throw InputError(
            fmt::format("body '{}' overlaps body '{}'", body.name, scenario.bodies[inside].name),
            body.origin.table,
            "move one of them, or set allow_overlap = true to carve this body out "
            "of the earlier one");
      }
    }
    if (kept.empty() && body.import)
      throw InputError(fmt::format("body '{}' has no particles: {} has no atom it selects",
                                   body.name, body.import->file),
                       body.import->origin.table, "check import.types and import.ids");
    if (kept.empty())
      throw InputError(fmt::format("body '{}' has no particles (its shape misses the box, or "
                                   "its lattice is coarser than the shape)",
                                   body.name),
                       body.origin.table);

    const std::size_t first = system.particles.n_local();
    const bool keep_ids = body.import && body.import->keep_ids;
    const bool lammps = body.import && body.import->format == "lammps-data";
    for (const Seed<D>& s : kept) {
      const std::int64_t id = keep_ids ? s.file_id : next_id++;
      if (keep_ids) {
        const auto [it, fresh] = ids_taken.try_emplace(id, body.name);
        if (!fresh)
          throw InputError(fmt::format("body '{}' keeps atom id {} of {}, which body '{}' keeps "
                                       "too",
                                       body.name, id, body.import->file, it->second),
                           body.import->origin.of("keep_ids"),
                           "bodies that keep ids must import disjoint ids; set keep_ids = false "
                           "on one of them");
      }
      system.particles.add(s.r, s.v, s.species, id, static_cast<int>(b));
      for (int d = 0; d < D; ++d) system.particles.image[d].back() = s.image[d];
      if (lammps)
        imported[body.import->resolved_file][s.file_id] = ImportedAtom{id, static_cast<int>(b)};
    }
    const std::size_t last = system.particles.n_local();
    ranges[body.name] = {first, last};
    const auto in_body = [first, last](std::size_t i) { return i >= first && i < last; };

    if (body.role == "free" && body.temperature > 0.0)
      assign_temperature(system, body.temperature, scenario.simulation.seed, in_body);
    const Vec<D> drift = to_vec<D>(body.velocity);
    for (std::size_t i = first; i < last; ++i) {
      for (int d = 0; d < D; ++d) {
        double& v = system.particles.v[d][i];
        if (body.role == "fixed") v = 0.0;
        if (body.role == "tool") v = body.start <= 0.0 ? drift[d] : 0.0;
        if (body.role == "free") v += drift[d];
      }
    }
    std::size_t n_bonds = 0;
    if (body.bonds) {
      std::vector<Bond> bonds = make_bonds(scenario, body, system, first, last, ranges);
      n_bonds = bonds.size();
      system.bonds.insert(system.bonds.end(), bonds.begin(), bonds.end());
    }
    model.bodies.push_back({body.name, body.role, kept.size(), n_bonds});
  }
  // The Bonds of imported data files, once every body has its particles (a bond may join two).
  std::vector<std::size_t> file_bonds(scenario.bodies.size(), 0);
  for (const auto& [file, atoms] : imported) {
    std::vector<Bond> bonds = imported_bonds(scenario, files.at(file), atoms, file_bonds);
    check_imported_bonds(scenario, system, bonds);
    system.bonds.insert(system.bonds.end(), bonds.begin(), bonds.end());
  }
  for (std::size_t b = 0; b < scenario.bodies.size(); ++b) model.bodies[b].bonds += file_bonds[b];

  if (scenario.simulation.perturb > 0.0)
    perturb_positions(system.particles, system.box, scenario.simulation.perturb,
                      scenario.simulation.seed);

  // Pair loop (the neighbour list leaves out pairs bonded with exclude_lj), then springs, then
  // external fields. Without bonds there is no bond term at all.
  if (auto pair = make_pair_force<D>(system.pairs)) model.forces.add(std::move(pair));
  if (!system.bonds.empty()) model.forces.add(std::make_unique<BondForce<D>>(system.pairs));
  for (const GravitySection& g : scenario.gravity)
    model.forces.add(std::make_unique<Gravity<D>>(
        to_vec<D>(g.g), make_selection(g.select, scenario, system.pairs)));
  for (const DragSection& drag : scenario.drag)
    model.forces.add(
        std::make_unique<Drag<D>>(drag.gamma, make_selection(drag.select, scenario, system.pairs)));
  for (const WallSection& w : scenario.walls) {
    system.walls.push_back(make_wall(w, scenario, system.pairs));
    check_wall_start(w, system.walls.back(), system, scenario.simulation);
  }
  const bool soft_walls = std::any_of(system.walls.begin(), system.walls.end(),
                                      [](const Wall& w) { return !w.reflects(); });
  if (soft_walls) model.forces.add(std::make_unique<WallForce<D>>());
  for (std::size_t e = 0; e < scenario.explosions.size(); ++e)
    model.explosions.push_back(make_explosion<D>(scenario.explosions[e], static_cast<int>(e),
                                                 system, scenario.simulation));
  model.settings.seed = scenario.simulation.seed;
  model.settings.dt = scenario.simulation.timestep;
  model.settings.skin = scenario.simulation.skin;
  model.settings.min_start_distance = scenario.simulation.min_start_distance;
  model.settings.allow_close_start = scenario.simulation.allow_close_start;

  try {
    validate_setup(system, model.settings);
  } catch (const InputError& e) {
    // The engine names what is wrong; point at the box, whose size is usually what to change.
    throw InputError(e.what(), scenario.box.origin.of("hi"), e.hint());
  }
  check_timestep(scenario, system, model.settings);
  return model;
}

namespace {

// The first forces F(0), computed by prepare(), refused where they cannot work: not finite (an
// epsilon of 1e300 overflows at the starting distance), or so large that the first step moves a
// free particle further than the neighbour skin, whatever its velocity, so that the run would
// stop as unstable at step 1. Leap-frog's first drift is v(0) dt + F(0) dt^2 / (2 m).
template <int D>
void check_start_forces(const Simulation<D>& sim, const Scenario& scenario) {
  const System<D>& system = sim.system();
  const auto& p = system.particles;
  const double dt = sim.settings().dt, skin = sim.settings().skin;
  for (std::size_t i = 0; i < p.n_local(); ++i) {
    const Group<D>& g = system.groups[p.group[i]];
    const std::string& species = system.pairs.species()[p.species[i]].name;
    const auto at_species = [&] {
      for (const SpeciesSection& s : scenario.species)
        if (s.name == species) return s.origin.of("epsilon");
      return SourcePosition{};
    }();
    double f2 = 0.0, v2 = 0.0;
    for (int d = 0; d < D; ++d) {
      f2 += p.f[d][i] * p.f[d][i];
      v2 += p.v[d][i] * p.v[d][i];
    }
    if (!std::isfinite(f2) || (i < p.pe.size() && !std::isfinite(p.pe[i])))
      throw InputError(fmt::format("the force or energy of particle {} (species '{}', body '{}') "
                                   "at the start is not a finite number: the potential "
                                   "overflows a double at the starting distance",
                                   p.id[i], species, g.name),
                       at_species, "use a smaller epsilon, or start the particles further apart");
    if (g.motion != Motion::kFree) continue;
    const double m = system.pairs.mass(p.species[i]);
    const double drift = std::sqrt(f2) * dt * dt / (2.0 * m) - std::sqrt(v2) * dt;
    if (drift > skin)
      throw InputError(
          fmt::format("the starting force on particle {} (species '{}', body '{}'), {:.4g}, "
                      "moves it at least {:.4g} in the first step of {}, more than the "
                      "neighbour skin ({}): the run would stop as unstable at step 1",
                      p.id[i], species, g.name, std::sqrt(f2), drift, dt, skin),
          at_species, "use a smaller epsilon or timestep, or start the particles further apart");
  }
}

}  // namespace

template <int D>
void prepare_from_scenario(Simulation<D>& sim, const Scenario& scenario) {
  try {
    sim.prepare();
    check_start_forces(sim, scenario);
  } catch (const CloseStartError& e) {
    // Groups are bodies, in order: point at the later of the two bodies, the one that was
    // placed where there was no room.
    const auto& p = sim.system().particles;
    int body = 0;
    for (std::size_t i = 0; i < p.n_local(); ++i)
      if (p.id[i] == e.first || p.id[i] == e.second) body = std::max(body, p.group[i]);
    const SourcePosition where = scenario.bodies[body].origin.table;
    const std::string allow = scenario.simulation.origin.keys.count("allow_close_start")
                                  ? ""
                                  : ", or set "
                                    "simulation."
                                    "allow_close_start = "
                                    "true";
    throw InputError(e.what(), where, "space the particles further apart" + allow);
  }
}

template <int D>
std::vector<char> thermostat_groups(const System<D>& system, const StageSection& stage) {
  if (stage.thermostat_bodies.empty()) return {};
  std::vector<char> groups(system.groups.size(), 0);
  for (std::size_t g = 0; g < system.groups.size(); ++g)
    groups[g] = std::find(stage.thermostat_bodies.begin(), stage.thermostat_bodies.end(),
                          system.groups[g].name) != stage.thermostat_bodies.end();
  return groups;
}

template void prepare_from_scenario<2>(Simulation<2>&, const Scenario&);
template void prepare_from_scenario<3>(Simulation<3>&, const Scenario&);
template std::vector<char> thermostat_groups<2>(const System<2>&, const StageSection&);
template std::vector<char> thermostat_groups<3>(const System<3>&, const StageSection&);
template Model<2> build_model<2>(const Scenario&);
template Model<3> build_model<3>(const Scenario&);

}  // namespace macromd
