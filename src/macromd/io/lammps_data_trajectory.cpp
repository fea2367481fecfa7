#include "macromd/io/lammps_data_trajectory.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <system_error>

#include "macromd/core/boundary_rules.hpp"
#include "macromd/core/error.hpp"
#include "macromd/force/potentials.hpp"
#include "macromd/io/atomic_file.hpp"

namespace macromd {
namespace {

constexpr char kAxis[] = {'x', 'y', 'z'};

// The image flags of the frame's atoms (in id order, as gather_frame lists them), and the
// unbroken bonds as harmonic bonds: one bond type per distinct (k, r0), in order of first
// appearance, with Bond Coeffs K = k / 2 (LAMMPS's E = K (r - r0)^2). Bonded frames are written
// in atom style bond.
template <int D>
void add_images_and_bonds(const System<D>& system, LammpsData& data) {
  const auto& p = system.particles;
  std::vector<std::size_t> order(p.n_local());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return p.id[a] < p.id[b]; });
  // Wrapped into the box along periodic axes, as LAMMPS's write_data does: between neighbour
  // list rebuilds a particle may be a little outside, and its file would then read back wrapped,
  // with one image more.
  for (std::size_t k = 0; k < data.atoms.size() && k < order.size(); ++k)
    for (int d = 0; d < D; ++d) {
      int image = p.image[d][order[k]];
      double& x = data.atoms[k].x[d];
      if (system.box.periodic(d)) {
        const double w = wrap_periodic(x, system.box.lo[d], system.box.length(d));
        if (w != x) image += static_cast<int>(std::lround((x - w) / system.box.length(d)));
        x = w;
      }
      data.atoms[k].image[d] = image;
    }
  std::map<std::pair<double, double>, int> types;
  for (const Bond& b : system.bonds) {
    if (b.broken) continue;
    const auto [it, fresh] =
        types.try_emplace({b.stiffness, b.rest_length}, static_cast<int>(types.size()) + 1);
    if (fresh) data.bond_coeffs.push_back({0.5 * b.stiffness, b.rest_length, 0});
    data.bonds.push_back({static_cast<std::int64_t>(data.bonds.size()) + 1, it->second, b.a, b.b});
  }
  data.n_bond_types = static_cast<int>(data.bond_coeffs.size());
  if (!data.bonds.empty()) data.atom_style = "bond";
}

}  // namespace

template <int D>
LammpsData to_lammps_data(const TrajectoryFrame<D>& frame) {
  const ColumnValues* id = frame.find(TrajectoryQuantity::kId);
  const ColumnValues* species = frame.find(TrajectoryQuantity::kSpecies);
  const ColumnValues* position = frame.find(TrajectoryQuantity::kPosition);
  const ColumnValues* velocity = frame.find(TrajectoryQuantity::kVelocity);
  if (!id || !species || !position)
    throw std::invalid_argument("a LAMMPS data frame needs the id, species and position columns");
  LammpsData data;
  data.title =
      fmt::format("macromd frame: step {} time {} (LAMMPS units lj)", frame.step, frame.time);
  for (int d = 0; d < 3; ++d) {
    data.lo[d] = d < D ? frame.box.lo[d] : -0.5;  // LAMMPS 2D: a thin periodic z around z = 0
    data.hi[d] = d < D ? frame.box.hi[d] : 0.5;
  }
  data.n_types = static_cast<int>(frame.species_names.size());
  data.masses = frame.species_masses;
  data.atoms.reserve(frame.n);
  for (std::size_t i = 0; i < frame.n; ++i) {
    LammpsAtom atom{id->integer[i], static_cast<int>(species->integer[i]) + 1, {}, {}};
    for (int d = 0; d < D; ++d) atom.x[d] = position->real[i * D + d];
    data.atoms.push_back(atom);
  }
  if (velocity) {
    data.velocities.resize(frame.n);
    for (std::size_t i = 0; i < frame.n; ++i)
      for (int d = 0; d < D; ++d) data.velocities[i][d] = velocity->real[i * D + d];
  }
  return data;
}

