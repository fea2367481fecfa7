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

template <int D>
void enable_damage_tracking(Simulation<D>& sim, const Scenario& scenario) {
  const OutputSection& out = scenario.output;
  bool wanted = out.fragments;
  for (const OutputSpec& spec : out.trajectories)
    wanted = wanted || needs_contacts(parse_trajectory_columns(spec.columns, spec.origin));
  for (const OutputSpec& spec : out.images)
    wanted = wanted || (!spec.columns.empty() && (spec.columns.front() == "coordination" ||
                                                  spec.columns.front() == "damage"));
  if (!wanted) return;
  try {
    sim.track_damage(out.contact_distance, out.fragments);
  } catch (const InputError& e) {
    throw InputError(fmt::format("output.contact_distance: {}", e.what()),
                     out.origin.of("contact_distance"), e.hint());
  }
}

template void enable_damage_tracking<2>(Simulation<2>&, const Scenario&);
template void enable_damage_tracking<3>(Simulation<3>&, const Scenario&);

}  // namespace macromd
