#include "macromd/io/trajectory_factory.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <system_error>

#include "macromd/core/error.hpp"
#include "macromd/io/extxyz_trajectory.hpp"
#include "macromd/io/lammps_dump.hpp"
#include "macromd/io/trajectory_columns.hpp"
#include "macromd/io/vtu_writer.hpp"
#include "macromd/scenario/toml_reader.hpp"

namespace macromd {
namespace {

namespace fs = std::filesystem;

struct Format {
  std::string_view name;
  std::string_view default_file;
};

constexpr Format kFormats[] = {
    {"extxyz", "trajectory.extxyz"},
    {"lammps-dump", "trajectory.dump"},
    {"vtu", "trajectory.pvd"},
};

[[nodiscard]] const Format& find_format(const OutputSpec& spec) {
  for (const Format& f : kFormats)
    if (f.name == spec.format) return f;
  if (spec.format == "h5md")
    throw InputError("trajectory format 'h5md' is not available yet", spec.origin.of("format"),
                     "use extxyz, lammps-dump or vtu");
  throw InputError(fmt::format("'{}' is not a trajectory format", spec.format),
                   spec.origin.of("format"), "use extxyz, lammps-dump or vtu");
}

// A TOML string value given as TOML text ("\"run.extxyz\"").
[[nodiscard]] std::string option_string(const OutputSpec& spec, const std::string& key) {
  const std::string& text = spec.options.at(key);
  const SourcePosition where = spec.origin.of(key);
  try {
    const toml::table t = toml::parse("value = " + text);
    if (const auto* s = t["value"].as_string()) return s->get();
  } catch (const toml::parse_error&) {
  }
  throw InputError(fmt::format("trajectory {}: expected a string, got {}", key, text), where,
                   fmt::format("write {} = \"name\"", key));
}

}  // namespace

std::string trajectory_file(const OutputSpec& spec) {
  const Format& format = find_format(spec);
  for (const auto& [key, value] : spec.options)
    if (key != "file")
      throw InputError(fmt::format("trajectory format '{}' has no option '{}'", spec.format, key),
                       spec.origin.of(key), "the only trajectory option is file = \"name\"");
  if (!spec.options.contains("file")) return std::string(format.default_file);
  const std::string file = option_string(spec, "file");
  const fs::path path(file);
  const bool escapes =
      std::any_of(path.begin(), path.end(), [](const fs::path& p) { return p == ".."; });
  if (file.empty() || path.is_absolute() || escapes || !path.has_filename())
    throw InputError(
        fmt::format("trajectory file '{}' is not a file name inside the run directory", file),
        spec.origin.of("file"), "write a relative path without '..', e.g. \"traj.extxyz\"");
  if (spec.format == "vtu" && path.extension() != ".pvd")
    throw InputError(fmt::format("vtu trajectory file '{}' must end in .pvd", file),
                     spec.origin.of("file"),
                     "it names the ParaView collection; the frames go to the folder of the same "
                     "name without .pvd");
  return path.lexically_normal().generic_string();
}

template <int D>
std::unique_ptr<Observer<D>> make_trajectory_writer(const OutputSpec& spec,
                                                    const std::string& run_dir) {
  const std::string file = trajectory_file(spec);
  if (spec.every < 0)
    throw InputError(fmt::format("trajectory every must be >= 0, got {}", spec.every),
                     spec.origin.of("every"), "every = 1000 writes every 1000th step");
  const std::vector<TrajectoryQuantity> columns =
      parse_trajectory_columns(spec.columns, spec.origin);

  const fs::path path = fs::path(run_dir) / file;
  std::error_code ec;
  fs::create_directories(path.parent_path(), ec);
  if (ec)
    throw RunError(
        fmt::format("cannot create folder {}: {}", path.parent_path().string(), ec.message()));
  if (spec.format == "extxyz")
    return std::make_unique<ExtxyzTrajectory<D>>(spec.every, path.string(), columns);
  if (spec.format == "lammps-dump")
    return std::make_unique<LammpsDumpTrajectory<D>>(spec.every, path.string(), columns);
  fs::path frames = path;
  frames.replace_extension();
  return std::make_unique<VtuTrajectory<D>>(spec.every, path.string(), frames.string(),
                                            frames.filename().generic_string(), columns);
}

template std::unique_ptr<Observer<2>> make_trajectory_writer<2>(const OutputSpec&,
                                                                const std::string&);
template std::unique_ptr<Observer<3>> make_trajectory_writer<3>(const OutputSpec&,
                                                                const std::string&);

}  // namespace macromd
