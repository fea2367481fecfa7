#include "macromd/io/thermo_log.hpp"

#include <fmt/format.h>
#include <stdio_ext.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "macromd/core/error.hpp"
#include "macromd/io/csv_field.hpp"
#include "macromd/io/output_start.hpp"

namespace macromd {

template <int D>
ThermoLog<D>::ThermoLog(std::int64_t interval, std::string csv_path, std::ostream* table)
    : Observer<D>(interval), csv_path_(std::move(csv_path)), table_(table) {
  if (csv_path_.empty()) return;
  const std::string part = csv_path_ + ".part";
  csv_ = open_growing_file(part);  // kept and continued by a resumed run
  if (!csv_) throw RunError(fmt::format("cannot write {}: {}", part, std::strerror(errno)));
}

template <int D>
ThermoLog<D>::~ThermoLog() {
  if (csv_) std::fclose(csv_);
}

template <int D>
std::string ThermoLog<D>::csv_header(const std::vector<ToolAccount<D>>& tools,
                                     const std::vector<Wall>& walls, bool fragments,
                                     const std::vector<std::string>& bodies) {
  std::string h =
      "step,time,n_particles,temperature,kinetic_energy,potential_energy,total_energy,pressure";
  for (int d = 0; d < D; ++d) h += fmt::format(",momentum_{}", kAxisName[d]);
  h += ",lost,neighbor_rebuilds,bonds_broken";
  // Names are the user's: quoted as RFC 4180 asks when they hold a comma or a quote.
  const auto column = [&h](const std::string& name) {
    h += ',';
    h += csv_field(name);
  };
  for (const ToolAccount<D>& a : tools) {
    const std::string prefix = fmt::format("{}.{}.", a.kinematic ? "tool" : "fixed", a.name);
    for (int d = 0; d < D; ++d) column(fmt::format("{}force_{}", prefix, kAxisName[d]));
    if (a.kinematic)
      for (const char* q : {"work", "travel", "penetration"}) column(prefix + q);
  }
  // A plane without friction feels only a normal force: one force column, along its axis.
  for (const Wall& w : walls) {
    column(fmt::format("wall.{}.force_{}", w.name, kAxisName[w.axis]));
    column(fmt::format("wall.{}.work", w.name));
    column(fmt::format("wall.{}.position", w.name));
  }
  if (fragments) h += ",fragments,largest_fragment";
  h += ",pair_energy,bond_energy,wall_energy,gravity_energy";
  for (const std::string& name : bodies) {
    h += fmt::format(",body.{0}.kinetic_energy,body.{0}.temperature", name);
    for (int d = 0; d < D; ++d) h += fmt::format(",body.{}.com_{}", name, kAxisName[d]);
    for (int d = 0; d < D; ++d) h += fmt::format(",body.{}.vcom_{}", name, kAxisName[d]);
  }
  return h;
}

template <int D>
std::string ThermoLog<D>::csv_row(const Thermo<D>& t) {
  std::string r =
      fmt::format("{},{:.15g},{},{:.15g},{:.15g},{:.15g},{:.15g},{:.15g}", t.step, t.time, t.n,
                  t.temperature, t.kinetic_energy, t.potential_energy, t.total_energy, t.pressure);
  for (int d = 0; d < D; ++d) r += fmt::format(",{:.15g}", t.momentum[d]);
  r += fmt::format(",{},{},{}", t.lost, t.neighbor_rebuilds, t.bonds_broken);
  for (const ToolAccount<D>& a : t.tools) {
    for (int d = 0; d < D; ++d) r += fmt::format(",{:.15g}", a.force[d]);
    if (a.kinematic) r += fmt::format(",{:.15g},{:.15g},{:.15g}", a.work, a.travel, a.penetration);
  }
  for (const Wall& w : t.walls)
    r += fmt::format(",{:.15g},{:.15g},{:.15g}", w.force, w.work, w.position);
  if (t.fragments) r += fmt::format(",{},{}", t.fragments->fragments, t.fragments->largest);
  r += fmt::format(",{:.15g},{:.15g},{:.15g},{:.15g}", t.pair_energy, t.bond_energy, t.wall_energy,
                   t.gravity_energy);
  for (const BodyThermo<D>& b : t.bodies) {
    r += fmt::format(",{:.15g},{:.15g}", b.kinetic_energy, b.temperature);
    for (int d = 0; d < D; ++d) r += fmt::format(",{:.15g}", b.com[d]);
    for (int d = 0; d < D; ++d) r += fmt::format(",{:.15g}", b.com_velocity[d]);
  }
  return r;
}

template <int D>
void ThermoLog<D>::observe(const System<D>& system, const StepInfo<D>& info) {
  Thermo<D> t = measure_thermo(system, *info.velocity, options_);
  t.neighbor_rebuilds = info.neighbor_rebuilds;
  if (info.tools) t.tools = info.tools->accounts();
  if (info.damage && info.damage->counts_fragments()) t.fragments = info.damage->fragments();
  history_.push_back(t);
  if (csv_ && !header_written_) {
    // The tool columns are known only once the engine has opened its ledger.
    const std::string si = time_unit_si_ > 0 ? ",time_si" : "";
    const std::string header =
        csv_header(t.tools, t.walls, t.fragments.has_value(), options_.names) + si + "\n";
    if (std::fputs(header.c_str(), csv_) == EOF)
      throw RunError(fmt::format("cannot write {}.part: {}", csv_path_, std::strerror(errno)));
    header_written_ = true;
  }
  if (csv_) {
    const std::string si = time_unit_si_ > 0 ? fmt::format(",{:.15g}", t.time * time_unit_si_) : "";
    const std::string row = csv_row(t) + si + "\n";
    // Flushed at every line: what a stopped or killed run leaves is whole up to its last row. A
    // row that fails (full disk, file-size limit) is cut off again, so the file stays whole.
    const long whole = std::ftell(csv_);
    if (std::fputs(row.c_str(), csv_) == EOF || std::fflush(csv_) != 0) {
      const std::string reason = std::strerror(errno);
      __fpurge(csv_);
      if (whole >= 0) (void)!ftruncate(fileno(csv_), whole);
      std::fclose(csv_);
      csv_ = nullptr;
      throw RunError(fmt::format("cannot write {}.part: {}", csv_path_, reason));
    }
  }
  if (table_) {
    *table_ << line_prefix_;
    if (rows_printed_ % 40 == 0)
      *table_ << fmt::format("{:>10} {:>10} {:>9} {:>12} {:>13} {:>13} {:>13} {:>11}\n", "step",
                             "time", "N", "temperature", "kinetic", "potential", "total",
                             "pressure");
    *table_ << fmt::format(
        "{:>10} {:>10.4f} {:>9} {:>12.6f} {:>13.8f} {:>13.8f} {:>13.8f} {:>11.5f}\n", t.step,
        t.time, t.n, t.temperature, t.kinetic_energy, t.potential_energy, t.total_energy,
        t.pressure);
    table_->flush();
    ++rows_printed_;
  }
}

template <int D>
void ThermoLog<D>::finish(const System<D>&) {
  if (!csv_) return;
  const bool flushed = std::fflush(csv_) == 0;
  const bool closed = std::fclose(csv_) == 0;
  csv_ = nullptr;
  if (!flushed || !closed)
    throw RunError(fmt::format("cannot complete {}.part: {}", csv_path_, std::strerror(errno)));
  std::error_code ec;
  std::filesystem::rename(csv_path_ + ".part", csv_path_, ec);
  if (ec)
    throw RunError(
        fmt::format("cannot rename {}.part to {}: {}", csv_path_, csv_path_, ec.message()));
}

template <int D>
void ThermoLog<D>::write_state(StateWriter& out) const {
  out.tag("thermo");
  out.put<char>(header_written_);
  out.put(rows_printed_);
}

template <int D>
void ThermoLog<D>::read_state(StateReader& in, const System<D>& /*system*/) {
  in.expect("thermo");
  header_written_ = in.get<char>() != 0;
  rows_printed_ = in.get<std::int64_t>();
}

template class ThermoLog<2>;
template class ThermoLog<3>;

}  // namespace macromd
