#include "macromd/io/lammps_data_trajectory.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "macromd/core/error.hpp"
#include "macromd/force/potentials.hpp"
#include "macromd/io/atomic_file.hpp"

namespace macromd {
namespace {

constexpr char kAxis[] = {'x', 'y', 'z'};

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
  out += fmt::format("#   units lj\n#   dimension {}\n#   boundary{}\n#   atom_style atomic\n", D,
                     boundary);
  out += "# then: read_data frame_<step>.data (or final.data), include in.settings.\n";
  if (!walls.empty())
    out += fmt::format("# Reflecting faces are: fix walls all wall/reflect{}\n", walls);
  if (D == 2) out += "# 2D: fix flat all enforce2d\n";
  out += "# Not exported: bonds (springs), gravity, drag, tool and fixed-group motion.\n";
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
  write_lammps_data((folder / name).string(),
                    to_lammps_data(gather_frame(system, info, quantities_)));
}

template LammpsData to_lammps_data(const TrajectoryFrame<2>&);
template LammpsData to_lammps_data(const TrajectoryFrame<3>&);
template std::string lammps_settings<2>(const PairTable&, const Box<2>&);
template std::string lammps_settings<3>(const PairTable&, const Box<3>&);
template class LammpsDataTrajectory<2>;
template class LammpsDataTrajectory<3>;

}  // namespace macromd
