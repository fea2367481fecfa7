// `macromd sweep`: runs a scenario over a list of values in process (the code path of `macromd
// run`), then compares the fields of successive values.
#include "macromd/app/sweep_command.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "macromd/analysis/field_compare.hpp"
#include "macromd/analysis/field_statistics.hpp"
#include "macromd/app/compare_command.hpp"
#include "macromd/app/outputs.hpp"
#include "macromd/app/run_directory.hpp"
#include "macromd/app/scenario_loading.hpp"
#include "macromd/app/sweep_curves.hpp"
#include "macromd/app/sweep_plot.hpp"
#include "macromd/core/error.hpp"
#include "macromd/io/atomic_file.hpp"
#include "macromd/io/csv_field.hpp"
#include "macromd/io/field_csv_reader.hpp"
#include "macromd/io/field_vti.hpp"
#include "macromd/render/line_plot.hpp"
#include "macromd/render/panel.hpp"
#include "macromd/scenario/suggest.hpp"
#include "macromd/scenario/toml_text.hpp"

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

// One run of the sweep: its scenario with the overrides applied, and its run directory.
struct Planned {
  Scenario scenario;
  std::string dir;
};

// The folder of each run that holds the panel's frames.
constexpr const char* kPanelDirectory = "panel";

[[nodiscard]] SweepSection find_series(const Scenario& scenario, const std::string& name) {
  std::vector<std::string> names;
  for (const SweepSection& s : scenario.sweeps) {
    if (s.name == name) return s;
    names.push_back(s.name);
  }
  if (names.empty())
    throw InputError(fmt::format("--series {}: {} declares no [[sweep]]", name, scenario.file), {},
                     "declare one: [[sweep]] name = \"...\" with a [sweep.set] table of lists");
  throw InputError(fmt::format("--series {}: {} has no sweep of that name", name, scenario.file),
                   {}, suggestion_hint(name, names, "its sweeps"));
}

// Adds to every 2D run an image output of its last frame, drawn like the scenario's first
// [[output.image]] (or coloured by species) in a window of the largest box's size, centred in
// x on the run's box and standing on its floor: every panel has the same pixels per sigma.
// Returns false (no panel) for 3D scenarios.
[[nodiscard]] bool add_panel_images(std::vector<Planned>& planned, int copies,
                                    const std::vector<std::string>& labels) {
  if (planned.front().scenario.simulation.dimension != 2) return false;
  const auto extent = [](const Scenario& s, int a) {
    const double lo = s.box.lo.empty() ? 0.0 : s.box.lo[a];
    return std::pair{lo, s.box.hi[a]};
  };
  double width = 0.0, height = 0.0;
  for (const Planned& p : planned) {
    const auto [x0, x1] = extent(p.scenario, 0);
    const auto [y0, y1] = extent(p.scenario, 1);
    width = std::max(width, x1 - x0);
    height = std::max(height, y1 - y0);
  }
  for (std::size_t r = 0; r < planned.size(); ++r) {
    Scenario& s = planned[r].scenario;
    OutputSpec spec;
    if (!s.output.images.empty()) {
      spec = s.output.images.front();
    } else {
      spec.format = "png";
      spec.columns = {"species"};
      spec.options["colormap"] = toml_string("viridis");
      spec.options["size"] = "[960, 640]";
      spec.origin = s.output.origin;
    }
    const auto [x0, x1] = extent(s, 0);
    const auto [y0, y1] = extent(s, 1);
    const double cx = 0.5 * (x0 + x1);
    spec.every = std::max<std::int64_t>(s.total_steps(), 1);
    spec.options["directory"] = toml_string(kPanelDirectory);
    spec.options["movie"] = "false";
    spec.options["title"] = toml_string(labels[r / static_cast<std::size_t>(copies)]);
    spec.options["view"] = toml_floats({cx - 0.5 * width, y0, cx + 0.5 * width, y0 + height});
    s.output.images.push_back(std::move(spec));
  }
  return true;
}

// The field output the convergence table compares: `name` when the scenario has one of that
// name, else its only field output (fig5's is called "velocity"), else `name` (the table's
// reader then says which there are).
[[nodiscard]] std::string compared_field_output(const Scenario& scenario, const std::string& name) {
  std::vector<std::string> names;
  for (const OutputSpec& spec : scenario.output.fields) {
    const auto it = spec.options.find("name");
    std::string n = it == spec.options.end() ? "fields" : it->second;
    // The option is the value as toml++ prints it: quoted, with ' or ".
    if (n.size() >= 2 && (n.front() == '"' || n.front() == '\'') && n.back() == n.front())
      n = n.substr(1, n.size() - 2);
    if (n == name) return name;
    names.push_back(n);
  }
  return names.size() == 1 ? names.front() : name;
}

