#include "macromd/app/outputs.hpp"

#include <fmt/format.h>

#include <set>

#include "macromd/app/field_outputs.hpp"
#include "macromd/core/error.hpp"
#include "macromd/io/trajectory_columns.hpp"
#include "macromd/io/trajectory_factory.hpp"
#include "macromd/render/snapshot_observer.hpp"

namespace macromd {

void validate_outputs(const Scenario& scenario) {
  std::set<std::string> files;
  for (const OutputSpec& spec : scenario.output.trajectories) {
    const std::string file = trajectory_file(spec);
    (void)parse_trajectory_columns(spec.columns, spec.origin);
    if (!files.insert(file).second)
      throw InputError(fmt::format("two trajectory outputs write {}", file), spec.origin.table,
                       "give one of them another format or file");
  }
  validate_field_outputs(scenario);  // [[output.field]], [[output.profile]], [[output.probe]]
  std::set<std::string> image_dirs;
  for (const OutputSpec& spec : scenario.output.images) {
    const ImageSettings settings = read_image_settings(spec, scenario.simulation.dimension);
    if (!image_dirs.insert(settings.directory).second)
      throw InputError(fmt::format("two image outputs write into {}/", settings.directory),
                       spec.origin.table, "give one of them another directory");
  }
}

}  // namespace macromd
