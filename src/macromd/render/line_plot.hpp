#pragma once
// A line plot as a PNG (cairo): one or more named series of (x, y) points, axes with ticks and
// labels, a legend. Used for the convergence plot of `macromd sweep`. The y axis is logarithmic
// when asked and no y is negative (differences spanning decades; zeros are not drawn there);
// otherwise linear.
#include <string>
#include <vector>

namespace macromd {

struct PlotSeries {
  std::string name;
  std::vector<double> x, y;  // non-finite points are left out
};

struct LinePlot {
  std::string title;
  std::string x_label, y_label;
  bool log_y = false;
  int width = 800, height = 560;
  std::vector<PlotSeries> series;
};

// The PNG bytes of the plot.
[[nodiscard]] std::string render_line_plot(const LinePlot& plot);

// Writes render_line_plot(plot) to `path` atomically; RunError naming the file on failure.
void write_line_plot(const LinePlot& plot, const std::string& path);

}  // namespace macromd
