#include "macromd/io/trajectory_factory.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <system_error>

#include "macromd/core/error.hpp"
#include "macromd/io/extxyz_trajectory.hpp"
#include "macromd/io/h5md_trajectory.hpp"
#include "macromd/io/lammps_data_trajectory.hpp"
#include "macromd/io/lammps_dump.hpp"
#include "macromd/io/trajectory_columns.hpp"
#include "macromd/io/vtu_writer.hpp"
#include "macromd/scenario/output_options.hpp"
#include "macromd/scenario/schema.hpp"
#include "macromd/scenario/suggest.hpp"

namespace macromd {
namespace {

namespace fs = std::filesystem;

// The value of option `key` (TOML text) parsed as TOML, or nullopt when it is not of type T.
template <class T>
[[nodiscard]] std::optional<T> option_value(const OutputSpec& spec, const std::string& key) {
  OutputOptions options(spec, "output.trajectory");
  if (const toml::node* n = options.node(key))
    if (const auto v = n->value_exact<T>()) return *v;
  return std::nullopt;
}

// h5md: compression = 0 ... 9 (deflate level; 0, the default, is none).
[[nodiscard]] int h5md_compression(const OutputSpec& spec) {
  if (!spec.options.contains("compression")) return 0;
  const auto level = option_value<std::int64_t>(spec, "compression");
  if (!level || *level < 0 || *level > 9)
    throw InputError(fmt::format("trajectory compression: expected an integer 0 ... 9, got {}",
                                 spec.options.at("compression")),
                     spec.origin.of("compression"),
                     "compression = 1 (gzip level 1, with shuffle); 0 writes uncompressed");
  return static_cast<int>(*level);
}

// lammps-data: final = true writes one final.data, rewritten at each frame.
[[nodiscard]] bool lammps_data_final(const OutputSpec& spec) {
  if (!spec.options.contains("final")) return false;
  const auto final_only = option_value<bool>(spec, "final");
  if (!final_only)
    throw InputError(
        fmt::format("trajectory final: expected true or false, got {}", spec.options.at("final")),
        spec.origin.of("final"), "final = true writes only final.data, the last frame");
  return *final_only;
}

// A data file holds ids, types, positions and velocities, nothing else.
void check_lammps_data_columns(const OutputSpec& spec,
                               const std::vector<TrajectoryQuantity>& columns) {
  for (const TrajectoryQuantity q : columns)
    if (q != TrajectoryQuantity::kId && q != TrajectoryQuantity::kSpecies &&
        q != TrajectoryQuantity::kPosition && q != TrajectoryQuantity::kVelocity)
      throw InputError(
          fmt::format("a lammps-data trajectory cannot hold column '{}'", column_name(q)),
          spec.origin.of("columns"),
          "LAMMPS data files hold id, species, position and velocity; write the others with "
          "another format");
}

// A TOML string value given as TOML text ("\"run.extxyz\"").
[[nodiscard]] std::string option_string(const OutputSpec& spec, const std::string& key) {
  if (const auto s = option_value<std::string>(spec, key)) return *s;
  throw InputError(
      fmt::format("trajectory {}: expected a string, got {}", key, spec.options.at(key)),
      spec.origin.of(key), fmt::format("write {} = \"name\"", key));
}

// The trajectory formats: one row each. A format is its writer (an Observer), its row here and
// its name in the schema's `format` choices (scenario/schema.cpp; TrajectoryFormats.* checks
// that the two lists agree).
template <int D>
using WriterMaker =
    std::unique_ptr<Observer<D>> (*)(const OutputSpec& spec, const std::string& path,
                                     const std::vector<TrajectoryQuantity>& columns);

struct Format {
  std::string_view name;
  std::string_view default_file;
  std::string_view option;  // the format's own option besides `file`, or empty
  // Checks the format's own options and columns (InputError at the key); may be null.
  void (*check)(const OutputSpec& spec);
  // The extension a `file` must have, and why (empty: any).
  std::string_view extension, extension_reason;
  WriterMaker<2> make_2d;
  WriterMaker<3> make_3d;
};

template <int D>
std::unique_ptr<Observer<D>> make_extxyz(const OutputSpec& spec, const std::string& path,
                                         const std::vector<TrajectoryQuantity>& columns) {
  return std::make_unique<ExtxyzTrajectory<D>>(spec.every, path, columns);
}
template <int D>
std::unique_ptr<Observer<D>> make_lammps_dump(const OutputSpec& spec, const std::string& path,
                                              const std::vector<TrajectoryQuantity>& columns) {
  return std::make_unique<LammpsDumpTrajectory<D>>(spec.every, path, columns);
}
// The .pvd collection at `path`, its frames in the folder of the same name without .pvd.
template <int D>
std::unique_ptr<Observer<D>> make_vtu(const OutputSpec& spec, const std::string& path,
                                      const std::vector<TrajectoryQuantity>& columns) {
  fs::path frames = path;
  frames.replace_extension();
  return std::make_unique<VtuTrajectory<D>>(spec.every, path, frames.string(),
                                            frames.filename().generic_string(), columns);
}
template <int D>
std::unique_ptr<Observer<D>> make_h5md(const OutputSpec& spec, const std::string& path,
                                       const std::vector<TrajectoryQuantity>& columns) {
  return std::make_unique<H5mdTrajectory<D>>(spec.every, path, columns, h5md_compression(spec));
}
template <int D>
std::unique_ptr<Observer<D>> make_lammps_data(const OutputSpec& spec, const std::string& path,
                                              const std::vector<TrajectoryQuantity>& columns) {
  return std::make_unique<LammpsDataTrajectory<D>>(spec.every, path, lammps_data_final(spec),
                                                   columns);
}

void check_h5md(const OutputSpec& spec) { (void)h5md_compression(spec); }
void check_lammps_data(const OutputSpec& spec) {
  (void)lammps_data_final(spec);
  check_lammps_data_columns(spec, parse_trajectory_columns(spec.columns, spec.origin));
}

constexpr std::string_view kPvdReason =
    "it names the ParaView collection; the frames go to the folder of the same name without .pvd";

const Format kFormats[] = {
    {"extxyz", "trajectory.extxyz", "", nullptr, "", "", &make_extxyz<2>, &make_extxyz<3>},
    {"lammps-dump", "trajectory.dump", "", nullptr, "", "", &make_lammps_dump<2>,
     &make_lammps_dump<3>},
    {"vtu", "trajectory.pvd", "", nullptr, ".pvd", kPvdReason, &make_vtu<2>, &make_vtu<3>},
    {"h5md", "trajectory.h5", "compression", &check_h5md, "", "", &make_h5md<2>, &make_h5md<3>},
    {"lammps-data", "lammps", "final", &check_lammps_data, "", "", &make_lammps_data<2>,
     &make_lammps_data<3>},
};

[[nodiscard]] const Format& find_format(const OutputSpec& spec) {
  for (const Format& f : kFormats)
    if (f.name == spec.format) return f;
  // The formats the parser allows (scenario/schema.cpp), each of which has a row above.
  const std::vector<std::string>& names = schema_choices("output.trajectory", "format");
  const std::vector<std::string> all_but_last(names.begin(), names.end() - 1);
  throw InputError(fmt::format("'{}' is not a trajectory format", spec.format),
                   spec.origin.of("format"),
                   fmt::format("use {} or {}", join(all_but_last), names.back()));
}

}  // namespace

std::vector<std::string> trajectory_format_names() {
  std::vector<std::string> names;
  for (const Format& f : kFormats) names.emplace_back(f.name);
  return names;
}

std::string trajectory_file(const OutputSpec& spec) {
  const Format& format = find_format(spec);
  for (const auto& [key, value] : spec.options)
    if (key != "file" && key != format.option)
      throw InputError(fmt::format("trajectory format '{}' has no option '{}'", spec.format, key),
                       spec.origin.of(key),
                       format.option.empty()
                           ? std::string("its only option is file = \"name\"")
                           : fmt::format("its options are file and {}", format.option));
  if (format.check) format.check(spec);
  if (!spec.options.contains("file")) return std::string(format.default_file);
  const std::string file = option_string(spec, "file");
  const fs::path path(file);
  const bool escapes =
      std::any_of(path.begin(), path.end(), [](const fs::path& p) { return p == ".."; });
  if (file.empty() || path.is_absolute() || escapes || !path.has_filename())
    throw InputError(
        fmt::format("trajectory file '{}' is not a file name inside the run directory", file),
        spec.origin.of("file"), "write a relative path without '..', e.g. \"traj.extxyz\"");
  if (!format.extension.empty() && path.extension() != format.extension)
    throw InputError(
        fmt::format("{} trajectory file '{}' must end in {}", format.name, file, format.extension),
        spec.origin.of("file"), std::string(format.extension_reason));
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
  const Format& format = find_format(spec);
  if constexpr (D == 2)
    return format.make_2d(spec, path.string(), columns);
  else
    return format.make_3d(spec, path.string(), columns);
}

template std::unique_ptr<Observer<2>> make_trajectory_writer<2>(const OutputSpec&,
                                                                const std::string&);
template std::unique_ptr<Observer<3>> make_trajectory_writer<3>(const OutputSpec&,
                                                                const std::string&);

}  // namespace macromd
