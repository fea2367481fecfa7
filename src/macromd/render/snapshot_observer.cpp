#include "macromd/render/snapshot_observer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "macromd/core/error.hpp"
#include "macromd/core/units.hpp"
#include "macromd/render/movie.hpp"
#include "macromd/scenario/output_options.hpp"
#include "macromd/scenario/schema.hpp"
#include "macromd/scenario/suggest.hpp"
#include "macromd/scenario/toml_reader.hpp"

namespace macromd {
namespace {

const std::vector<std::string> kAxes = {"x", "y", "z"};
constexpr int kMinSize = 16;
constexpr int kMaxSize = 16384;  // 1 GiB of pixels at most; cairo's own limit is 32767

std::string quantity_label(const std::string& color_by) {
  if (color_by == "kinetic_energy") return "kinetic energy";
  if (color_by == "potential_energy") return "potential energy";
  return color_by;
}

}  // namespace

ImageSettings read_image_settings(const OutputSpec& spec, int dimension) {
  // The options of one [[output.image]], each a TOML value as text (scenario/schema.cpp: the
  // parser keeps colormap and size, checked, and passes the renderer's own keys on).
  OutputOptions options(spec, "output.image");
  std::vector<std::string> known = schema_passed_on_keys("output.image");
  known.insert(known.begin(), {"colormap", "size"});
  const std::vector<std::string>& color_by = schema_choices("output.image", "color_by");
  ImageSettings out;
  for (const auto& [key, text] : spec.options) {
    if (std::find(known.begin(), known.end(), key) == known.end())
      options.fail(key, "unknown image option", suggestion_hint(key, known, "known options"));
  }

  if (spec.columns.size() > 1)
    options.fail("color_by",
                 fmt::format("expected one colour quantity, got {}", spec.columns.size()));
  if (!spec.columns.empty()) out.color_by = spec.columns.front();
  if (std::find(color_by.begin(), color_by.end(), out.color_by) == color_by.end())
    options.fail("color_by", fmt::format("unknown colour quantity '{}'", out.color_by),
                 suggestion_hint(out.color_by, color_by, "expected one of"));
  const bool by_quantity = out.color_by != "species" && out.color_by != "group";

  RenderSettings& r = out.render;
  if (const auto name = options.string("colormap")) {
    const auto map = Colormap::named(*name);
    if (!map) {
      const std::vector<std::string> names(Colormap::names().begin(), Colormap::names().end());
      options.fail("colormap", fmt::format("unknown colormap '{}'", *name),
                   suggestion_hint(*name, names, "expected one of"));
    }
    r.colormap = *map;
  }

  if (const toml::node* n = options.node("size")) {
    const toml::array* a = n->as_array();
    if (a == nullptr || a->size() != 2 || !(*a)[0].is_integer() || !(*a)[1].is_integer())
      options.fail("size", "expected [width, height] in pixels, two integers");
    const std::int64_t w = *(*a)[0].value<std::int64_t>(), h = *(*a)[1].value<std::int64_t>();
    if (w < kMinSize || h < kMinSize || w > kMaxSize || h > kMaxSize)
      options.fail("size", fmt::format("{} x {} pixels is outside {} ... {} on each side", w, h,
                                       kMinSize, kMaxSize));
    r.width = static_cast<int>(w);
    r.height = static_cast<int>(h);
  }

  if (const auto v = options.shaped_numbers("view", 4, "[x_lo, y_lo, x_hi, y_hi]")) {
    if (!((*v)[2] > (*v)[0] && (*v)[3] > (*v)[1]))
      options.fail("view", fmt::format("needs x_lo < x_hi and y_lo < y_hi, got [{}, {}, {}, {}]",
                                       (*v)[0], (*v)[1], (*v)[2], (*v)[3]));
    r.view = std::array<double, 4>{(*v)[0], (*v)[1], (*v)[2], (*v)[3]};
  }

  const auto three_d_only = [&](const std::string& key) {
    if (dimension != 3 && options.node(key) != nullptr)
      options.fail(key, "applies to 3D runs only; this one is 2D");
  };
  three_d_only("view_direction");
  three_d_only("slice");
  if (const toml::node* n = options.node("view_direction")) {
    std::optional<Projection> projection;
    if (const auto* s = n->as_string()) {
      projection = axis_projection(s->get());
      if (!projection)
        options.fail("view_direction", fmt::format("unknown axis '{}'", s->get()),
                     "expected \"x\", \"y\", \"z\" or a vector [dx, dy, dz]");
    } else {
      const auto d =
          options.shaped_numbers("view_direction", 3, "\"x\", \"y\", \"z\" or [dx, dy, dz]");
      projection = direction_projection({(*d)[0], (*d)[1], (*d)[2]});
      if (!projection) options.fail("view_direction", "the direction vector is zero");
    }
    r.projection = *projection;
  } else if (dimension == 3) {
    r.projection = *axis_projection("z");
  }
  if (const auto s = options.shaped_numbers("slice", 2, "[lo, hi]")) {
    if (!((*s)[1] >= (*s)[0]))
      options.fail("slice", fmt::format("needs lo <= hi, got [{}, {}]", (*s)[0], (*s)[1]));
    r.slice = std::array<double, 2>{(*s)[0], (*s)[1]};
  }
  if (const auto range = options.shaped_numbers("range", 2, "[min, max]")) {
    if (!by_quantity)
      options.fail("range",
                   fmt::format("applies to colouring by a quantity, not by {}", out.color_by));
    if (!((*range)[1] > (*range)[0]))
      options.fail("range", fmt::format("needs min < max, got [{}, {}]", (*range)[0], (*range)[1]));
    r.range = std::array<double, 2>{(*range)[0], (*range)[1]};
  }
  r.scale_bar = options.boolean("scale_bar").value_or(r.scale_bar);
  out.title = options.string("title").value_or("");
  out.highlight_tools = options.boolean("highlight_tools").value_or(out.highlight_tools);
  out.movie = options.boolean("movie").value_or(out.movie);
  if (const auto fps = options.integer("fps")) {
    if (*fps < 1 || *fps > 240) options.fail("fps", fmt::format("must be 1 ... 240, got {}", *fps));
    out.fps = static_cast<int>(*fps);
  }
  if (const auto dir = options.string("directory")) {
    if (dir->empty() || *dir == "." || *dir == ".." ||
        dir->find_first_of("/\\") != std::string::npos)
      options.fail("directory", fmt::format("'{}' is not a plain folder name", *dir),
                   "frames go to <run directory>/<directory>/, e.g. \"images_speed\"");
    out.directory = *dir;
  }
  return out;
}

std::string frame_title(const std::string& title, std::int64_t step, double time,
                        double time_unit_si) {
  std::string out = fmt::format("{}   step {}   t = {:.6g}", title, step, time);
  if (time_unit_si > 0) out += fmt::format(" ({})", format_si(time * time_unit_si, "s"));
  return out;
}

template <int D>
SnapshotObserver<D>::SnapshotObserver(std::int64_t interval, ImageSettings settings,
                                      std::string run_dir, std::string scenario_name)
    : Observer<D>(interval),
      settings_(std::move(settings)),
      run_dir_(std::move(run_dir)),
      scenario_name_(std::move(scenario_name)),
      renderer_(settings_.render) {}

template <int D>
bool SnapshotObserver<D>::needs_state() const {
  return settings_.color_by != "species" && settings_.color_by != "group";
}

template <int D>
std::string SnapshotObserver<D>::frame_name(std::int64_t step) {
  return fmt::format("frame_{:09d}.png", step);
}

template <int D>
std::string SnapshotObserver<D>::frames_directory() const {
  return (std::filesystem::path(run_dir_) / settings_.directory).string();
}

template <int D>
std::string SnapshotObserver<D>::movie_path() const {
  const std::string name =
      settings_.directory == "images" ? "movie.mp4" : settings_.directory + ".mp4";
  return (std::filesystem::path(run_dir_) / name).string();
}

template <int D>
void SnapshotObserver<D>::observe(const System<D>& system, const StepInfo<D>& info) {
  const Particles<D>& p = system.particles;
  const std::size_t n = p.n_local();
  FrameInput frame;
  frame.dimension = D;
  for (int d = 0; d < D; ++d) frame.x[d] = std::span(p.x[d].data(), n);
  frame.species = std::span(p.species.data(), n);
  for (const Species& s : system.pairs.species()) frame.species_radius.push_back(0.5 * s.sigma);
  for (int d = 0; d < D; ++d) {
    frame.box_lo[d] = system.box.lo[d];
    frame.box_hi[d] = system.box.hi[d];
  }

  const std::string& by = settings_.color_by;
  if (by == "species") {
    frame.category = frame.species;
    for (const Species& s : system.pairs.species()) frame.category_names.push_back(s.name);
  } else if (by == "group") {
    frame.category = std::span(p.group.data(), n);
    for (const Group<D>& g : system.groups) frame.category_names.push_back(g.name);
  } else if (by == "potential_energy") {
    frame.value = std::span(p.pe.data(), std::min(n, p.pe.size()));
  } else if (by == "coordination" || by == "damage") {
    // Tracked by the engine whenever an image asks for it (app/outputs.cpp).
    if (info.damage == nullptr || info.damage->step() != system.step)
      throw std::logic_error("image: coordination or damage asked for, but not tracked");
    const auto& values = by == "damage" ? info.damage->damage() : info.damage->coordination();
    frame.value = std::span(values.data(), std::min(n, values.size()));
  } else {
    // Whole-step velocities when the engine gives them (it does on due steps of an observer
    // that needs state); the stored half-step ones otherwise.
    const auto& v = info.velocity != nullptr ? *info.velocity : p.v;
    value_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      double v2 = 0.0;
      for (int d = 0; d < D; ++d) v2 += v[d][i] * v[d][i];
      value_[i] = by == "speed" ? std::sqrt(v2) : 0.5 * system.pairs.mass(p.species[i]) * v2;
    }
    frame.value = value_;
  }
  frame.quantity = quantity_label(by);

