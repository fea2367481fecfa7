// `macromd init`: builds the initial configuration and writes it as extended XYZ (species,
// positions, velocities, ids, body), so a user can look at it before running.
#include <fmt/format.h>

#include "macromd/app/commands.hpp"
#include "macromd/app/scenario_loading.hpp"
#include "macromd/app/system_frame.hpp"
#include "macromd/io/extxyz.hpp"
#include "macromd/setup/build_model.hpp"

namespace macromd {

int init_command(const CommonOptions& options, const std::string& out_file) {
  const Scenario scenario = load_with_overrides(options);
  return with_dimension(scenario, [&]<int D>() {
    const Model<D> model = build_model<D>(scenario);
    write_extxyz(out_file, system_frame(model.system));
    fmt::print("wrote {} particles to {}\n", model.system.particles.n_local(), out_file);
    return 0;
  });
}

}  // namespace macromd
