#pragma once
// A scenario: the typed, validated content of a scenario file (docs/scenario.md). Every value
// is in reduced units and every table remembers where it was written, so that errors found
// later (a body outside the box, say) still point at `file:line:column`.
//
// Dimension-free on purpose: vectors are std::vector<double> of length `dimension`, checked by
// the parser; the engine's compile-time D is chosen from `simulation.dimension` at the top.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "macromd/core/error.hpp"
#include "macromd/core/origin.hpp"
#include "macromd/scene/shape_spec.hpp"

namespace macromd {

struct SimulationSection {
  std::string name = "macromd";
  int dimension = 2;
  std::uint64_t seed = 1;
  double timestep = 0.005;
  double skin = 0.3;
  double cutoff = 2.5;              // default cutoff of every pair, in units of that pair's sigma
  double min_start_distance = 0.5;  // in sigma of the pair
  bool allow_close_start = false;
  // Every starting position moved by a random amount in [-perturb, perturb] per axis (sigma;
  // scene/perturb.hpp): the paper's "same run on another machine" (Fig. 3). 0: none.
  double perturb = 0.0;
  Origin origin;
};

struct StageSection {
  std::string name;
  std::int64_t steps = 0;      // from `steps`, or from `time` / timestep rounded to nearest
  std::optional<double> time;  // as written, when the stage was given as a time
  bool tools_move = true;      // kinematic tools move (else they hold still) in this stage
  // Velocity-rescaling thermostat for preparation stages: every `thermostat_every` steps the
  // free particles are rescaled to `thermostat_temperature`. Disabled when every == 0.
  double thermostat_temperature = 0.0;
  std::int64_t thermostat_every = 0;
  // The free bodies it acts on (their own centre of mass removed as a whole); empty: every
  // free body. A projectile waiting for its shot is left out this way.
  std::vector<std::string> thermostat_bodies;
  // thermostat.type: "rescale" (the above) or "langevin" (integrate/langevin.hpp), which acts
  // every step with friction time `thermostat_damping` (tau). Empty: no thermostat.
  std::string thermostat_type;
  double thermostat_damping = 0.0;
  Origin origin;
};

struct BoxSection {
  std::vector<double> lo, hi;
  // `from`: the imported body whose file gave lo and hi (io/import_resolution.hpp); lo/hi
  // hold the file's bounds after loading. Empty: lo and hi as written.
  std::string from;
  std::vector<std::string> boundary;  // per axis: periodic, reflecting, open
  Origin origin;
};

struct SpeciesSection {
  std::string name;
  double mass = 1.0;
  double epsilon = 1.0;
  double sigma = 1.0;
  Origin origin;
};

// A [[pair]] table (scenario/pair_section.cpp reads it, force/potentials.hpp resolves it).
struct PairSection {
  std::string a, b;                                        // species names
  std::string potential = "lj";                            // a name of force/potentials.hpp
  std::vector<std::pair<std::string, double>> parameters;  // as written, in schema order
  bool allow_short_cutoff = false;  // a cutoff inside the repulsive core is meant
  Origin origin;

