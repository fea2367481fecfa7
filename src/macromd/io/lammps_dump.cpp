#include "macromd/io/lammps_dump.hpp"

#include <fmt/format.h>

#include <iterator>
#include <stdexcept>

namespace macromd {
namespace {

constexpr const char* kVirial2[] = {"xx", "yy", "xy"};
constexpr const char* kVirial3[] = {"xx", "yy", "zz", "xy", "xz", "yz"};

// Vectors get a zero z in 2D: readers take x y z (vx vy vz, fx fy fz) as a set.
[[nodiscard]] int printed_width(const ColumnValues& c) {
  const bool vector = c.quantity == TrajectoryQuantity::kPosition ||
                      c.quantity == TrajectoryQuantity::kVelocity ||
                      c.quantity == TrajectoryQuantity::kForce;
  return vector ? 3 : c.width;
}

template <int D>
void append_names(fmt::memory_buffer& out, const ColumnValues& c) {
  const auto put = std::back_inserter(out);
  switch (c.quantity) {
    case TrajectoryQuantity::kId:
      fmt::format_to(put, " id");
      break;
    case TrajectoryQuantity::kSpecies:
      fmt::format_to(put, " type");
      break;
    case TrajectoryQuantity::kPosition:
      fmt::format_to(put, " x y z");
      break;
    case TrajectoryQuantity::kVelocity:
      fmt::format_to(put, " vx vy vz");
      break;
    case TrajectoryQuantity::kForce:
      fmt::format_to(put, " fx fy fz");
      break;
    case TrajectoryQuantity::kVirial:
      for (int k = 0; k < kSymComponents<D>; ++k)
        fmt::format_to(put, " virial_{}", D == 2 ? kVirial2[k] : kVirial3[k]);
      break;
    default:
      fmt::format_to(put, " {}", column_name(c.quantity));
      break;
  }
}

}  // namespace

template <int D>
std::string format_lammps_dump_frame(const TrajectoryFrame<D>& frame) {
  const ColumnValues* id = frame.find(TrajectoryQuantity::kId);
  const ColumnValues* species = frame.find(TrajectoryQuantity::kSpecies);
  const ColumnValues* position = frame.find(TrajectoryQuantity::kPosition);
  if (!id || !species || !position)
    throw std::invalid_argument("a LAMMPS dump frame needs the id, species and position columns");
  std::vector<const ColumnValues*> columns = {id, species, position};
  for (const ColumnValues& c : frame.columns)
    if (&c != id && &c != species && &c != position) columns.push_back(&c);

  fmt::memory_buffer out;
  const auto put = std::back_inserter(out);
  fmt::format_to(put, "ITEM: TIMESTEP\n{}\nITEM: NUMBER OF ATOMS\n{}\nITEM: BOX BOUNDS", frame.step,
                 frame.n);
  for (int d = 0; d < 3; ++d)
    fmt::format_to(put, " {}", d >= D || frame.box.periodic(d) ? "pp" : "ff");
  fmt::format_to(put, "\n");
  for (int d = 0; d < D; ++d) fmt::format_to(put, "{} {}\n", frame.box.lo[d], frame.box.hi[d]);
  if constexpr (D == 2) fmt::format_to(put, "-0.5 0.5\n");
  fmt::format_to(put, "ITEM: ATOMS");
  for (const ColumnValues* c : columns) append_names<D>(out, *c);
  fmt::format_to(put, "\n");

  for (std::size_t i = 0; i < frame.n; ++i) {
    bool first = true;
    for (const ColumnValues* c : columns) {
      if (!first) out.push_back(' ');
      first = false;
      if (c->quantity == TrajectoryQuantity::kId) {
        fmt::format_to(put, "{}", c->integer[i]);
        continue;
      }
      if (is_integer_column(c->quantity)) {  // species and group, counted from 1
        fmt::format_to(put, "{}", c->integer[i] + 1);
        continue;
      }
      const auto w = static_cast<std::size_t>(c->width);
      for (std::size_t k = 0; k < w; ++k)
        fmt::format_to(put, "{}{}", k == 0 ? "" : " ", c->real[i * w + k]);
      for (int k = c->width; k < printed_width(*c); ++k) fmt::format_to(put, " 0");
    }
    out.push_back('\n');
  }
  return fmt::to_string(out);
}

template std::string format_lammps_dump_frame(const TrajectoryFrame<2>&);
template std::string format_lammps_dump_frame(const TrajectoryFrame<3>&);

}  // namespace macromd
