// `macromd init`: builds the initial configuration and writes it as extended XYZ (species,
// positions, velocities, ids, body), so a user can look at it before running.
#include <fmt/format.h>

#include "macromd/app/commands.hpp"
#include "macromd/app/scenario_loading.hpp"
#include "macromd/io/extxyz.hpp"
#include "macromd/setup/build_model.hpp"

namespace macromd {
namespace {

template <int D>
XyzFrame initial_frame(const System<D>& system) {
  const auto& p = system.particles;
  const std::size_t n = p.n_local();
  XyzFrame frame;
  frame.n = n;
  frame.has_lattice = true;
  for (int d = 0; d < 3; ++d) {
    frame.lattice[4 * d] = d < D ? system.box.length(d) : 1.0;
    frame.pbc[d] = d < D && system.box.periodic(d);
  }
  std::string origin;
  for (int d = 0; d < 3; ++d)
    origin += fmt::format("{}{}", d ? " " : "", d < D ? system.box.lo[d] : 0.0);
  frame.info["Origin"] = "\"" + origin + "\"";
  frame.info["Time"] = fmt::format("{}", system.time);
  frame.info["Step"] = fmt::format("{}", system.step);

  XyzColumn species{"species", 'S', 1, {}, {}, {}};
  XyzColumn pos{"pos", 'R', 3, {}, {}, {}};
  XyzColumn velo{"velo", 'R', 3, {}, {}, {}};
  XyzColumn id{"id", 'I', 1, {}, {}, {}};
  XyzColumn body{"body", 'S', 1, {}, {}, {}};
  for (std::size_t i = 0; i < n; ++i) {
    species.text.push_back(system.pairs.species()[p.species[i]].name);
    for (int d = 0; d < 3; ++d) {
      pos.real.push_back(d < D ? p.x[d][i] : 0.0);
      velo.real.push_back(d < D ? p.v[d][i] : 0.0);
    }
    id.integer.push_back(p.id[i]);
    body.text.push_back(system.groups[p.group[i]].name);
  }
  frame.columns = {species, pos, velo, id, body};
  return frame;
}

}  // namespace

int init_command(const CommonOptions& options, const std::string& out_file) {
  const Scenario scenario = load_with_overrides(options);
  return with_dimension(scenario, [&]<int D>() {
    const Model<D> model = build_model<D>(scenario);
    write_extxyz(out_file, initial_frame(model.system));
    fmt::print("wrote {} particles to {}\n", model.system.particles.n_local(), out_file);
    return 0;
  });
}

}  // namespace macromd
