// The scenario schema (scenario/schema.hpp): every section and key of a scenario file, in the
// order of docs/scenario.md. One line per key: name, type, range, default, meaning; `.one_of`
// for a name from a list, `.passed_on_to` for a key the parser keeps as TOML text for the
// writer that checks it. tests/scenario/schema_docs_test.cpp holds this list and the docs'
// tables to each other.
#include "macromd/scenario/schema.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cassert>

#include "macromd/force/wall_kinds.hpp"
#include "macromd/scenario/suggest.hpp"

namespace macromd {

namespace {

constexpr const char* kRequired = "**required**";
// Who checks the keys passed on as TOML text (OutputSpec::options).
constexpr const char* kTrajectoryWriter = "io/trajectory_factory";
constexpr const char* kImageWriter = "render/snapshot_observer";
constexpr const char* kFieldSettings = "app/field_settings";

KeySpec key(std::string name, std::string type, std::string range, std::string fallback,
            std::string doc) {
  return KeySpec{std::move(name), std::move(type), std::move(range), std::move(fallback),
                 std::move(doc)};
}

std::vector<SectionSpec> make_schema() {
  // clang-format off
  return {
  {.path = "simulation", .singular = "simulation", .plural = "", .array = false, .default_names = false,
   .consumer = "setup/build_model (EngineSettings, pair cutoffs); app (the run directory name)",
   .docs = {{"docs/scenario.md", "## `[simulation]`"}},
   .keys = {
    key("name", "string", "", "\"macromd\"", "run name; also the default run directory name, so only letters, digits, `.`, `_` and `-` (not `.` or `..`)"),
    key("dimension", "integer", "", kRequired, "2 or 3"),
    key("seed", "integer", ">= 0", "1", "seed of every random number of the run (random fills, initial temperatures)"),
    key("timestep", "number", "> 0", "0.005", "integration step, tau"),
    key("skin", "number", ">= 0", "0.3", "Verlet-list skin, sigma"),
    key("cutoff", "number", "> 0", "2.5", "default pair cutoff, in units of each pair's sigma"),
    key("min_start_distance", "number", "> 0", "0.5", "closest allowed pair at the start, in units of the pair's sigma"),
    key("allow_close_start", "boolean", "", "false", "skip the `min_start_distance` check"),
    key("perturb", "number", ">= 0", "0", "move every starting position by u delta per axis, u uniform in [-1, 1) from the counter-based generator keyed by (seed, particle id), after the bodies are built (sigma)"),
   }},
  {.path = "stage", .singular = "stage", .plural = "stages", .array = true, .default_names = true,
   .consumer = "app/run_command (the stage loop)",
   .docs = {{"docs/scenario.md", "## `[[stage]]`"}},
   .keys = {
    key("name", "name", "", "\"stage1\", \"stage2\", ...", "used in progress output and by `--set stage.<name>...`"),
    key("steps", "integer", "> 0", "—", "length in steps"),
    key("time", "number", "> 0", "—", "length in tau; becomes `steps = round(time / timestep)`, at least one step"),
    key("tools_move", "boolean", "", "true", "kinematic tools move in this stage (`false`: they hold still, e.g. while a slab relaxes)"),
    key("thermostat", "table", "", "none", "a thermostat on the free particles, for preparation stages"),
   }},
  {.path = "stage.thermostat", .singular = "thermostat", .plural = "", .array = false, .default_names = false,
   .consumer = "setup/step_operations (VelocityRescale, LangevinThermostat)",
   .docs = {{"docs/scenario.md", "## `[[stage]]`", "thermostat."}},
   .keys = {
    key("type", "string", "", "\"rescale\"", "`rescale` (velocity rescaling) or `langevin`").one_of({"rescale", "langevin"}),
    key("temperature", "number", ">= 0", kRequired, "target temperature, epsilon / k_B"),
    key("every", "integer", "> 0", "10", "`rescale` only: steps between rescalings"),
    key("damping", "number", "> 0", "**required** for langevin", "`langevin` only: friction (damping) time tau_d, tau"),
    key("bodies", "array of body names", "", "every free body", "`rescale` only: only these free bodies (their common centre-of-mass motion is kept); leave out a projectile that flies while a target settles"),
   }},
  {.path = "box", .singular = "box", .plural = "", .array = false, .default_names = false,
   .consumer = "setup/build_model (Box)",
   .docs = {{"docs/scenario.md", "## `[box]`"}},
   .keys = {
    key("lo", "vector", "", "all zeros", "lower corner, sigma"),
    key("hi", "vector", "", kRequired, "upper corner, sigma; `hi > lo` on every axis"),
    key("boundary", "string, or array of dimension strings", "", "\"periodic\"", "per axis: `periodic`, `reflecting` or `open`; one string applies to every axis").one_of({"periodic", "reflecting", "open"}),
    key("from", "string (body name)", "", "none", "take `lo` and `hi` from that imported body's file (LAMMPS data box, or extxyz `Lattice` and `Origin`)"),
   }},
  {.path = "species", .singular = "species", .plural = "species", .array = true, .default_names = false,
   .consumer = "setup/build_model (PairTable)",
   .docs = {{"docs/scenario.md", "## `[[species]]`"}},
   .keys = {
    key("name", "name", "", kRequired, "referred to by bodies, pairs and imports"),
    key("mass", "number", "> 0", "1.0", "mass, m"),
    key("epsilon", "number", "> 0", "1.0", "Lennard-Jones well depth, epsilon"),
    key("sigma", "number", "> 0", "1.0", "Lennard-Jones size, sigma"),
   }},
  {.path = "pair", .singular = "pair", .plural = "pairs", .array = true, .default_names = false,
   .consumer = "setup/build_model (make_pair_table)",
   .docs = {{"docs/scenario.md", "## `[[pair]]`"}},
   .keys = {
    key("species", "array of 2 names", "", kRequired, "the two species (may be the same); each unordered pair at most once"),
    key("potential", "string", "", "\"lj\"", "the pair potential (force/potentials.hpp); each takes only its own parameters").one_of({"lj", "mie", "morse", "wca", "none"}),
    key("allow_short_cutoff", "boolean", "", "false", "accept a cutoff inside the repulsive core"),
    // The potentials' own parameters: each potential declares and checks its own (force/*.hpp).
    key("epsilon", "number", "> 0", "mixed", "lj, mie, wca: well depth, epsilon"),
    key("sigma", "number", "> 0", "mixed", "lj, mie, wca: size, sigma; without `cutoff`, the cutoff moves with it (`simulation.cutoff * sigma`)"),
    key("cutoff", "number", "> 0", "simulation.cutoff * sigma", "lj, mie, morse: cutoff distance, **absolute**, sigma"),
    key("n", "number", "> 0", kRequired, "mie: repulsive exponent (LAMMPS gammaR)"),
    key("m", "number", "> 0", kRequired, "mie: attractive exponent (LAMMPS gammaA), n > m"),
    key("d0", "number", "> 0", kRequired, "morse: well depth"),
    key("alpha", "number", "> 0", kRequired, "morse: width parameter, 1/sigma"),
    key("r0", "number", "> 0", kRequired, "morse: equilibrium distance, sigma"),
   }},
  {.path = "body", .singular = "body", .plural = "bodies", .array = true, .default_names = true,
   .consumer = "setup/build_model (groups, particles)",
   .docs = {{"docs/scenario.md", "## `[[body]]`"}},
   .keys = {
    key("name", "name", "", "\"body1\", \"body2\", ...", "group name in outputs and for `--set body.<name>...`"),
    key("species", "name", "", "**required** with shape; not allowed with import", "species of the body's particles"),
    key("shape", "table", "", "—", "region to fill (below)"),
    key("lattice", "table", "", "**required** with shape", "how to fill it (below)"),
    key("import", "table", "", "—", "read the particles from a file instead (below)"),
    key("velocity", "vector", "", "all zeros", "initial velocity (free body), or the prescribed velocity of a tool, sigma / tau"),
    key("temperature", "number", ">= 0", "0.0", "Maxwell-Boltzmann velocities with zero net momentum added to `velocity`, epsilon / k_B; free bodies only (a temperature above 0 on a fixed body or a tool is an error)"),
    key("role", "string", "", "\"free\"", "`free` (moves by Newton's equations), `fixed` (never moves) or `tool` (moves at `velocity` regardless of forces)").one_of({"free", "fixed", "tool"}),
    key("start", "number", ">= 0", "0.0", "tool only: simulated time at which it starts moving, tau"),
    key("stop", "number", "> `start`", "never", "tool only: simulated time at which it stops, tau"),
    key("allow_overlap", "boolean", "", "false", "this body may overlap earlier bodies: its points inside them are dropped (otherwise an overlap is an error)"),
    key("bonds", "table", "", "none", "harmonic springs between the body's nearest neighbours (below)"),
   }},
  {.path = "body.shape", .singular = "shape", .plural = "", .array = false, .default_names = false,
   .consumer = "scene/shape (make_shape)",
   .docs = {{"docs/scenario.md", "### `shape`"}},
   .keys = {
    key("type", "string", "", kRequired, "rectangle, box (3D), disc, sphere (3D), ring, polygon, half-space, union, difference").one_of({"rectangle", "box", "disc", "sphere", "ring", "polygon", "half-space", "union", "difference"}),
    key("lo", "vector", "", kRequired, "rectangle, box: lower corner, sigma"),
    key("hi", "vector", "> lo", kRequired, "rectangle, box: upper corner, sigma"),
    key("center", "vector", "", kRequired, "disc, sphere, ring: centre, sigma"),
    key("radius", "number", "> 0", kRequired, "disc, sphere: radius; ring: outer radius, sigma"),
    key("inner_radius", "number", ">= 0, < radius", kRequired, "ring: inner radius, sigma"),
    key("vertices", "array of [x, y]", "at least 3", kRequired, "polygon (2D): its corners in order, enclosing an area, sigma"),
    key("point", "vector", "", kRequired, "half-space: a point on its plane, sigma"),
    key("normal", "vector", "not zero", kRequired, "half-space: the outward normal; the region is (x - point) . normal <= 0"),
    key("parts", "array of shapes", "at least 1 (union), 2 (difference)", kRequired, "union, difference: the shapes combined"),
   }},
  {.path = "body.shape.parts", .singular = "part", .plural = "parts", .array = true, .default_names = false,
   .consumer = "scene/shape (make_shape)",
   .docs = {},
   .keys = {},
   .same_keys_as = "body.shape"},
  {.path = "body.lattice", .singular = "lattice", .plural = "", .array = false, .default_names = false,
   .consumer = "scene/fill (fill_shape)",
   .docs = {{"docs/scenario.md", "### `lattice`"}},
   .keys = {
    key("type", "string", "", "\"hex\" (2D), \"fcc\" (3D)", "`hex`, `square` (2D); `fcc`, `bcc`, `sc` (3D); `random` (both)").one_of({"hex", "square", "fcc", "bcc", "sc", "random"}),
    key("spacing", "number", "> 0", "—", "nearest-neighbour distance, sigma"),
    key("density", "number", "> 0", "—", "number density, particles / sigma^D"),
    key("count", "integer", "> 0", "—", "number of particles wanted in the shape"),
    key("min_distance", "number", "> 0", "0.8", "`random` only: closest allowed pair, sigma"),
    key("origin", "vector", "", "the shape's lower corner", "a lattice point, sigma"),
    key("rows", "\"x\" or \"y\"", "", "\"x\"", "`hex` only: the close-packed rows run along x, or along y (the lattice turned by 90 degrees; its unit cell is then a sqrt3 along x, a along y)").one_of({"x", "y"}),
   }},
  {.path = "body.import", .singular = "import", .plural = "", .array = false, .default_names = false,
   .consumer = "setup/build_model (io/lammps_data, io/extxyz)",
   .docs = {{"docs/scenario.md", "### `import`"}},
   .keys = {
    key("format", "string", "", kRequired, "`lammps-data` or `extxyz`").one_of({"lammps-data", "extxyz"}),
    key("file", "string", "", kRequired, "path, relative to the folder of the scenario file; must exist and be readable"),
    key("species_map", "table of string -> name", "", "empty", "file type (LAMMPS) or species label (extxyz) -> species; empty: labels that are species names, or type N -> the N-th species"),
    key("velocities", "boolean", "", "true", "take velocities from the file when it has them"),
    key("types", "array of integers", "", "every type", "`lammps-data` only: the body takes the atoms of these types"),
    key("ids", "array of ids and [first, last] ranges", "", "every id", "`lammps-data` only: the body takes the atoms with these ids"),
    key("masses", "string", "", "\"species\"", "`lammps-data` only: particles weigh their species' mass (`species`) or the file's mass of their type (`file`)").one_of({"species", "file"}),
    key("bond_types", "table of bond type -> { stiffness, rest_length, damping, break_strain, exclude_lj }", "", "the file's Bond Coeffs", "`lammps-data` only: the springs of the file's Bonds per bond type; a value left out comes from `Bond Coeffs` (k = 2 K, r0)"),
    key("keep_ids", "boolean", "", "false", "`lammps-data` only: particles keep the file's atom ids in every output (else 1, 2, ... in body order)"),
    key("unwrap", "boolean", "", "false", "`lammps-data` only: start from the unwrapped positions x + image flag x box length (image flags 0)"),
   }},
  {.path = "body.bonds", .singular = "bonds", .plural = "", .array = false, .default_names = false,
   .consumer = "scene/bonds, force/bond_force",
   .docs = {{"docs/scenario.md", "### `bonds`"}},
   .keys = {
    key("factor", "number", "> 1", "1.2", "bond pairs closer than `factor` times the spacing: `1.2` takes a square lattice's 4 or a hex lattice's 6 nearest neighbours, `1.5` adds a square lattice's diagonals (which resist shear)"),
    key("stiffness", "number", "> 0", kRequired, "spring constant k, epsilon / sigma^2"),
    key("damping", "number", ">= 0", "0.0", "dashpot c on the relative velocity along the bond, m / tau"),
    key("break_strain", "number", ">= 0", "never", "a bond whose strain (r - r0) / r0 exceeds this breaks for good"),
    key("exclude_lj", "boolean", "", "true", "bonded partners feel only their spring, not also Lennard-Jones"),
    key("join", "array of body names", "", "none", "bodies written **above** this one that it is also bonded to: every pair of a particle of this body and one of the other closer than the same reach (`factor` x this body's spacing) gets a spring with these settings, e.g. a parachute's lines tied to its canopy and its load; a joined body with no particle in reach is an error"),
   }},
  {.path = "gravity", .singular = "gravity", .plural = "gravity tables", .array = true, .default_names = false,
   .consumer = "setup/build_model (force/gravity)",
   .docs = {{"docs/scenario.md", "## `[[gravity]]`"}},
   .keys = {
    key("g", "vector", "", kRequired, "acceleration, sigma / tau^2; exactly `dimension` components (a third component in 2D is an error: gravity in a dimension the scenario lacks)"),
    key("species", "array of species names", "", "every species", "only particles of these species"),
    key("bodies", "array of body names", "", "every free body", "only particles of these bodies"),
   }},
  {.path = "drag", .singular = "drag", .plural = "drag tables", .array = true, .default_names = false,
   .consumer = "setup/build_model (force/drag)",
   .docs = {{"docs/scenario.md", "## `[[drag]]`"}},
   .keys = {
    key("gamma", "number", ">= 0", kRequired, "drag coefficient, m / tau: a velocity decays as exp(-gamma t / m)"),
    key("species", "array of species names", "", "every species", "only particles of these species"),
    key("bodies", "array of body names", "", "every free body", "only particles of these bodies"),
   }},
  {.path = "wall", .singular = "wall", .plural = "walls", .array = true, .default_names = true,
   .consumer = "setup/build_model (force/wall_force, integrate/wall_motion)",
   .docs = {{"docs/scenario.md", "## `[[wall]]`"}},
   .keys = {
    key("name", "name", "", "\"wall1\", \"wall2\", ...", "names its thermo columns and `--set wall.<name>...`"),
    key("axis", "string", "", kRequired, "`x`, `y` or (3D) `z`: the wall's normal; the box must not be periodic along it").one_of({"x", "y", "z"}),
    key("position", "number", "", kRequired, "where the plane is at the start, sigma; within the box along `axis`"),
    key("side", "string", "", "\"both\"", "`lo`: the wall is a floor, acting on particles at coordinates above `position` and pushing them up; `hi`: a ceiling, acting on particles below it; `both`: particles on either side, each pushed away from the plane").one_of({"lo", "hi", "both"}),
    key("kind", "string", "", kRequired, "the wall's law: one of the kinds below (force/wall_kinds.hpp)").one_of(wall_kind_names()),
    key("epsilon", "number", "> 0", "1.0", "soft kinds: strength, epsilon"),
    key("sigma", "number", "> 0", "1.0", "the LJ kinds: range, sigma"),
    key("cutoff", "number", "> 0", "simulation.cutoff * sigma", "soft kinds: distance beyond which the wall does nothing, **absolute**, sigma"),
    key("velocity", "number", "", "0.0", "velocity of the plane along +`axis`, sigma / tau (negative: towards lower coordinates)"),
    key("start", "number", ">= 0", "0.0", "simulated time at which it starts moving, tau"),
    key("stop", "number", "> `start`", "never", "simulated time at which it stops, tau"),
    key("species", "array of species names", "", "every species", "only particles of these species feel the wall"),
   }},
  {.path = "explosion", .singular = "explosion", .plural = "explosions", .array = true, .default_names = true,
   .consumer = "setup/build_model (integrate/explosion)",
   .docs = {{"docs/scenario.md", "## `[[explosion]]`"}},
   .keys = {
    key("name", "name", "", "\"explosion1\", ...", "for messages and `--set explosion.<name>...`"),
    key("time", "number", ">= 0", "0.0", "applied at the first whole step at or after this time, tau"),
    key("region", "shape table", "", kRequired, "any `shape` (above); usually a `disc` or a `sphere`"),
    key("center", "vector", "", "the region's center", "`radial` only: the point the blast pushes away from; required when the region is not a disc, sphere or ring"),
    key("energy", "number", "> 0", kRequired, "kinetic energy added, epsilon (the whole blast, not per particle)"),
    key("mode", "string", "", "\"radial\"", "`radial` or `thermal`").one_of({"radial", "thermal"}),
   }},
  {.path = "explosion.region", .singular = "region", .plural = "", .array = false, .default_names = false,
   .consumer = "scene/shape (make_shape)",
   .docs = {},
   .keys = {},
   .same_keys_as = "body.shape"},
  {.path = "output", .singular = "output", .plural = "", .array = false, .default_names = false,
   .consumer = "app/outputs (io/thermo_log, observe/damage)",
   .docs = {{"docs/scenario.md", "## `[output]`"}},
   .keys = {
    key("thermo", "integer", ">= 0", "100", "steps between thermo log lines; `0`: only the first and last step"),
    key("trajectory", "array of tables", "", "none", "particle snapshots"),
    key("image", "array of tables", "", "none", "rendered pictures"),
    key("field", "array of tables", "", "none", "cell-averaged fields over a grid (`docs/fields.md`)"),
    key("profile", "array of tables", "", "none", "a field along a line (`docs/fields.md`)"),
    key("probe", "array of tables", "", "none", "fields at points over time (`docs/fields.md`)"),
    key("checkpoint", "table", "", "every 30 minutes", "when the state is saved for `macromd resume` (`docs/reliability.md`)"),
    key("contact_distance", "number", "> 0", "1.5", "contact distance in pair sigma for the `coordination` and `damage` trajectory columns and for `fragments` (`docs/fields.md`); must be under half the box along periodic axes"),
    key("fragments", "boolean", "", "false", "add `fragments` (connected clusters of particles in contact) and `largest_fragment` to every line of `thermo.csv`"),
    key("thermo_norm", "string", "", "\"per-particle\"", "energies of `thermo.csv` divided by N or summed").one_of({"per-particle", "extensive"}),
    key("thermo_com", "string", "", "\"removed\"", "temperature and pressure relative to the free bodies' centre of mass, or as LAMMPS reports them").one_of({"removed", "kept"}),
    key("thermo_bodies", "array of body names", "", "none", "bodies with their own `thermo.csv` columns: kinetic energy, temperature, centre of mass and its velocity"),
   }},
  {.path = "output.trajectory", .singular = "trajectory", .plural = "trajectories", .array = true, .default_names = false,
   .consumer = kTrajectoryWriter,
   .docs = {{"docs/scenario.md", "### `[[output.trajectory]]`"}},
   .keys = {
    key("format", "string", "", "\"extxyz\"", "`extxyz`, `lammps-dump`, `vtu`, `h5md` or `lammps-data`").one_of({"extxyz", "lammps-dump", "vtu", "h5md", "lammps-data"}),
    key("every", "integer", "> 0", kRequired, "steps between snapshots"),
    key("columns", "array of strings", "", "[\"id\", \"species\", \"position\", \"velocity\"]", "per-particle columns, each at most once, from: `id`, `species`, `group`, `position`, `velocity`, `force`, `kinetic_energy`, `potential_energy`, `speed`, `virial`, `coordination`, `damage` (the last two: `docs/fields.md`); `lammps-data` takes only `id`, `species`, `position`, `velocity`").one_of({"id", "species", "group", "position", "velocity", "force", "kinetic_energy", "potential_energy", "speed", "virial", "coordination", "damage"}),
    key("file", "string", "", "per format: trajectory.extxyz, trajectory.dump, trajectory.pvd, trajectory.h5, lammps", "the file (vtu: the `.pvd`, which must end in `.pvd`; lammps-data: the folder), relative to the run directory, no `..`").passed_on_to(kTrajectoryWriter),
    key("compression", "integer", "0 ... 9", "0", "`h5md` only: HDF5 shuffle + deflate at this level; 0 is none").passed_on_to(kTrajectoryWriter),
    key("final", "boolean", "", "false", "`lammps-data` only: one `final.data`, rewritten at each frame, instead of `frame_<step>.data` files").passed_on_to(kTrajectoryWriter),
   }},
  {.path = "output.image", .singular = "image", .plural = "images", .array = true, .default_names = false,
   .consumer = kImageWriter,
   .docs = {{"docs/rendering.md", "## Options of `[[output.image]]`"}, {"docs/scenario.md", "### `[[output.image]]`"}},
   .keys = {
    key("format", "string", "", "\"png\"", "`png`").one_of({"png"}),
    key("every", "integer", "> 0", kRequired, "steps between frames"),
    key("color_by", "string", "", "\"species\"", "`species`, `group`, `speed`, `kinetic_energy`, `potential_energy`, `coordination` (neighbours within `output.contact_distance`) or `damage` (the fraction of its first neighbours a particle has lost: cracks; docs/fields.md)").one_of({"species", "group", "speed", "kinetic_energy", "potential_energy", "coordination", "damage"}),
    key("colormap", "string", "", "\"viridis\"", "`viridis`, `magma` or `diverging`; used when colouring by a quantity").one_of({"viridis", "magma", "diverging"}),
    key("size", "[width, height], integers", "", "[800, 600]", "image size in pixels, 16 ... 16384 each"),
    key("view", "[x_lo, y_lo, x_hi, y_hi], numbers", "", "the box", "the window shown, in length units on the image plane (3D: along the image's right and up axes, see below); fitted into the picture with its aspect ratio kept; needs `x_lo < x_hi`, `y_lo < y_hi`").passed_on_to(kImageWriter),
    key("view_direction", "\"x\", \"y\", \"z\" or [dx, dy, dz]", "", "\"z\"", "3D only: the axis the picture looks along").passed_on_to(kImageWriter),
    key("slice", "[lo, hi], numbers", "", "everything", "3D only: draw only the particles whose coordinate along the view axis is in `[lo, hi]` (a slab; for `\"y\"` that is their y, see [3D](#3d)); `lo <= hi`").passed_on_to(kImageWriter),
    key("range", "[min, max], numbers", "", "each frame's own", "values at the ends of the colour bar, when colouring by a quantity; values beyond are drawn in the end colours. Set it for movies, so that a colour means the same in every frame").passed_on_to(kImageWriter),
    key("scale_bar", "boolean", "", "true", "a bar of a round length (1, 2 or 5 × 10ⁿ, at most a quarter of the view's width) under the picture, labelled `10 σ`").passed_on_to(kImageWriter),
    key("title", "string", "", "the scenario's name", "the start of the title line; the step and time follow: `squeeze   step 12000   t = 60`").passed_on_to(kImageWriter),
    key("highlight_tools", "boolean", "", "true", "draw tools (kinematic groups) in dark grey and fixed groups in mid grey with a dark rim, whatever the colouring; `false` colours them like free particles").passed_on_to(kImageWriter),
    key("movie", "boolean", "", "true", "assemble `movie.mp4` at the end of the run (needs ffmpeg)").passed_on_to(kImageWriter),
    key("fps", "integer", "", "24", "movie frames per second, 1 ... 240").passed_on_to(kImageWriter),
    key("directory", "string", "", "\"images\"", "folder of the frames in the run directory, a plain name; the movie is then `<directory>.mp4` (`movie.mp4` for the default). Two image outputs of one scenario need different folders").passed_on_to(kImageWriter),
   }},
  {.path = "output.field", .singular = "field", .plural = "fields", .array = true, .default_names = false,
   .consumer = kFieldSettings,
   .docs = {{"docs/fields.md", "## `[[output.field]]`"}},
   .keys = {
    key("every", "integer", "> 0", kRequired, "steps between snapshots"),
    key("samples", "integer", "> 0", "1", "snapshots per window").passed_on_to(kFieldSettings),
    key("cell_size", "number, or array of dimension numbers", "", "2.0", "requested cell edge per axis, sigma; at least a tenth of the smallest species (or pair) sigma and at most the box length; at most 2e7 cells in all").passed_on_to(kFieldSettings),
    key("min_samples", "integer", ">= 1", "1", "particle-samples a cell needs over the window to be valid").passed_on_to(kFieldSettings),
    key("fields", "array of strings", "", "[\"all\"]", "any of `all`, `number_density`, `mass_density`, `fractions`, `velocity`, `temperature`, `pressure` (scalar and tensor), `pe_density`; columns always come in the order below").passed_on_to(kFieldSettings),
    key("name", "string", "", "\"fields\"", "names the files; letters, digits, `.`, `_`, `-`; unique among field outputs").passed_on_to(kFieldSettings),
    key("images", "array of strings", "", "[]", "fields drawn as PNG heat maps each window: any column written (`temperature`, `fraction.metal`, `pressure_xy`, `samples`, ...) or `speed` (\\").passed_on_to(kFieldSettings),
    key("arrows", "boolean", "", "false", "draw the in-plane mean velocity as arrows over each map (needs `velocity`)").passed_on_to(kFieldSettings),
    key("colormap", "string", "", "\"viridis\"", "`viridis`, `magma` or `diverging` (symmetric range around 0)").passed_on_to(kFieldSettings),
    key("size", "[width, height]", "", "[800, 600]", "pixels of each map, 64 ... 8192").passed_on_to(kFieldSettings),
    key("slice_axis", "\"x\", \"y\" or \"z\"", "", "\"z\"", "3D only: maps show the layer of cells normal to this axis ...").passed_on_to(kFieldSettings),
    key("slice_position", "number", "", "box centre", "3D only: ... that holds this coordinate, sigma").passed_on_to(kFieldSettings),
    key("range", "[min, max], min < max", "", "each map's own min and max", "the values at the colour bar's ends, the same for every window and field drawn").passed_on_to(kFieldSettings),
    key("outline", "array of body names", "", "[]", "2D only: bodies drawn as outlines (the convex hull of their particles) over the maps; tools are always outlined, walls always drawn").passed_on_to(kFieldSettings),
   }},
  {.path = "output.profile", .singular = "profile", .plural = "profiles", .array = true, .default_names = false,
   .consumer = kFieldSettings,
   .docs = {{"docs/fields.md", "## `[[output.profile]]`"}},
   .keys = {
    key("every", "integer", "> 0", kRequired, "steps between snapshots"),
    key("samples", "integer", "> 0", "1", "snapshots per window").passed_on_to(kFieldSettings),
    key("min_samples", "integer", ">= 1", "1", "particle-samples a cell needs over the window to be valid").passed_on_to(kFieldSettings),
    key("fields", "array of strings", "", "[\"all\"]", "any of `all`, `number_density`, `mass_density`, `fractions`, `velocity`, `temperature`, `pressure` (scalar and tensor), `pe_density`; columns always come in the order below").passed_on_to(kFieldSettings),
    key("name", "string", "", "\"profile\"", "names the file; letters, digits, `.`, `_`, `-`; unique among profile outputs").passed_on_to(kFieldSettings),
    key("start", "vector", "", kRequired, "start of the line, inside the box, sigma").passed_on_to(kFieldSettings),
    key("end", "vector", "", kRequired, "end of the line, inside the box, sigma").passed_on_to(kFieldSettings),
    key("bins", "integer", "> 0", kRequired, "bins along the line").passed_on_to(kFieldSettings),
    key("width", "number", "> 0", kRequired, "strip width (2D) or cylinder diameter (3D), sigma").passed_on_to(kFieldSettings),
   }},
  {.path = "output.probe", .singular = "probe", .plural = "probes", .array = true, .default_names = false,
   .consumer = kFieldSettings,
   .docs = {{"docs/fields.md", "## `[[output.probe]]`"}},
   .keys = {
    key("every", "integer", "> 0", kRequired, "steps between snapshots"),
    key("samples", "integer", "> 0", "1", "snapshots per window").passed_on_to(kFieldSettings),
    key("min_samples", "integer", ">= 1", "1", "particle-samples a cell needs over the window to be valid").passed_on_to(kFieldSettings),
    key("fields", "array of strings", "", "[\"all\"]", "any of `all`, `number_density`, `mass_density`, `fractions`, `velocity`, `temperature`, `pressure` (scalar and tensor), `pe_density`; columns always come in the order below").passed_on_to(kFieldSettings),
    key("name", "string", "", "\"probe\"", "names the file; letters, digits, `.`, `_`, `-`; unique among probe outputs").passed_on_to(kFieldSettings),
    key("points", "array of vectors", "", kRequired, "probe centres, sigma").passed_on_to(kFieldSettings),
    key("radius", "number", "> 0", kRequired, "probe radius, sigma").passed_on_to(kFieldSettings),
   }},
  {.path = "output.checkpoint", .singular = "checkpoint", .plural = "", .array = false, .default_names = false,
   .consumer = "app/checkpointing (io/checkpoint_store)",
   .docs = {{"docs/scenario.md", "### `[output.checkpoint]`"}},
   .keys = {
    key("every", "integer", ">= 0", "0", "steps between checkpoints; `0`: not by steps"),
    key("minutes", "number", ">= 0", "30.0", "wall-clock minutes between checkpoints; `0`: not by time"),
    key("keep", "integer", ">= 1", "2", "checkpoints kept in `checkpoints/`; older ones are removed once a newer one is on disk"),
   }},
  {.path = "units", .singular = "units", .plural = "", .array = false, .default_names = false,
   .consumer = "setup/scenario_units",
   .docs = {{"docs/scenario.md", "## `[units]`"}},
   .keys = {
    key("sigma", "number", "> 0", kRequired, "length unit, m"),
    key("epsilon", "number", "> 0", kRequired, "energy unit, J"),
    key("mass", "number", "> 0", kRequired, "mass of the reference species, kg"),
    key("body", "body name", "", "first free body with a shape", "the object; a hex (2D) or fcc (3D) crystal filled by `spacing` or `density`"),
    key("size", "number or vector", "> 0", "—", "the body's real extent along x (vector: along every axis, in the proportions of its shape), m"),
    key("spacing", "number", "> 0", "—", "instead of `size`: the real particle spacing, m"),
    key("density", "number", "> 0", kRequired, "the material's density, kg/m^3"),
    key("sound_speed", "number", "> 0", "—", "longitudinal sound speed, m/s"),
    key("youngs_modulus", "number", "> 0", "—", "instead of `sound_speed`: Young's modulus, Pa"),
    key("thickness", "number", "> 0", "sigma", "2D only: the depth out of the plane a particle stands for, m"),
   }},
  {.path = "sweep", .singular = "sweep", .plural = "sweeps", .array = true, .default_names = false,
   .consumer = "app/sweep_command (scenario/sweep_section; `macromd run` ignores it)",
   .docs = {{"docs/scenario.md", "## `[[sweep]]`"}},
   .keys = {
    key("name", "string", "", kRequired, "the series' name, unique in the file"),
    key("set", "table of lists", "", kRequired, "`\"key\" = [value1, value2, ...]`: each key a `--set` key, one value per run; all lists of the same length >= 2, zipped"),
    key("x", "list of numbers", "", "the first list's values if numbers, else 0, 1, ...", "each run's place on the sweep's plots and in `summary.csv`"),
    key("x_label", "string", "", "the first key", "the plots' axis name"),
    key("curves", "list of strings", "", "[]", "thermo columns compared over time between successive runs"),
    key("curve_divisor", "list of numbers > 0", "", "all 1", "each run's curve divided by its entry"),
    key("plot", "list of strings", "", "[]", "thermo columns, each as `column` (last value), `min:column` or `max:column` over the run, drawn against x"),
    key("plot_label", "string", "", "the entry", "the plot's y axis name"),
   }},
  };
  // clang-format on
}

}  // namespace

const std::vector<SectionSpec>& scenario_schema() {
  static const std::vector<SectionSpec> schema = make_schema();
  return schema;
}

const SectionSpec& schema_section(std::string_view path) {
  const auto& schema = scenario_schema();
  const auto it = std::find_if(schema.begin(), schema.end(),
                               [&](const SectionSpec& s) { return s.path == path; });
  assert(it != schema.end() && "no such section in scenario/schema.cpp");
  return *it;
}

const std::vector<KeySpec>& schema_key_specs(std::string_view path) {
  const SectionSpec& section = schema_section(path);
  return section.same_keys_as.empty() ? section.keys : schema_section(section.same_keys_as).keys;
}

std::vector<std::string> schema_keys(std::string_view path) {
  std::vector<std::string> names;
  for (const KeySpec& k : schema_key_specs(path)) names.push_back(k.name);
  return names;
}

std::vector<std::string> schema_parsed_keys(std::string_view path) {
  std::vector<std::string> names;
  for (const KeySpec& k : schema_key_specs(path))
    if (!k.passed_on) names.push_back(k.name);
  return names;
}

std::vector<std::string> schema_passed_on_keys(std::string_view path) {
  std::vector<std::string> names;
  for (const KeySpec& k : schema_key_specs(path))
    if (k.passed_on) names.push_back(k.name);
  return names;
}

const std::vector<std::string>& schema_choices(std::string_view path, std::string_view name) {
  const auto& keys = schema_key_specs(path);
  const auto it =
      std::find_if(keys.begin(), keys.end(), [&](const KeySpec& k) { return k.name == name; });
  assert(it != keys.end() && !it->choices.empty() && "no such choice key in scenario/schema.cpp");
  return it->choices;
}

std::vector<std::string> schema_top_sections() {
  std::vector<std::string> names;
  for (const SectionSpec& s : scenario_schema())
    if (s.path.find('.') == std::string::npos) names.push_back(s.path);
  return names;
}

const SectionSpec* schema_array_named(std::string_view key) {
  for (const SectionSpec& s : scenario_schema()) {
    if (!s.array) continue;
    const std::size_t dot = s.path.rfind('.');
    if (std::string_view(s.path).substr(dot == std::string::npos ? 0 : dot + 1) == key) return &s;
  }
  return nullptr;
}

bool schema_is_table_array(std::string_view path) {
  const auto& schema = scenario_schema();
  const auto find = [&](std::string_view p) {
    const auto it = std::find_if(schema.begin(), schema.end(),
                                 [&](const SectionSpec& s) { return s.path == p; });
    return it == schema.end() ? nullptr : &*it;
  };
  const SectionSpec* section = find(path);
  if (section == nullptr || !section->array) return false;
  // A section below an array of tables (a body's shape's parts) sits at a place that names an
  // element ("body.slab.shape.parts"), never at its own path.
  for (std::size_t dot = path.find('.'); dot != std::string_view::npos;
       dot = path.find('.', dot + 1)) {
    const SectionSpec* above = find(path.substr(0, dot));
    if (above != nullptr && above->array) return false;
  }
  return true;
}

std::string describe_schema(std::string_view prefix) {
  std::string out;
  for (const SectionSpec& s : scenario_schema()) {
    for (const KeySpec& k : schema_key_specs(s.path)) {
      const std::string path = s.path + "." + k.name;
      if (!path.starts_with(prefix)) continue;
      std::string type = k.type;
      if (!k.range.empty()) type += " " + k.range;
      if (!k.choices.empty()) type += ": " + join(k.choices);
      std::string fallback = k.fallback;  // markdown's bold is for the docs
      for (std::size_t at = fallback.find("**"); at != std::string::npos; at = fallback.find("**"))
        fallback.erase(at, 2);
      out += fmt::format("{}  ({}; default {})\n    {}\n    read by {}\n", path, type, fallback,
                         k.doc, k.consumer.empty() ? s.consumer : k.consumer);
    }
  }
  return out;
}

}  // namespace macromd
