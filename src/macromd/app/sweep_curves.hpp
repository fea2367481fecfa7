#pragma once
// The paper's open question of section 2.2 on a thermo curve: does, e.g., the force on the tool
// over time converge as the number of particles grows? For each listed thermo column, the
// curves of successive runs of a sweep (each divided by its run's divisor) are compared on the
// earlier run's thermo times (the later one linearly interpolated in time, over the times both
// cover; a run with replicas is the mean of its replicas' curves):
//   l2 = sqrt(mean_t (a(t) - b(t))^2),   relative_l2 = l2 / sqrt(mean_t b(t)^2).
// Writes DIR/curves.csv (`from,to,x,column,samples,l2,relative_l2`) and DIR/curves.png (every
// run's scaled curve against time, one plot line per run and column) and DIR/curves_l2.png
// (relative_l2 of each column against the later run's x, on a log axis).
#include <string>
#include <vector>

namespace macromd {

struct CurveDifference {
  std::string from, to, column;
  double x = 0.0;
  std::size_t samples = 0;
  double l2 = 0.0, relative_l2 = 0.0;
};

// `runs`: run directories in order, each value's replicas (one or more, the curve is their
// mean on the first one's thermo times), `labels` their names (in curves.csv), `x` their place,
// `divisor` one per run (empty: 1), `legend` their names in curves.png (empty: the labels; a
// size series' labels are its long lists of values). RunError naming the file when a
// thermo.csv lacks a column. `time_divisor`, one per run (empty: 1), divides each run's time
// axis before the comparison, e.g. by the side scale when the process is slower in a larger
// system: the curves are then compared on time / divisor.
std::vector<CurveDifference> write_curve_convergence(
    const std::string& dir, const std::vector<std::vector<std::string>>& runs,
    const std::vector<std::string>& labels, const std::vector<double>& x,
    const std::vector<std::string>& columns, const std::vector<double>& divisor,
    const std::string& x_label = "x", const std::vector<std::string>& legend = {},
    const std::vector<double>& time_divisor = {});

}  // namespace macromd