  style_.clear();
  if (settings_.highlight_tools) {
    bool any = false;
    for (const Group<D>& g : system.groups) any |= g.motion != Motion::kFree;
    if (any) {
      style_.resize(n);
      for (std::size_t i = 0; i < n; ++i) {
        const Motion m = system.groups[static_cast<std::size_t>(p.group[i])].motion;
        style_[i] = m == Motion::kKinematic ? ParticleStyle::kTool
                    : m == Motion::kFixed   ? ParticleStyle::kFixed
                                            : ParticleStyle::kFree;
      }
      frame.style = style_;
    }
  }
  frame.title = frame_title(settings_.title.empty() ? scenario_name_ : settings_.title, system.step,
                            system.time, settings_.time_unit_si);
  // Walls only: tools are drawn as their particles.
  Overlays overlays;
  for (const Wall& w : system.walls) overlays.walls.push_back({w.axis, w.position, w.side});
  frame.overlays = &overlays;
  renderer_.render(frame);

  const std::filesystem::path dir = frames_directory();
  if (!directory_made_) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw RunError(fmt::format("cannot create {}: {}", dir.string(), ec.message()));
    directory_made_ = true;
  }
  const std::string path = (dir / frame_name(system.step)).string();
  renderer_.write_png(path);
  if (frames_.empty() || frames_.back() != path) frames_.push_back(path);
}

