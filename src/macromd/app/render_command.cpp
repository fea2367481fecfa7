// `macromd render RUN_DIR`: pictures of a finished run from the trajectory it wrote, so that a
// user can re-colour, resize or re-frame without running again (docs/rendering.md). The run's
// scenario.resolved.toml gives the box, the species (sizes, names, masses), the bodies (tools
// and fixed groups drawn grey), the analytic walls (drawn where they stood at each frame) and the
// defaults of its first [[output.image]]; the extended XYZ
// (or LAMMPS dump, or VTU) trajectory gives the particles. Frames are drawn by the same
// FrameRenderer as during a run.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>

#include "macromd/app/commands.hpp"
#include "macromd/app/wall_position.hpp"
#include "macromd/core/error.hpp"
#include "macromd/io/extxyz.hpp"
#include "macromd/io/lammps_dump_reader.hpp"
#include "macromd/io/trajectory_factory.hpp"
#include "macromd/io/vtu_reader.hpp"
#include "macromd/observe/overlays.hpp"
#include "macromd/render/movie.hpp"
#include "macromd/render/snapshot_observer.hpp"
#include "macromd/scenario/parse.hpp"
#include "macromd/scenario/suggest.hpp"
#include "macromd/setup/scenario_units.hpp"

namespace macromd {
namespace {

namespace fs = std::filesystem;

constexpr int kMinSize = 16, kMaxSize = 16384;  // as read_image_settings allows

struct Trajectory {
  std::string path;
  std::string format;  // extxyz, lammps-dump or vtu (path: the .pvd)
};

// Where the scenario's [[wall]]s stood after `step` steps, for drawing them over a frame
// (app/wall_position).
Overlays walls_after(const Scenario& scenario, std::int64_t step) {
  Overlays overlays;
  for (const WallSection& w : scenario.walls) {
    const double position = wall_position_after(scenario, w, step);
    const WallSide side = w.side == "lo"   ? WallSide::kLo
                          : w.side == "hi" ? WallSide::kHi
                                           : WallSide::kBoth;
    overlays.walls.push_back({w.axis, position, side});
  }
  return overlays;
}

// The trajectory the run wrote: its first [[output.trajectory]] in a format read back here
// (extended XYZ, a LAMMPS dump, or VTU frames listed by a .pvd).
Trajectory trajectory_of(const Scenario& scenario, const std::string& run_dir) {
  std::vector<std::string> others;
  for (const OutputSpec& spec : scenario.output.trajectories) {
    if (spec.format != "extxyz" && spec.format != "lammps-dump" && spec.format != "vtu") {
      others.push_back(spec.format);
      continue;
    }
    const fs::path path = fs::path(run_dir) / trajectory_file(spec);
    if (fs::exists(path)) return {path.string(), spec.format};
    if (fs::exists(path.string() + ".part"))
      throw InputError(
          fmt::format("{}: the trajectory is incomplete ({}.part): the run did not "
                      "finish",
                      run_dir, path.filename().string()));
    throw InputError(fmt::format("{}: no trajectory in the run directory ({} is missing)", run_dir,
                                 path.filename().string()));
  }
  throw InputError(
      fmt::format("{}: no trajectory in the run directory: the run wrote no extended XYZ, "
                  "LAMMPS dump or VTU trajectory{}",
                  run_dir, others.empty() ? "" : fmt::format(" (only {})", join(others))),
      {}, "run the scenario with [[output.trajectory]] format = \"extxyz\"");
}

// A VTU frame as the extended XYZ frame the run would have written: species and group are
// indices into the scenario's species and bodies, TimeValue and step in the field data.
XyzFrame from_vtu(const VtuFrame& v, const Scenario& scenario, const std::string& path) {
  XyzFrame f;
  f.n = v.n;
  if (const VtuArray* step = v.find_field("step"); step && !step->values.empty())
    f.info["Step"] = fmt::format("{}", static_cast<std::int64_t>(step->values[0]));
  if (const VtuArray* time = v.find_field("TimeValue"); time && !time->values.empty())
    f.info["Time"] = fmt::format("{}", time->values[0]);
  f.columns.push_back({"pos", 'R', 3, v.points, {}, {}});
  const auto names = [&](const VtuArray& a, const std::vector<std::string>& known) {
    std::vector<std::string> out;
    for (double k : a.values) {
      if (!(k >= 0 && k < static_cast<double>(known.size())))
        throw InputError(
            fmt::format("{}: {} index {} is not in the run's scenario", path, a.name, k));
      out.push_back(known[static_cast<std::size_t>(k)]);
    }
    return out;
  };
  std::vector<std::string> species, bodies;
  for (const SpeciesSection& s : scenario.species) species.push_back(s.name);
  for (const BodySection& b : scenario.bodies) bodies.push_back(b.name);
  std::vector<std::string> type_names(v.n, species.front());
  if (const VtuArray* a = v.find_point("species")) type_names = names(*a, species);
  f.columns.push_back({"type_name", 'S', 1, {}, {}, type_names});
  if (const VtuArray* a = v.find_point("group"))
    f.columns.push_back({"group", 'S', 1, {}, {}, names(*a, bodies)});
  if (const VtuArray* a = v.find_point("velocity"); a && a->components == 3)
    f.columns.push_back({"velo", 'R', 3, a->values, {}, {}});
  for (const char* scalar : {"kinetic_energy", "potential_energy", "speed"})
    if (const VtuArray* a = v.find_point(scalar); a && a->components == 1)
      f.columns.push_back({scalar, 'R', 1, a->values, {}, {}});
  return f;
}

// A dump frame as the extended XYZ frame the run would have written: type N is the N-th
// species, group N the N-th body (io/lammps_dump.hpp), time = step x timestep.
XyzFrame from_dump(const DumpFrame& d, const Scenario& scenario, const std::string& path) {
  XyzFrame f;
  f.n = d.n;
  f.info["Step"] = fmt::format("{}", d.step);
  f.info["Time"] = fmt::format("{}", static_cast<double>(d.step) * scenario.simulation.timestep);
  const auto index = [&](const char* name, std::size_t count, const char* what) {
    const int c = d.column(name);
    std::vector<std::string> names;
    for (std::size_t i = 0; c >= 0 && i < d.n; ++i) {
      const double k = d.at(i, c);
      if (!(k >= 1 && k <= static_cast<double>(count) && k == std::floor(k)))
        throw InputError(fmt::format("{}: atom {} has {} {}, the scenario has {} {}", path, i + 1,
                                     name, k, count, what));
      names.push_back(std::string(std::string_view(what) == "species"
                                      ? scenario.species[static_cast<std::size_t>(k) - 1].name
                                      : scenario.bodies[static_cast<std::size_t>(k) - 1].name));
    }
    return names;
  };
  for (const char* axis : {"x", "y", "z"})
    if (d.column(axis) < 0)
      throw InputError(fmt::format("{}: the dump has no {} column", path, axis));
  XyzColumn pos{"pos", 'R', 3, {}, {}, {}};
  for (std::size_t i = 0; i < d.n; ++i)
    for (const char* axis : {"x", "y", "z"}) pos.real.push_back(d.at(i, d.column(axis)));
  f.columns.push_back(std::move(pos));
  f.columns.push_back(
      {"type_name", 'S', 1, {}, {}, index("type", scenario.species.size(), "species")});
  if (d.column("group") >= 0)
    f.columns.push_back(
        {"group", 'S', 1, {}, {}, index("group", scenario.bodies.size(), "bodies")});
  if (d.column("vx") >= 0) {
    XyzColumn velo{"velo", 'R', 3, {}, {}, {}};
    for (std::size_t i = 0; i < d.n; ++i)
      for (const char* c : {"vx", "vy", "vz"})
        velo.real.push_back(d.column(c) >= 0 ? d.at(i, d.column(c)) : 0.0);
    f.columns.push_back(std::move(velo));
  }
  for (const char* scalar : {"kinetic_energy", "potential_energy", "speed"}) {
    if (d.column(scalar) < 0) continue;
    XyzColumn c{scalar, 'R', 1, {}, {}, {}};
    for (std::size_t i = 0; i < d.n; ++i) c.real.push_back(d.at(i, d.column(scalar)));
    f.columns.push_back(std::move(c));
  }
  return f;
}

// "1280x720" -> {1280, 720}, each side 16 ... 16384.
std::array<int, 2> parse_size(const std::string& text) {
  const auto x = text.find_first_of("xX");
  std::array<int, 2> size{};
  bool ok = x != std::string::npos && x > 0 && x + 1 < text.size();
  for (int k = 0; ok && k < 2; ++k) {
    const std::string part = k == 0 ? text.substr(0, x) : text.substr(x + 1);
    ok = part.find_first_not_of("0123456789") == std::string::npos && part.size() <= 6;
    if (ok) size[k] = std::stoi(part);
    ok = ok && size[k] >= kMinSize && size[k] <= kMaxSize;
  }
  if (!ok)
    throw InputError(fmt::format("--size: '{}' is not WIDTHxHEIGHT in pixels, {} ... {} each", text,
                                 kMinSize, kMaxSize),
                     {}, "for example --size 1280x720");
  return size;
}

// One trajectory frame as the renderer's arrays; the columns are kept here for the spans.
class FrameArrays {
 public:
  FrameArrays(const XyzFrame& frame, const Scenario& scenario, const std::string& file)
      : frame_(frame), scenario_(scenario), file_(file) {
    const XyzColumn* pos = frame.find("pos");
    if (pos == nullptr || pos->type != 'R' || pos->width != 3)
      throw InputError(fmt::format("{}: a frame without positions (pos:R:3)", file));
    const std::size_t n = frame.n;
    for (int d = 0; d < 3; ++d) {
      x_[d].resize(n);
      for (std::size_t i = 0; i < n; ++i) x_[d][i] = pos->real[3 * i + d];
    }
    // Species by name (type_name holds macromd's names; species may be ASE's "X").
    const XyzColumn* names = frame.find("type_name");
    if (names == nullptr) names = frame.find("species");
    species_.resize(n, 0);
    for (std::size_t i = 0; names != nullptr && i < n; ++i)
      species_[i] = index_of(names->text[i], species_names(), "species");
    if (const XyzColumn* groups = frame.find("group")) {
      group_.resize(n);
      for (std::size_t i = 0; i < n; ++i)
        group_[i] = index_of(groups->text[i], body_names(), "body");
    }
  }

