// `macromd sweep`: runs a scenario over a list of values in process (the code path of `macromd
// run`), then compares the fields of successive values.
#include "macromd/app/sweep_command.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "macromd/analysis/field_compare.hpp"
#include "macromd/analysis/field_statistics.hpp"
#include "macromd/app/compare_command.hpp"
#include "macromd/app/outputs.hpp"
#include "macromd/app/run_directory.hpp"
#include "macromd/app/scenario_loading.hpp"
#include "macromd/core/error.hpp"
#include "macromd/io/atomic_file.hpp"
#include "macromd/io/csv_field.hpp"
#include "macromd/io/field_csv_reader.hpp"
#include "macromd/io/field_vti.hpp"
#include "macromd/render/line_plot.hpp"

namespace macromd {
namespace {

namespace fs = std::filesystem;

[[nodiscard]] bool seed_is_set(const std::vector<std::string>& sets) {
  for (const std::string& s : sets)
    if (s.rfind("simulation.seed=", 0) == 0) return true;
  return false;
}

// A window read back from CSV as the averager's FieldWindow, for its VTI writer.
[[nodiscard]] FieldWindow as_window(const FieldData& d) {
  FieldWindow w;
  w.step = d.step;
  w.time = d.time;
  w.samples = d.samples;
  w.min_samples = static_cast<std::int64_t>(d.min_samples);
  w.grid.dimension = d.dimension;
  for (int a = 0; a < d.dimension; ++a) {
    w.grid.lo[a] = d.lo[a];
    w.grid.hi[a] = d.hi[a];
    w.grid.cells[a] = d.cells[a];
    w.grid.cell_size[a] = (d.hi[a] - d.lo[a]) / d.cells[a];
  }
  if (d.dimension == 2) w.grid.hi[2] = w.grid.lo[2] + 1.0;
  w.table.rows = d.cell_count();
  for (std::size_t c = 0; c < d.columns.size(); ++c)
    if (d.columns[c] != "x" && d.columns[c] != "y" && d.columns[c] != "z")
      w.table.columns.push_back({d.columns[c], d.values[c]});
  return w;
}

// The mean and std maps of every window step the replicas all have, into
// <value_dir>/fields/{mean,std}/.
void write_spread(const std::string& value_dir, int replicas, const std::string& name) {
  std::vector<std::vector<FieldWindowFile>> windows;
  std::map<std::int64_t, int> seen;
  for (int k = 0; k < replicas; ++k) {
    windows.push_back(
        list_field_windows((fs::path(value_dir) / fmt::format("rep{}", k)).string(), name));
    for (const FieldWindowFile& w : windows.back()) ++seen[w.step];
  }
  for (const auto& [step, count] : seen) {
    if (count != replicas) continue;
    std::vector<FieldData> grids;
    for (const auto& list : windows)
      for (const FieldWindowFile& w : list)
        if (w.step == step) grids.push_back(read_field_csv(w.path));
    const FieldSpread spread = field_spread(grids);
    for (const auto& [what, grid] : {std::pair{"mean", &spread.mean}, {"std", &spread.std}}) {
      const fs::path folder = fs::path(value_dir) / "fields" / what;
      fs::create_directories(folder);
      write_file_atomically((folder / field_window_file_name(step)).string(),
                            format_field_data_csv(*grid));
      const std::string vti = field_window_file_name(step);
      write_file_atomically((folder / (vti.substr(0, vti.size() - 4) + ".vti")).string(),
                            format_field_vti(as_window(*grid)));
    }
  }
}

[[nodiscard]] std::string csv_text(const std::vector<ConvergenceRow>& rows) {
  std::string out = "from,to,x,field,cells,l1,l2,linf\n";
  for (const ConvergenceRow& r : rows)
    out += fmt::format("{},{},{},{},{},{},{},{}\n", csv_field(r.from), csv_field(r.to), r.x,
                       r.field, r.cells, r.l1, r.l2, r.linf);
  return out;
}

}  // namespace

SetList parse_set_list(const std::string& argument) {
  const auto eq = argument.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == argument.size())
    throw InputError(fmt::format("--set-list '{}': expected key=value1,value2,...", argument));
  SetList list;
  list.key = argument.substr(0, eq);
  std::string current;
  int depth = 0;
  char quote = 0;
  for (const char c : argument.substr(eq + 1)) {
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '[' || c == '{') {
      ++depth;
    } else if (c == ']' || c == '}') {
      --depth;
    } else if (c == ',' && depth == 0) {
      list.values.push_back(current);
      current.clear();
      continue;
    }
    current += c;
  }
  list.values.push_back(current);
  for (const std::string& v : list.values)
    if (v.empty())
      throw InputError(fmt::format("--set-list '{}': an empty value", argument), {},
                       "separate values by single commas");
  return list;
}