  // The parameter `key` as written; unset = the potential's default.
  [[nodiscard]] std::optional<double> value(std::string_view key) const {
    for (const auto& [name, v] : parameters)
      if (name == key) return v;
    return std::nullopt;
  }
};

// One bond type of an imported file's Bonds (import.bond_types); unset values come from the
// file's Bond Coeffs.
struct BondTypeSpec {
  std::optional<double> stiffness;    // k, epsilon / sigma^2 (E = 1/2 k (r - r0)^2)
  std::optional<double> rest_length;  // r0, sigma
  double damping = 0.0;               // c, m / tau
  std::optional<double> break_strain;
  bool exclude_lj = true;  // LAMMPS special_bonds lj 0 1 1
  Origin origin;
};

// An initial configuration read from a file instead of filling a shape.
struct ImportSpec {
  std::string format;         // lammps-data, extxyz
  std::string file;           // as written (relative to the scenario file's folder)
  std::string resolved_file;  // absolute path
  // File type (LAMMPS) or species label (extxyz) -> species name. Empty: same names, or
  // type N -> the N-th species.
  std::map<std::string, std::string> species_map;
  bool velocities = true;  // take velocities from the file when it has them
  // Which atoms form the body (LAMMPS data only): of these types (empty: every type) and with
  // ids in these inclusive ranges (empty: every id), so one file can feed several bodies.
  std::vector<int> types;
  std::vector<std::pair<std::int64_t, std::int64_t>> ids;
  // "species": particles weigh their species' mass (the file's Masses only warn when they
  // differ); "file": the file's mass of each type becomes its species' mass.
  std::string masses = "species";
  // LAMMPS data only: springs of the file's Bonds, per bond type ("1", "2", ...); a type left out
  // takes k = 2 K and r0 from the file's Bond Coeffs (LAMMPS's E = K (r - r0)^2).
  std::map<int, BondTypeSpec> bond_types;
  // Keep the file's atom ids as particle ids (else 1, 2, ... in body order).
  bool keep_ids = false;
  // Start from the unwrapped positions x + image * box length (image flags then 0).
  bool unwrap = false;
  Origin origin;
};

// Springs between a body's nearest neighbours (scene/bonds.hpp, force/bond_force.hpp).
struct BondSpec {
  double factor = 1.2;                 // bond pairs closer than factor x the body's spacing
  double stiffness = 0.0;              // k, epsilon / sigma^2 (required)
  double damping = 0.0;                // c, m / tau, on the relative velocity along the bond
  std::optional<double> break_strain;  // (r - r0) / r0 beyond which a bond breaks; unset: never
  bool exclude_lj = true;              // bonded partners do not also interact by Lennard-Jones
  // Earlier bodies this one is also bonded to, particle to particle within the same reach (a
  // parachute's lines to its canopy).
  std::vector<std::string> join;
  Origin origin;
};

struct BodySection {
  std::string name;
  std::string species;  // for shape bodies (imports take species from the file)
  std::optional<ShapeSpec> shape;
  std::optional<LatticeSpec> lattice;
  std::optional<ImportSpec> import;
  std::vector<double> velocity;  // initial velocity (free) or prescribed velocity (tool)
  double temperature = 0.0;      // Maxwell-Boltzmann, zero net momentum, added to velocity
  std::string role = "free";     // free, fixed, tool
  double start = 0.0;            // tool: when it starts moving (simulated time)
  std::optional<double> stop;    // tool: when it stops
  // May overlap earlier bodies: its points inside them are dropped. Otherwise an overlap is an
  // error.
  bool allow_overlap = false;
  std::optional<BondSpec> bonds;
  Origin origin;
};

// The particles an external field acts on: of the listed species (empty: every species) in
// the listed bodies (empty: every free body).
struct SelectionSpec {
  std::vector<std::string> species;
  std::vector<std::string> bodies;
};

struct GravitySection {   // uniform gravity, F = m g
  std::vector<double> g;  // sigma / tau^2, one component per axis
  SelectionSpec select;
  Origin origin;
};

struct DragSection {   // viscous drag, F = -gamma v
  double gamma = 0.0;  // m / tau
  SelectionSpec select;
  Origin origin;
};

// An analytic wall (core/wall.hpp): a plane normal to `axis` at `position`.
struct WallSection {
  std::string name;
  int axis = 0;  // from "x", "y", "z"
  double position = 0.0;
  std::string side = "both";  // lo (a floor: acts above it), hi (a ceiling), both
  std::string kind;           // lj93, lj104, reflecting
  double epsilon = 1.0, sigma = 1.0;
  std::optional<double> cutoff;  // unset: simulation.cutoff * sigma
  double velocity = 0.0;         // along +axis, sigma / tau
  double start = 0.0;
  std::optional<double> stop;
  std::vector<std::string> species;  // empty: every species
  Origin origin;
};

// A one-shot deposit of kinetic energy in a region (integrate/explosion.hpp).
struct ExplosionSection {
  std::string name;
  double time = 0.0;            // applied at the first whole step at or after it, tau
  ShapeSpec region;             // the free particles inside it at that step
  std::vector<double> center;   // of a radial blast; default the centre of a disc/sphere region
  double energy = 0.0;          // added kinetic energy, epsilon
  std::string mode = "radial";  // radial, thermal
  Origin origin;
};

struct OutputSpec {    // one trajectory / field / image output
  std::string format;  // trajectory: extxyz, lammps-dump, vtu, h5md; image: png; field: csv+vti
  std::int64_t every = 0;
  std::vector<std::string> columns;  // trajectory columns, field names or colour-by quantity
  std::map<std::string, std::string> options;  // format-specific, validated by the writer
  Origin origin;
};

// [output.checkpoint] (docs/reliability.md): the state a killed run resumes from
// (`macromd resume`), written every `every` steps and every `minutes` of wall time (0: not by
// that measure), and always when a run is stopped by SIGINT or SIGTERM; the newest `keep` stay.
struct CheckpointSettings {
  std::int64_t every = 0;
  double minutes = 30.0;
  std::int64_t keep = 2;
  Origin origin;
};

struct OutputSection {
  std::int64_t thermo = 100;
  // Contacts (observe/damage.hpp): pairs closer than contact_distance pair sigma; fragments
  // adds the fragment count and the largest fragment to every thermo line.
  double contact_distance = 1.5;
  bool fragments = false;
  // Conventions of thermo.csv (observe/thermo.hpp): "per-particle" or "extensive" energies;
  // temperature and pressure with the free bodies' centre of mass "removed" or every particle
  // "kept" as LAMMPS does. Bodies with their own thermo columns.
  std::string thermo_norm = "per-particle";
  std::string thermo_com = "removed";
  std::vector<std::string> thermo_bodies;
  std::vector<OutputSpec> trajectories;
  std::vector<OutputSpec> fields;
  std::vector<OutputSpec> images;
  std::vector<OutputSpec> profiles;  // a field along a line (docs/fields.md)
  std::vector<OutputSpec> probes;    // fields at points over time (docs/fields.md)
  CheckpointSettings checkpoint;
  Origin origin;
};

// [units] (docs/units.md): what the reduced units are in SI, given directly (sigma, epsilon,
// mass) or derived from a macroscopic description of one body (core/units.hpp). Values in SI.
struct UnitsSection {
  std::optional<double> sigma, epsilon, mass;  // m, J, kg: the direct style
  std::string body;                            // macroscopic style: the body that is the object
  std::vector<double> size;                    // m: its extent along x, or along every axis
  std::optional<double> spacing;               // m: its real nearest-neighbour distance
  std::optional<double> density;               // kg/m^3
  std::optional<double> sound_speed;           // m/s, longitudinal
  std::optional<double> youngs_modulus;        // Pa
  std::optional<double> thickness;             // m, 2D only
  [[nodiscard]] bool direct() const { return sigma.has_value(); }
  Origin origin;
};

// A series the scenario declares for `macromd sweep --series` (scenario/sweep_section.hpp).
struct SweepList {
  std::string key;                  // a --set key, e.g. "body.tool.velocity"
  std::vector<std::string> values;  // TOML text of each value, e.g. "[0.0, -2.0]"
};

struct SweepSection {
  std::string name;
  std::vector<SweepList> sets;  // in the order written; all of the same length >= 2
  std::vector<double> x;        // empty, or one per run
  std::string x_label;
  // Thermo columns compared over time between successive runs (curves.csv, curves.png), each
  // run's values divided by its `curve_divisor` (e.g. the side scale, for a force on a tool
  // whose width grows with the system); empty divisor: 1.
  std::vector<std::string> curves;
  std::vector<double> curve_divisor;
  // Each run's time divided by its entry before the comparison (e.g. the side scale, when the
  // same process takes longer in a larger system); empty: 1.
  std::vector<double> curve_time_divisor;
  // One value per run from its thermo.csv ("column" its last value, "min:column" /
  // "max:column" its extremes), drawn against x in plot.png and added to summary.csv.
  std::vector<std::string> plot;
  std::string plot_label;  // the plot's y axis; empty: the entry
  Origin origin;
};

struct Scenario {
  std::string file;  // path of the scenario file as given
  SimulationSection simulation;
  std::vector<StageSection> stages;  // at least one
  BoxSection box;
  std::vector<SpeciesSection> species;  // at least one
  std::vector<PairSection> pairs;
  std::vector<BodySection> bodies;  // at least one
  std::vector<GravitySection> gravity;
  std::vector<DragSection> drag;
  std::vector<WallSection> walls;
  std::vector<ExplosionSection> explosions;
  OutputSection output;
  std::optional<UnitsSection> units;
  std::vector<SweepSection> sweeps;  // [[sweep]]: used by `macromd sweep --series` only
  // Things worth saying that are not errors (a data file's masses that differ from the
  // species'), as `file:line: warning: ...`; the command line prints them once.
  std::vector<std::string> warnings;

  [[nodiscard]] std::int64_t total_steps() const {
    std::int64_t n = 0;
    for (const auto& s : stages) n += s.steps;
    return n;
  }
};

}  // namespace macromd