  // The quantities this trajectory can be coloured by.
  [[nodiscard]] std::vector<std::string> available() const {
    std::vector<std::string> out = {"species"};
    if (!group_.empty()) out.push_back("group");
    for (const XyzColumn& c : frame_.columns)
      if (c.type == 'R' && c.width == 1) out.push_back(c.name);
    if (frame_.find("velo") != nullptr)
      for (const char* derived : {"speed", "kinetic_energy"})
        if (std::find(out.begin(), out.end(), derived) == out.end()) out.push_back(derived);
    return out;
  }

  // The renderer's input, coloured by `by` (one of available()); tools and fixed groups
  // styled when `highlight` and the frame knows the groups.
  FrameInput input(const std::string& by, bool highlight) {
    const std::vector<std::string> known = available();
    if (std::find(known.begin(), known.end(), by) == known.end())
      throw InputError(fmt::format("--color-by: '{}' is not in the trajectory {}", by, file_), {},
                       fmt::format("available: {}", join(known)));
    FrameInput in;
    in.dimension = scenario_.simulation.dimension;
    for (int d = 0; d < 3; ++d) in.x[d] = x_[d];
    in.species = species_;
    for (const SpeciesSection& s : scenario_.species) in.species_radius.push_back(0.5 * s.sigma);
    for (int d = 0; d < in.dimension; ++d) {
      in.box_lo[d] = scenario_.box.lo[d];
      in.box_hi[d] = scenario_.box.hi[d];
    }
    if (by == "species") {
      in.category = species_;
      in.category_names = species_names();
    } else if (by == "group") {
      in.category = group_;
      in.category_names = body_names();
    } else {
      value_.assign(frame_.n, 0.0);
      if (const XyzColumn* c = frame_.find(by); c != nullptr && c->type == 'R' && c->width == 1) {
        value_ = c->real;
      } else {  // speed or kinetic energy from the velocities
        const XyzColumn* v = frame_.find("velo");
        for (std::size_t i = 0; i < frame_.n; ++i) {
          double v2 = 0.0;
          for (int d = 0; d < 3; ++d) v2 += v->real[3 * i + d] * v->real[3 * i + d];
          value_[i] =
              by == "speed" ? std::sqrt(v2) : 0.5 * scenario_.species[species_[i]].mass * v2;
        }
      }
      in.value = value_;
      in.quantity = by == "kinetic_energy"     ? "kinetic energy"
                    : by == "potential_energy" ? "potential energy"
                                               : by;
    }
    if (highlight && !group_.empty()) {
      style_.resize(frame_.n);
      for (std::size_t i = 0; i < frame_.n; ++i) {
        const std::string& role = scenario_.bodies[group_[i]].role;
        style_[i] = role == "tool"    ? ParticleStyle::kTool
                    : role == "fixed" ? ParticleStyle::kFixed
                                      : ParticleStyle::kFree;
      }
      in.style = style_;
    }
    return in;
  }

