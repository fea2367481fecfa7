#pragma once
// The thermo log: one row of global observables (observe/thermo.hpp) per interval, to
// `thermo.csv` and, optionally, as an aligned table to a terminal stream.
//
// thermo.csv columns (reduced units, energies per particle):
//   step, time, n_particles, temperature, kinetic_energy, potential_energy, total_energy,
//   pressure, momentum_x, momentum_y[, momentum_z], lost, neighbor_rebuilds, bonds_broken,
//   then per tool  tool.<name>.force_x, .force_y[, .force_z], .work, .travel, .penetration
//   and per fixed group  fixed.<name>.force_x, .force_y[, .force_z]  (observe/tool_ledger.hpp)
//   and per analytic wall  wall.<name>.force_<axis>, .work, .position  (core/wall.hpp)
//   and, when the run counts fragments, fragments, largest_fragment  (observe/damage.hpp)
//   then pair_energy, bond_energy, wall_energy, gravity_energy: potential_energy by force term
//   and per body of [output] thermo_bodies  body.<name>.kinetic_energy, .temperature,
//   .com_x, .com_y[, .com_z], .vcom_x, .vcom_y[, .vcom_z]  (observe/thermo.hpp)
// With [output] thermo_norm = "extensive" the energies are sums, not per particle; with
// thermo_com = "kept" temperature and pressure follow LAMMPS (observe/thermo.hpp).
//   and last, when the scenario has [units], time_si: the time in seconds (core/units.hpp)
// The file is written as `thermo.csv.part` and renamed to `thermo.csv` when the run finishes,
// so a file under the final name is always complete.
#include <cstdio>
#include <memory>
#include <ostream>
#include <string>

#include "macromd/observe/observer.hpp"
#include "macromd/observe/thermo.hpp"

namespace macromd {

template <int D>
class ThermoLog final : public Observer<D> {
 public:
  // `csv_path` may be empty (no file); `table` may be null (no table).
  ThermoLog(std::int64_t interval, std::string csv_path, std::ostream* table);
  ~ThermoLog() override;

  void observe(const System<D>& system, const StepInfo<D>& info) override;
  void finish(const System<D>& system) override;
  void write_state(StateWriter& out) const override;
  void read_state(StateReader& in, const System<D>& system) override;

  [[nodiscard]] const std::vector<Thermo<D>>& history() const { return history_; }
  // Printed before each table line (e.g. to clear a live progress line).
  void set_table_line_prefix(std::string prefix) { line_prefix_ = std::move(prefix); }
  // Adds the time_si column: reduced time times `tau` (s). 0: no column.
  void set_time_unit_si(double tau) { time_unit_si_ = tau; }
  // Conventions and per-body columns ([output] thermo_norm, thermo_com, thermo_bodies).
  void set_options(ThermoOptions options) { options_ = std::move(options); }
  [[nodiscard]] static std::string csv_header(const std::vector<ToolAccount<D>>& tools,
                                              const std::vector<Wall>& walls = {},
                                              bool fragments = false,
                                              const std::vector<std::string>& bodies = {});
  [[nodiscard]] static std::string csv_row(const Thermo<D>& t);

 private:
  std::string csv_path_;
  std::FILE* csv_ = nullptr;
  std::ostream* table_;
  std::int64_t rows_printed_ = 0;
  std::string line_prefix_;
  bool header_written_ = false;
  double time_unit_si_ = 0.0;
  ThermoOptions options_;
  std::vector<Thermo<D>> history_;
};

}  // namespace macromd
