#include "macromd/app/outputs.hpp"

#include <fmt/format.h>

#include <set>

#include "macromd/core/error.hpp"
#include "macromd/io/trajectory_columns.hpp"
#include "macromd/io/trajectory_factory.hpp"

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
}

}  // namespace macromd
