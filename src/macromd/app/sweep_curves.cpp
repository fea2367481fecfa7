#include "macromd/app/sweep_curves.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "macromd/core/error.hpp"
#include "macromd/io/atomic_file.hpp"
#include "macromd/render/line_plot.hpp"

namespace macromd {
namespace {

namespace fs = std::filesystem;

struct Curve {
  std::vector<double> t, y;
};

// `time` and `column` of a run's thermo.csv, y divided by `divisor`, t by `time_divisor`.
Curve read_curve(const std::string& run, const std::string& column, double divisor,
                 double time_divisor) {
  const std::string path = (fs::path(run) / "thermo.csv").string();
  std::ifstream in(path);
  if (!in) throw RunError(fmt::format("cannot read {}", path));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ',');) names.push_back(name);
  std::size_t t_at = names.size(), y_at = names.size();
  for (std::size_t c = 0; c < names.size(); ++c) {
    if (names[c] == "time") t_at = c;
    if (names[c] == column) y_at = c;
  }
  if (t_at == names.size() || y_at == names.size())
    throw RunError(fmt::format("{} has no column {}", path, column));
  Curve curve;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    if (cells.size() <= std::max(t_at, y_at)) continue;
    curve.t.push_back(std::stod(cells[t_at]) / time_divisor);
    curve.y.push_back(std::stod(cells[y_at]) / divisor);
  }
  return curve;
}

// b at time t, linear between its samples; nullopt outside them.
std::optional<double> value_at(const Curve& b, double t) {
  for (std::size_t i = 1; i < b.t.size(); ++i)
    if (b.t[i - 1] <= t && t <= b.t[i]) {
      const double span = b.t[i] - b.t[i - 1];
      const double w = span > 0 ? (t - b.t[i - 1]) / span : 0.0;
      return b.y[i - 1] + w * (b.y[i] - b.y[i - 1]);
    }
  return std::nullopt;
}

// The mean of the replicas' curves, on the first replica's times (the others interpolated),
// at the times every replica covers.
Curve mean_curve(const std::vector<std::string>& replicas, const std::string& column,
                 double divisor, double time_divisor) {
  Curve first = read_curve(replicas.front(), column, divisor, time_divisor);
  if (replicas.size() == 1) return first;
  std::vector<double> sum = first.y;
  std::vector<std::size_t> count(first.t.size(), 1);
  for (std::size_t k = 1; k < replicas.size(); ++k) {
    const Curve other = read_curve(replicas[k], column, divisor, time_divisor);
    for (std::size_t i = 0; i < first.t.size(); ++i)
      if (const auto v = value_at(other, first.t[i])) {
        sum[i] += *v;
        ++count[i];
      }
  }
  Curve mean;
  for (std::size_t i = 0; i < first.t.size(); ++i)
    if (count[i] == replicas.size()) {
      mean.t.push_back(first.t[i]);
      mean.y.push_back(sum[i] / static_cast<double>(count[i]));
    }
  return mean;
}

}  // namespace

std::vector<CurveDifference> write_curve_convergence(
    const std::string& dir, const std::vector<std::vector<std::string>>& runs,
    const std::vector<std::string>& labels, const std::vector<double>& x,
    const std::vector<std::string>& columns, const std::vector<double>& divisor,
    const std::string& x_label, const std::vector<std::string>& legend,
    const std::vector<double>& time_divisor) {
  std::vector<CurveDifference> rows;
  LinePlot plot;
  plot.title = "thermo curves of the sweep's runs (each divided by its divisor)";
  plot.x_label = time_divisor.empty() ? "time (tau)" : "time / curve_time_divisor (tau)";
  plot.y_label = columns.size() == 1 ? columns.front() : "value";
  std::string csv = "from,to,x,column,samples,l2,relative_l2\n";
  LinePlot differences;
  differences.title = "curve difference to the previous run (relative L2)";
  differences.x_label = x_label;
  differences.y_label = "relative L2 difference";
  differences.log_y = true;
  for (const std::string& column : columns) {
    std::vector<Curve> curves;
    for (std::size_t r = 0; r < runs.size(); ++r) {
      curves.push_back(mean_curve(runs[r], column, divisor.empty() ? 1.0 : divisor[r],
                                  time_divisor.empty() ? 1.0 : time_divisor[r]));
      const std::string& name = legend.size() == runs.size() ? legend[r] : labels[r];
      plot.series.push_back(
          {columns.size() == 1 ? name : name + " " + column, curves.back().t, curves.back().y});
    }
    PlotSeries relative{column, {}, {}};
    for (std::size_t r = 1; r < runs.size(); ++r) {
      double sum = 0.0, norm = 0.0;
      std::size_t n = 0;
      for (std::size_t i = 0; i < curves[r - 1].t.size(); ++i) {
        const auto b = value_at(curves[r], curves[r - 1].t[i]);
        if (!b) continue;
        sum += std::pow(curves[r - 1].y[i] - *b, 2);
        norm += *b * *b;
        ++n;
      }
      CurveDifference d{labels[r - 1], labels[r], column, x[r], n, 0.0, 0.0};
      if (n > 0) {
        d.l2 = std::sqrt(sum / static_cast<double>(n));
        d.relative_l2 = norm > 0 ? d.l2 / std::sqrt(norm / static_cast<double>(n)) : 0.0;
      }
      const auto quoted = [](const std::string& s) {
        return s.find_first_of(",\"") == std::string::npos ? s : "\"" + s + "\"";
      };
      csv += fmt::format("{},{},{},{},{},{},{}\n", quoted(d.from), quoted(d.to), d.x, d.column,
                         d.samples, d.l2, d.relative_l2);
      rows.push_back(d);
      relative.x.push_back(d.x);
      relative.y.push_back(d.relative_l2);
    }
    differences.series.push_back(std::move(relative));
  }
  write_file_atomically((fs::path(dir) / "curves.csv").string(), csv);
  write_line_plot(plot, (fs::path(dir) / "curves.png").string());
  write_line_plot(differences, (fs::path(dir) / "curves_l2.png").string());
  return rows;
}

}  // namespace macromd