// The last PNG (by name: frame_<step>.png) in `dir`.
[[nodiscard]] std::string last_png(const fs::path& dir) {
  std::string last;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().extension() == ".png" && entry.path().string() > last)
      last = entry.path().string();
  if (last.empty()) throw RunError(fmt::format("no frame in {}", dir.string()));
  return last;
}

[[nodiscard]] std::vector<std::string> csv_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  bool quoted = false;
  for (const char c : line) {
    if (c == '"') {
      quoted = !quoted;
      cell += c;
    } else if (c == ',' && !quoted) {
      cells.push_back(cell);
      cell.clear();
    } else if (c != '\r') {
      cell += c;
    }
  }
  cells.push_back(cell);
  return cells;
}

// The header and the last row of a CSV file whose metadata lines start with '#'; empty when
// the file does not exist or has no row.
[[nodiscard]] std::pair<std::vector<std::string>, std::vector<std::string>> last_row(
    const fs::path& path) {
  std::ifstream in(path);
  std::string line, header, last;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header.empty()) {
      header = line;
    } else {
      last = line;
    }
  }
  if (header.empty() || last.empty()) return {};
  return {csv_cells(header), csv_cells(last)};
}

[[nodiscard]] std::string quoted_csv(const std::string& s) {
  if (s.find_first_of(",\"") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

void write_sweep_summary(const std::string& dir, const std::vector<std::string>& runs,
                         const std::vector<std::string>& keys,
                         const std::vector<std::vector<std::string>>& values,
                         const std::vector<double>& x, int copies,
                         const std::vector<SummaryColumn>& extra) {
  // Columns in the order first seen over the runs, so that a probe or thermo column that only
  // some runs have still gets its place (empty where a run lacks it).
  std::vector<std::string> columns;
  std::vector<std::map<std::string, std::string>> rows(runs.size());
  const auto add = [&](std::size_t r, const std::string& name, const std::string& value) {
    if (std::find(columns.begin(), columns.end(), name) == columns.end()) columns.push_back(name);
    rows[r][name] = value;
  };
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const auto [header, row] = last_row(fs::path(runs[r]) / "thermo.csv");
    for (std::size_t c = 0; c < header.size() && c < row.size(); ++c) add(r, header[c], row[c]);
    const fs::path probes = fs::path(runs[r]) / "probes";
    if (!fs::is_directory(probes)) continue;
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(probes))
      if (entry.path().extension() == ".csv") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    for (const fs::path& f : files) {
      const auto [ph, pr] = last_row(f);
      for (std::size_t c = 0; c < ph.size() && c < pr.size(); ++c)
        add(r, fmt::format("probe.{}.{}", f.stem().string(), ph[c]), pr[c]);
    }
  }
  for (const SummaryColumn& e : extra)
    for (std::size_t r = 0; r < runs.size() && r < e.values.size(); ++r)
      add(r, e.name, fmt::format("{}", e.values[r]));
  std::string out = "run,replica";
  for (const std::string& k : keys) out += "," + quoted_csv(k);
  out += ",x";
  for (const std::string& c : columns) out += "," + quoted_csv(c);
  out += "\n";
  for (std::size_t r = 0; r < runs.size(); ++r) {
    out += quoted_csv(fs::relative(runs[r], dir).generic_string());
    out += fmt::format(",{}", copies > 1 ? static_cast<int>(r % copies) : 0);
    for (const std::string& v : values[r]) out += "," + quoted_csv(v);
    out += fmt::format(",{}", x[r]);
    for (const std::string& c : columns) {
      const auto it = rows[r].find(c);
      out += "," + (it == rows[r].end() ? std::string() : quoted_csv(it->second));
    }
    out += "\n";
  }
  write_file_atomically((fs::path(dir) / "summary.csv").string(), out);
}

