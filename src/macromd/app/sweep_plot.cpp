#include "macromd/app/sweep_plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "macromd/core/error.hpp"
#include "macromd/render/line_plot.hpp"

namespace macromd {

PlotEntry parse_plot_entry(const std::string& entry) {
  PlotEntry e;
  e.name = entry;
  e.column = entry;
  for (const auto& [prefix, reduce] :
       {std::pair{"min:", PlotEntry::Reduce::kMin}, std::pair{"max:", PlotEntry::Reduce::kMax}})
    if (entry.rfind(prefix, 0) == 0) {
      e.column = entry.substr(4);
      e.reduce = reduce;
    }
  return e;
}

double reduce_thermo(const std::string& run, const PlotEntry& entry) {
  const std::string path = (std::filesystem::path(run) / "thermo.csv").string();
  std::ifstream in(path);
  if (!in) throw RunError(fmt::format("cannot read {}", path));
  std::string line;
  std::getline(in, line);
  std::size_t at = 0;
  bool found = false;
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ','); ++at)
    if (name == entry.column) {
      found = true;
      break;
    }
  if (!found) throw RunError(fmt::format("{} has no column {}", path, entry.column));
  double result = std::nan("");
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    for (std::size_t c = 0; c <= at && std::getline(row, cell, ','); ++c) {
    }
    const double v = std::stod(cell);
    if (entry.reduce == PlotEntry::Reduce::kLast || std::isnan(result))
      result = v;
    else if (entry.reduce == PlotEntry::Reduce::kMin)
      result = std::min(result, v);
    else
      result = std::max(result, v);
  }
  if (std::isnan(result)) throw RunError(fmt::format("{} has no row", path));
  return result;
}

void write_sweep_plot(const std::string& dir, const std::vector<PlotEntry>& entries,
                      const std::vector<std::vector<double>>& values, const std::vector<double>& x,
                      const std::string& x_label, const std::string& y_label) {
  LinePlot plot;
  plot.title = "the sweep's runs against their axis";
  plot.x_label = x_label;
  plot.y_label = y_label.empty() ? (entries.size() == 1 ? entries.front().name : "value") : y_label;
  for (std::size_t e = 0; e < entries.size(); ++e)
    plot.series.push_back({entries[e].name, x, values[e]});
  write_line_plot(plot, (std::filesystem::path(dir) / "plot.png").string());
}

}  // namespace macromd