 private:
  [[nodiscard]] std::vector<std::string> species_names() const {
    std::vector<std::string> out;
    for (const SpeciesSection& s : scenario_.species) out.push_back(s.name);
    return out;
  }
  [[nodiscard]] std::vector<std::string> body_names() const {
    std::vector<std::string> out;
    for (const BodySection& b : scenario_.bodies) out.push_back(b.name);
    return out;
  }
  // Names in the file have whitespace written as '_' (io/extxyz_trajectory.hpp).
  int index_of(const std::string& name, const std::vector<std::string>& names,
               const char* what) const {
    for (std::size_t k = 0; k < names.size(); ++k) {
      std::string written = names[k];
      std::replace_if(
          written.begin(), written.end(),
          [](char c) { return std::isspace(static_cast<unsigned char>(c)); }, '_');
      if (written == name) return static_cast<int>(k);
    }
    throw InputError(fmt::format("{}: {} '{}' is not in the run's scenario", file_, what, name), {},
                     fmt::format("the scenario has: {}", join(names)));
  }

  const XyzFrame& frame_;
  const Scenario& scenario_;
  std::string file_;
  std::array<std::vector<double>, 3> x_;
  std::vector<int> species_, group_;
  std::vector<double> value_;
  std::vector<ParticleStyle> style_;
};

double info_number(const XyzFrame& frame, const std::string& key, double fallback) {
  const auto it = frame.info.find(key);
  if (it == frame.info.end()) return fallback;
  try {
    return std::stod(it->second);
  } catch (const std::exception&) {
    return fallback;
  }
}

}  // namespace

int render_command(const RenderOptions& o) {
  const fs::path run(o.run_dir);
  const fs::path resolved = run / "scenario.resolved.toml";
  if (!fs::is_directory(run) || !fs::exists(resolved))
    throw InputError(
        fmt::format("{} is not a run directory (it has no scenario.resolved.toml)", o.run_dir), {},
        "give a directory written by macromd run");
  const Scenario scenario = load_scenario(resolved.string());
  const int dim = scenario.simulation.dimension;
  // The run's first image output gives the defaults; the command line overrides them. Checked
  // before the trajectory is read.
  ImageSettings settings;
  if (dim == 3) settings.render.projection = *axis_projection("z");
  if (!scenario.output.images.empty())
    settings = read_image_settings(scenario.output.images.front(), dim);
  if (!o.color_by.empty() && o.color_by != settings.color_by) {
    settings.color_by = o.color_by;
    settings.render.range.reset();  // the run's range was for its own quantity
  }
  if (!o.size.empty()) {
    const auto size = parse_size(o.size);
    settings.render.width = size[0];
    settings.render.height = size[1];
  }
  if (!o.colormap.empty()) {
    const auto map = Colormap::named(o.colormap);
    if (!map) {
      const std::vector<std::string> names(Colormap::names().begin(), Colormap::names().end());
      throw InputError(fmt::format("--colormap: unknown colormap '{}'", o.colormap), {},
                       suggestion_hint(o.colormap, names, "expected one of"));
    }
    settings.render.colormap = *map;
  }
  if (!o.range.empty()) {
    if (o.range.size() != 2 || !(o.range[1] > o.range[0]))
      throw InputError("--range: expected MIN,MAX with MIN < MAX", {}, "for example --range 0,2");
    settings.render.range = std::array<double, 2>{o.range[0], o.range[1]};
  }
  if (settings.color_by == "species" || settings.color_by == "group") settings.render.range.reset();
  if (const auto units = scenario_units(scenario)) settings.time_unit_si = units->units.time();

  const Trajectory trajectory = trajectory_of(scenario, o.run_dir);
  const std::string& path = trajectory.path;
  std::vector<XyzFrame> frames;
  if (trajectory.format == "extxyz") {
    frames = read_extxyz(path);
  } else if (trajectory.format == "lammps-dump") {
    for (const DumpFrame& d : read_lammps_dump(path))
      frames.push_back(from_dump(d, scenario, path));
  } else {
    for (const std::string& file : read_pvd(path))
      frames.push_back(from_vtu(read_vtu(file), scenario, file));
  }
  if (frames.empty()) throw InputError(fmt::format("{}: the trajectory has no frames", path));
  const int last = static_cast<int>(frames.size()) - 1;

  std::vector<int> chosen;
  if (o.all) {
    for (int k = 0; k <= last; ++k) chosen.push_back(k);
  } else if (o.frame) {
    if (*o.frame < 0 || *o.frame > last)
      throw InputError(fmt::format("--frame {}: the run has frames 0..{}", *o.frame, last), {},
                       "frames are numbered from 0 in the order the run wrote them; --all "
                       "renders every one");
    chosen.push_back(*o.frame);
  } else {
    chosen.push_back(last);
  }

  // Every request is checked on the first frame before anything is created.
  (void)FrameArrays(frames[chosen.front()], scenario, path)
      .input(settings.color_by, settings.highlight_tools);

  const fs::path out = o.out.empty() ? run / "render" : fs::path(o.out);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec || !fs::is_directory(out))
    throw InputError(fmt::format("--out: cannot create {}: {}", out.string(),
                                 ec ? ec.message() : "not a directory"));