namespace {}  // namespace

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
  if (options.set_lists.empty() && options.series.empty())
    throw InputError("sweep needs --series NAME or at least one --set-list key=value1,value2,...");
  if (!options.set_lists.empty() && !options.series.empty())
    throw InputError("sweep: give --series or --set-list, not both");
  std::vector<SetList> lists;
  for (const std::string& a : options.set_lists) lists.push_back(parse_set_list(a));
  std::vector<double> declared_x, curve_divisor, curve_time_divisor;
  std::string declared_x_label;
  std::vector<std::string> curves, plot;
  std::string plot_label;
  if (!options.series.empty()) {
    const SweepSection series = find_series(load_with_overrides(options), options.series);
    for (const SweepList& l : series.sets) lists.push_back({l.key, l.values});
    declared_x = series.x;
    declared_x_label = series.x_label;
    curves = series.curves;
    curve_divisor = series.curve_divisor;
    curve_time_divisor = series.curve_time_divisor;
    plot = series.plot;
    plot_label = series.plot_label;
  }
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
  // The field convergence table needs a field output; the summary and the panel do not.
  const bool has_fields = !planned.front().scenario.output.fields.empty();
  if (!numeric)
    for (std::size_t i = 0; i < n; ++i) x[i] = static_cast<double>(i);
  if (!declared_x.empty()) {
    x = declared_x;
    numeric = true;
  }
  // Panel titles: the declared axis and value when the series has them (the values themselves
  // can be long: a size series sets the box and every body).
  std::vector<std::string> titles = labels;
  if (!declared_x.empty())
    for (std::size_t i = 0; i < n; ++i)
      titles[i] = fmt::format(
          "{} = {}", declared_x_label.empty() ? lists.front().key : declared_x_label, x[i]);
  const bool panel = add_panel_images(planned, copies, titles);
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

  std::string x_label =
      numeric ? lists.front().key : fmt::format("{} (value number)", lists.front().key);
  if (!declared_x_label.empty()) x_label = declared_x_label;

  std::vector<std::string> runs, keys;
  std::vector<std::vector<std::string>> values;
  std::vector<double> run_x;
  std::vector<SummaryColumn> plotted;
  for (const SetList& l : lists) keys.push_back(l.key);
  for (std::size_t r = 0; r < planned.size(); ++r) {
    runs.push_back(planned[r].dir);
    std::vector<std::string> v;
    for (const SetList& l : lists) v.push_back(l.values[r / copies]);
    values.push_back(std::move(v));
    run_x.push_back(x[r / copies]);
  }
  // The declared plot: one value per run and entry, a summary column each.
  std::vector<PlotEntry> entries;
  std::vector<SummaryColumn> extra;
  for (const std::string& p : plot) {
    entries.push_back(parse_plot_entry(p));
    SummaryColumn c{p, {}};
    for (const std::string& run : runs) c.values.push_back(reduce_thermo(run, entries.back()));
    if (entries.back().reduce != PlotEntry::Reduce::kLast) extra.push_back(c);
    std::vector<double> first_replicas;
    for (std::size_t r = 0; r < runs.size(); r += copies) first_replicas.push_back(c.values[r]);
    c.values = std::move(first_replicas);
    plotted.push_back(std::move(c));
  }
  write_sweep_summary(out, runs, keys, values, run_x, copies, extra);
  if (!entries.empty()) {
    std::vector<std::vector<double>> ys;
    for (const SummaryColumn& c : plotted) {
      ys.push_back(c.values);
      fmt::print("plot {:<32}", c.name);
      for (const double v : c.values) fmt::print(" {:>10.4g}", v);
      fmt::print("\n");
    }
    write_sweep_plot(out, entries, ys, x, x_label, plot_label);
  }
  if (panel) {
    std::vector<std::string> frames;
    for (std::size_t r = 0; r < planned.size(); r += copies)
      frames.push_back(last_png(fs::path(planned[r].dir) / kPanelDirectory));
    write_file_atomically((fs::path(out) / "panel.png").string(), compose_panels_png(frames));
  }
  if (!curves.empty()) {
    std::vector<std::vector<std::string>> replicas;  // per value, its runs
    for (std::size_t r = 0; r < planned.size(); ++r) {
      if (r % static_cast<std::size_t>(copies) == 0) replicas.emplace_back();
      replicas.back().push_back(planned[r].dir);
    }
    for (const CurveDifference& d : write_curve_convergence(
             out, replicas, labels, x, curves, curve_divisor, x_label, titles, curve_time_divisor))
      fmt::print("curve {:<24} {:<22} -> {:<22} L2 {:>10.4g}  relative {:>8.4g}\n", d.column,
                 d.from, d.to, d.l2, d.relative_l2);
  }
  if (!has_fields) {
    fmt::print(
        "sweep: {} runs in {:.1f} s; {}/summary.csv{} (no [[output.field]]: no "
        "convergence table)\n",
        planned.size(),
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), out,
        panel ? ", panel.png" : "");
    return 0;
  }
  const std::vector<ConvergenceRow> rows =
      write_sweep_results(out, value_dirs, labels, x, options.replicas,
                          compared_field_output(planned.front().scenario, options.name), x_label);
  fmt::print("{:<18} {:<18} {:<22} {:>8} {:>12} {:>12} {:>12}\n", "from", "to", "field", "cells",
             "L1", "L2", "Linf");
  for (const ConvergenceRow& c : rows)
    fmt::print("{:<18} {:<18} {:<22} {:>8} {:>12.5g} {:>12.5g} {:>12.5g}\n", c.from, c.to, c.field,
               c.cells, c.l1, c.l2, c.linf);
  fmt::print("sweep: {} runs in {:.1f} s; {}/summary.csv, convergence.csv, convergence.png{}{}\n",
             planned.size(),
             std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), out,
             panel ? ", panel.png" : "",
             options.replicas >= 2 ? ", and mean/std maps in each value's fields/" : "");
  return 0;
}

}  // namespace macromd