std::string sweep_entry_name(std::size_t i, const std::vector<SetList>& lists) {
  // File systems refuse names beyond 255 bytes: with many zipped lists (a size series sets the
  // box, every body and the tool velocity together) only the first list names the directory,
  // and a long value is cut; the index keeps every name unique.
  constexpr std::size_t kLongest = 120;
  std::string name = fmt::format("{}", i);
  for (const SetList& l : lists) name += fmt::format("_{}={}", l.key, l.values[i]);
  if (name.size() > kLongest && !lists.empty())
    name = fmt::format("{}_{}={}", i, lists.front().key, lists.front().values[i]);
  if (name.size() > kLongest) name.resize(kLongest);
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) &&
        std::string("._-=,+").find(c) == std::string::npos)
      c = '_';
  return name;
}

std::vector<ConvergenceRow> write_sweep_results(const std::string& dir,
                                                const std::vector<std::string>& value_dirs,
                                                const std::vector<std::string>& labels,
                                                const std::vector<double>& x, int replicas,
                                                const std::string& name,
                                                const std::string& x_label) {
  if (replicas >= 2)
    for (const std::string& v : value_dirs) write_spread(v, replicas, name);
  // With replicas the values are compared through their mean maps.
  const std::string compared = replicas >= 2 ? "mean" : name;
  std::vector<ConvergenceRow> rows;
  std::map<std::string, PlotSeries> series;
  std::vector<std::string> order;
  for (std::size_t i = 1; i < value_dirs.size(); ++i) {
    const FieldData a = pick_field_window(value_dirs[i - 1], compared, std::nullopt);
    const FieldData b = pick_field_window(value_dirs[i], compared, std::nullopt);
    for (const FieldDifference& d : compare_fields(a, b)) {
      rows.push_back({labels[i - 1], labels[i], x[i], d.field, d.cells, d.l1, d.l2, d.linf});
      if (!series.count(d.field)) order.push_back(d.field);
      PlotSeries& s = series[d.field];
      s.name = d.field;
      s.x.push_back(x[i]);
      s.y.push_back(d.l2);
    }
  }
  write_file_atomically((fs::path(dir) / "convergence.csv").string(), csv_text(rows));
  LinePlot plot;
  plot.title = "difference to the previous value (L2, common scaled grid)";
  plot.x_label = x_label;
  plot.y_label = "L2 difference";
  plot.log_y = true;
  for (const std::string& f : order) plot.series.push_back(series[f]);
  write_line_plot(plot, (fs::path(dir) / "convergence.png").string());
  return rows;
}