template <int D>
std::string lammps_settings(const PairTable& pairs, const Box<D>& box) {
  std::string boundary, walls;
  for (int d = 0; d < 3; ++d) {
    const bool periodic = d >= D || box.periodic(d);
    boundary += periodic ? " p" : " f";
    if (d < D && box.boundary[d] == Boundary::kReflecting)
      walls += fmt::format(" {0}lo EDGE {0}hi EDGE", kAxis[d]);
  }
  std::string out;
  out +=
      "# Pair style of the data files in this folder, written by macromd: LJ 12/6 truncated at\n";
  out += "# each pair's cutoff and shifted to zero there. Before read_data:\n";
  out += fmt::format(
      "#   units lj\n#   dimension {}\n#   boundary{}\n#   atom_style atomic (bond, when the "
      "files have Bonds)\n",
      D, boundary);
  out += "# then: read_data frame_<step>.data (or final.data), include in.settings.\n";
  if (!walls.empty())
    out += fmt::format("# Reflecting faces are: fix walls all wall/reflect{}\n", walls);
  if (D == 2) out += "# 2D: fix flat all enforce2d\n";
  out += "# Bonds (springs) are in the data files with their Bond Coeffs (bond_style harmonic,\n";
  out += "# K = k/2): with bonds, also 'bond_style harmonic' and 'special_bonds lj 0 1 1'\n";
  out += "# (bonded partners do not also interact by LJ). Not exported: bond damping and break\n";
  out += "# strain, gravity, drag, tool and fixed-group motion.\n";
  std::vector<std::string> styles;  // LAMMPS styles of the pairs, in order of appearance
  for (int a = 0; a < pairs.size(); ++a)
    for (int b = a; b < pairs.size(); ++b) {
      const std::string style = lammps_style(pairs(a, b));
      if (std::find(styles.begin(), styles.end(), style) == styles.end()) styles.push_back(style);
    }
  if (styles.size() == 1 && styles[0] == "lj/cut") {
    out += fmt::format("pair_style lj/cut {:.17g}\n", pairs.max_cutoff());
    for (int a = 0; a < pairs.size(); ++a)
      for (int b = a; b < pairs.size(); ++b)
        out += fmt::format("pair_coeff {} {} {:.17g} {:.17g} {:.17g}  # {} {}\n", a + 1, b + 1,
                           pairs(a, b).epsilon, pairs(a, b).sigma, pairs(a, b).cutoff,
                           pairs.species()[a].name, pairs.species()[b].name);
  } else {
    // Each pair its own style (force/potentials.hpp knows the translation).
    const double rc = std::max(pairs.max_cutoff(), 1e-6);  // zero needs a cutoff > 0
    out += "pair_style hybrid";
    for (const std::string& style : styles) out += fmt::format(" {} {:.17g}", style, rc);
    out += "\n";
    for (int a = 0; a < pairs.size(); ++a)
      for (int b = a; b < pairs.size(); ++b)
        out += fmt::format("pair_coeff {} {} {}  # {} {}\n", a + 1, b + 1,
                           lammps_pair_coeff(pairs(a, b)), pairs.species()[a].name,
                           pairs.species()[b].name);
  }
  out += "pair_modify shift yes\n";
  return out;
}

std::string lammps_data_frame_name(std::int64_t step) {
  return fmt::format("frame_{:06d}.data", step);
}

template <int D>
LammpsDataTrajectory<D>::LammpsDataTrajectory(std::int64_t interval, std::string folder,
                                              bool final_only,
                                              const std::vector<TrajectoryQuantity>& columns)
    : Observer<D>(interval),
      quantities_(with_required(
          {TrajectoryQuantity::kId, TrajectoryQuantity::kSpecies, TrajectoryQuantity::kPosition},
          columns)),
      needs_state_(macromd::needs_state(quantities_)),
      folder_(std::move(folder)),
      final_only_(final_only) {
  std::error_code ec;
  std::filesystem::create_directories(folder_, ec);
  if (ec) throw RunError(fmt::format("cannot create folder {}: {}", folder_, ec.message()));
}

template <int D>
void LammpsDataTrajectory<D>::observe(const System<D>& system, const StepInfo<D>& info) {
  const std::filesystem::path folder(folder_);
  if (!settings_written_) {  // the pair table and box never change during a run
    write_file_atomically((folder / "in.settings").string(),
                          lammps_settings<D>(system.pairs, system.box));
    settings_written_ = true;
  }
  const std::string name = final_only_ ? "final.data" : lammps_data_frame_name(system.step);
  LammpsData data = to_lammps_data(gather_frame(system, info, quantities_));
  add_images_and_bonds(system, data);
  write_lammps_data((folder / name).string(), data);
}

template LammpsData to_lammps_data(const TrajectoryFrame<2>&);
template LammpsData to_lammps_data(const TrajectoryFrame<3>&);
template std::string lammps_settings<2>(const PairTable&, const Box<2>&);
template std::string lammps_settings<3>(const PairTable&, const Box<3>&);
template class LammpsDataTrajectory<2>;
template class LammpsDataTrajectory<3>;

}  // namespace macromd
