#include "macromd/io/extxyz_trajectory.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

namespace macromd {
namespace {

// Atom lines are split at whitespace, so a name keeps its words joined by '_'.
[[nodiscard]] std::string one_word(const std::string& name) {
  std::string out = name.empty() ? "_" : name;
  for (char& c : out)
    if (std::isspace(static_cast<unsigned char>(c))) c = '_';
  return out;
}

// Shortest round-trip text, with a decimal point so that ASE reads it back as a float, not int.
[[nodiscard]] std::string real_text(double x) {
  std::string s = fmt::format("{}", x);
  if (std::isfinite(x) && s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

[[nodiscard]] bool canonical_symbol(const std::string& s) {
  if (!is_chemical_symbol(s)) return false;
  if (!std::isupper(static_cast<unsigned char>(s[0]))) return false;
  return std::all_of(s.begin() + 1, s.end(),
                     [](char c) { return std::islower(static_cast<unsigned char>(c)); });
}

[[nodiscard]] XyzColumn real_column(std::string name, int width, std::vector<double> values) {
  return {std::move(name), 'R', width, std::move(values), {}, {}};
}

}  // namespace

std::vector<std::string> ase_species_labels(const std::vector<std::string>& names) {
  if (std::all_of(names.begin(), names.end(), canonical_symbol)) return names;
  return std::vector<std::string>(names.size(), "X");
}

template <int D>
XyzFrame to_xyz_frame(const TrajectoryFrame<D>& frame) {
  const ColumnValues* species = frame.find(TrajectoryQuantity::kSpecies);
  const ColumnValues* position = frame.find(TrajectoryQuantity::kPosition);
  if (!species || !position)
    throw std::invalid_argument("an extended XYZ frame needs the species and position columns");
  const std::size_t n = frame.n;
  XyzFrame out;
  out.n = n;
  out.has_lattice = true;
  out.lattice = {};
  for (int d = 0; d < 3; ++d) out.lattice[4 * d] = d < D ? frame.box.length(d) : 1.0;
  out.pbc = {};
  for (int d = 0; d < D; ++d) out.pbc[d] = frame.box.periodic(d);
  out.info["Time"] = real_text(frame.time);
  out.info["Step"] = fmt::format("{}", frame.step);
  double lo_z = 0.0;
  if constexpr (D == 3) lo_z = frame.box.lo[2];
  out.info["Origin"] = fmt::format("{} {} {}", real_text(frame.box.lo[0]),
                                   real_text(frame.box.lo[1]), real_text(lo_z));

  std::vector<std::string> labels = ase_species_labels(frame.species_names);
  std::vector<std::string> names;
  for (const std::string& s : frame.species_names) names.push_back(one_word(s));
  for (std::string& s : labels) s = one_word(s);
  XyzColumn symbol{"species", 'S', 1, {}, {}, {}}, type_name{"type_name", 'S', 1, {}, {}, {}};
  for (const std::int64_t s : species->integer) {
    symbol.text.push_back(labels[s]);
    type_name.text.push_back(names[s]);
  }
  out.columns.push_back(std::move(symbol));
  out.columns.push_back(std::move(type_name));
  out.columns.push_back(real_column("pos", 3, three_components<D>(*position)));

  for (const ColumnValues& c : frame.columns) {
    switch (c.quantity) {
      case TrajectoryQuantity::kSpecies:
      case TrajectoryQuantity::kPosition:
        break;  // written first, above
      case TrajectoryQuantity::kId:
        out.columns.push_back({"id", 'I', 1, {}, c.integer, {}});
        break;
      case TrajectoryQuantity::kGroup: {
        XyzColumn group{"group", 'S', 1, {}, {}, {}};
        for (const std::int64_t g : c.integer) group.text.push_back(one_word(frame.group_names[g]));
        out.columns.push_back(std::move(group));
        break;
      }
      case TrajectoryQuantity::kVelocity:
        out.columns.push_back(real_column("velo", 3, three_components<D>(c)));
        break;
      case TrajectoryQuantity::kForce:
        out.columns.push_back(real_column("forces", 3, three_components<D>(c)));
        break;
      default:
        out.columns.push_back(real_column(std::string(column_name(c.quantity)), c.width, c.real));
        break;
    }
  }
  return out;
}

template <int D>
void ExtxyzFormat::append(PartFile& file, const TrajectoryFrame<D>& frame) {
  const XyzFrame xyz = to_xyz_frame(frame);
  file.append_with([&](std::FILE* out) { write_extxyz_frame(out, xyz); });
}

template XyzFrame to_xyz_frame(const TrajectoryFrame<2>&);
template XyzFrame to_xyz_frame(const TrajectoryFrame<3>&);
template void ExtxyzFormat::append(PartFile&, const TrajectoryFrame<2>&);
template void ExtxyzFormat::append(PartFile&, const TrajectoryFrame<3>&);

}  // namespace macromd