  FrameRenderer renderer(settings.render);
  std::vector<std::string> written;
  for (const int k : chosen) {
    FrameArrays arrays(frames[k], scenario, path);
    FrameInput in = arrays.input(settings.color_by, settings.highlight_tools);
    const auto step = static_cast<std::int64_t>(info_number(frames[k], "Step", k));
    in.title = frame_title(settings.title.empty() ? scenario.simulation.name : settings.title, step,
                           info_number(frames[k], "Time", 0.0), settings.time_unit_si);
    const Overlays walls = walls_after(scenario, step);
    if (!walls.empty()) in.overlays = &walls;
    renderer.render(in);
    const std::string file = (out / SnapshotObserver<2>::frame_name(step)).string();
    renderer.write_png(file);
    written.push_back(file);
  }
  fmt::print("rendered {} frame{} of {} ({} x {}, coloured by {}) into {}\n", written.size(),
             written.size() == 1 ? "" : "s", path, settings.render.width, settings.render.height,
             settings.color_by, out.string());
  if (o.all && written.size() >= 2 && !o.no_movie) {
    const fs::path movie = out / "movie.mp4";
    if (const auto ffmpeg = find_program("ffmpeg")) {
      const MovieResult made = make_movie(*ffmpeg, written, movie.string(), settings.fps);
      if (made.made)
        fmt::print("movie: {}\n", movie.string());
      else
        std::cerr << made.problem << ": frames are in " << out.string() << ", no movie made\n";
    } else {
      std::cerr << "ffmpeg not found: frames are in " << out.string() << ", no movie made\n";
    }
  }
  return 0;
}

}  // namespace macromd