int sweep_command(const SweepOptions& options) {
  if (options.set_lists.empty())
    throw InputError("sweep needs at least one --set-list key=value1,value2,...");
  std::vector<SetList> lists;
  for (const std::string& a : options.set_lists) lists.push_back(parse_set_list(a));
  const std::size_t n = lists.front().values.size();
  for (const SetList& l : lists)
    if (l.values.size() != n)
      throw InputError(
          fmt::format("--set-list {} has {} values, --set-list {} has {}: zipped "
                      "lists must have the same length",
                      lists.front().key, n, l.key, l.values.size()));
  if (n < 2)
    throw InputError(fmt::format("--set-list {} has one value: a sweep compares at least two",
                                 lists.front().key));
  if (options.replicas == 1 || options.replicas < 0)
    throw InputError(fmt::format("--replicas {}: need at least 2 for a spread", options.replicas),
                     {}, "leave --replicas out for one run per value");

  // Every scenario is read and checked before any run starts, so a bad value in the middle of
  // the list stops the sweep before it has spent anything.
  const int copies = std::max(options.replicas, 1);
  const bool fixed_seed = seed_is_set(options.sets);
  struct Planned {
    Scenario scenario;
    std::string dir;
  };
  std::vector<Planned> planned;
  std::vector<std::string> value_dirs, labels;
  std::vector<double> x;
  bool numeric = true;  // the first list's values are numbers: they are the plot's x axis
  std::string out = options.out;
  for (std::size_t i = 0; i < n; ++i) {
    CommonOptions one = options;
    for (const SetList& l : lists) one.sets.push_back(fmt::format("{}={}", l.key, l.values[i]));
    const Scenario base = load_with_overrides(one);
    validate_outputs(base);
    if (out.empty()) out = (fs::path("runs") / (base.simulation.name + "-sweep")).string();
    const std::string value_dir = (fs::path(out) / sweep_entry_name(i, lists)).string();
    value_dirs.push_back(value_dir);
    std::string label;
    for (const SetList& l : lists)
      label += fmt::format("{}{}", label.empty() ? "" : " ", l.values[i]);
    labels.push_back(label);
    char* end = nullptr;
    const double v = std::strtod(lists.front().values[i].c_str(), &end);
    const bool is_number = end && *end == '\0' && std::isfinite(v);
    numeric = numeric && is_number;
    x.push_back(is_number ? v : static_cast<double>(i));
    for (int k = 0; k < copies; ++k) {
      CommonOptions rep = one;
      if (options.replicas > 0 && !fixed_seed)
        rep.sets.push_back(fmt::format("simulation.seed={}", base.simulation.seed + k));
      planned.push_back({options.replicas > 0 ? load_with_overrides(rep) : base,
                         options.replicas > 0
                             ? (fs::path(value_dir) / fmt::format("rep{}", k)).string()
                             : value_dir});
    }
  }
  if (planned.front().scenario.output.fields.empty())
    throw InputError(
        fmt::format("{}: the scenario has no field output ([[output.field]])", options.scenario),
        {}, "a sweep compares cell-averaged fields; add an [[output.field]]");
  if (!numeric)
    for (std::size_t i = 0; i < n; ++i) x[i] = static_cast<double>(i);
  std::vector<std::string> inputs = {options.scenario};
  for (const BodySection& body : planned.front().scenario.bodies)
    if (body.import) inputs.push_back(body.import->resolved_file);
  const RunDirectory held =
      RunDirectory::create(out, options.force, RunDirectoryKind::kSweep, inputs);
  write_file_atomically((fs::path(out) / kSweepMarkerName).string(),
                        nlohmann::ordered_json{{"program", "macromd"},
                                               {"kind", "sweep"},
                                               {"command_line", options.command_line},
                                               {"runs", planned.size()}}
                                .dump(2) +
                            "\n");

  const auto start = std::chrono::steady_clock::now();
  for (std::size_t r = 0; r < planned.size(); ++r) {
    RunOptions run;
    run.out = planned[r].dir;
    run.quiet = true;
    run.command_line = options.command_line;
    fmt::print("sweep: run {}/{}: {} (seed {}) -> {}\n", r + 1, planned.size(), labels[r / copies],
               planned[r].scenario.simulation.seed, run.out);
    std::fflush(stdout);
    const auto t0 = std::chrono::steady_clock::now();
    fs::create_directories(fs::path(run.out).parent_path());
    const int status = run_loaded_scenario(planned[r].scenario, run);
    if (status != 0) {
      fmt::print(stderr, "sweep: run {} failed; stopping\n", run.out);
      return status;
    }
    fmt::print("sweep: run {}/{} done in {:.2f} s\n", r + 1, planned.size(),
               std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }

  const std::string x_label =
      numeric ? lists.front().key : fmt::format("{} (value number)", lists.front().key);
  const std::vector<ConvergenceRow> rows =
      write_sweep_results(out, value_dirs, labels, x, options.replicas, options.name, x_label);
  fmt::print("{:<18} {:<18} {:<22} {:>8} {:>12} {:>12} {:>12}\n", "from", "to", "field", "cells",
             "L1", "L2", "Linf");
  for (const ConvergenceRow& c : rows)
    fmt::print("{:<18} {:<18} {:<22} {:>8} {:>12.5g} {:>12.5g} {:>12.5g}\n", c.from, c.to, c.field,
               c.cells, c.l1, c.l2, c.linf);
  fmt::print("sweep: {} runs in {:.1f} s; {}/convergence.csv, convergence.png{}\n", planned.size(),
             std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), out,
             options.replicas >= 2 ? ", and mean/std maps in each value's fields/" : "");
  return 0;
}

}  // namespace macromd