template <int D>
void SnapshotObserver<D>::finish(const System<D>&) {
  if (finished_) return;
  finished_ = true;
  if (!settings_.movie || frames_.size() < 2) return;
  const auto ffmpeg = find_program("ffmpeg");
  if (!ffmpeg) {
    std::fprintf(stderr, "ffmpeg not found: frames are in %s/, no movie made\n",
                 settings_.directory.c_str());
    return;
  }
  const MovieResult movie = make_movie(*ffmpeg, frames_, movie_path(), settings_.fps);
  if (!movie.made)
    std::fprintf(stderr, "%s: frames are in %s/, no movie made\n", movie.problem.c_str(),
                 settings_.directory.c_str());
}

template <int D>
std::unique_ptr<Observer<D>> make_image_writer(const OutputSpec& spec, const std::string& run_dir,
                                               const std::string& scenario_name,
                                               double time_unit_si) {
  if (spec.every <= 0)
    throw InputError(fmt::format("output.image.every: must be > 0, got {}", spec.every),
                     spec.origin.of("every"));
  ImageSettings settings = read_image_settings(spec, D);
  settings.time_unit_si = time_unit_si;
  return std::make_unique<SnapshotObserver<D>>(spec.every, std::move(settings), run_dir,
                                               scenario_name);
}

template <int D>
void SnapshotObserver<D>::write_state(StateWriter& out) const {
  out.tag("images");
  out.put<std::uint64_t>(frames_.size());
  for (const std::string& path : frames_)
    out.put_string(std::filesystem::path(path).filename().string());
}

template <int D>
void SnapshotObserver<D>::read_state(StateReader& in, const System<D>& /*system*/) {
  in.expect("images");
  const auto count = in.get<std::uint64_t>();
  frames_.clear();
  const std::filesystem::path dir = frames_directory();
  for (std::uint64_t k = 0; k < count; ++k) frames_.push_back((dir / in.get_string()).string());
}

template class SnapshotObserver<2>;
template class SnapshotObserver<3>;
template std::unique_ptr<Observer<2>> make_image_writer<2>(const OutputSpec&, const std::string&,
                                                           const std::string&, double);
template std::unique_ptr<Observer<3>> make_image_writer<3>(const OutputSpec&, const std::string&,
                                                           const std::string&, double);

}  // namespace macromd
