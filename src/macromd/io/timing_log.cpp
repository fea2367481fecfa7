#include "macromd/io/timing_log.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "macromd/parallel/load_balance.hpp"

namespace macromd {

template <int D>
TimingLog<D>::TimingLog(std::int64_t interval, std::string path, const Simulation<D>& sim)
    : Observer<D>(interval), file_(std::move(path)), sim_(sim) {
  file_.append("step,balances,work_max,work_mean,imbalance,particles_max,particles_mean\n");
}

template <int D>
void TimingLog<D>::observe(const System<D>& system, const StepInfo<D>& /*info*/) {
  const std::vector<double>& work = sim_.rank_work_seconds();
  const std::vector<std::int64_t>& particles = sim_.rank_particles();
  if (work.empty()) return;
  previous_.resize(work.size(), 0.0);
  std::vector<double> since(work.size());
  double max = 0.0, mean = 0.0;
  for (std::size_t r = 0; r < work.size(); ++r) {
    since[r] = work[r] - previous_[r];
    max = std::max(max, since[r]);
    mean += since[r] / static_cast<double>(work.size());
  }
  previous_ = work;
  std::int64_t p_max = 0;
  double p_mean = 0.0;
  for (const std::int64_t n : particles) {
    p_max = std::max(p_max, n);
    p_mean += static_cast<double>(n) / static_cast<double>(particles.size());
  }
  file_.append(fmt::format("{},{},{:.6g},{:.6g},{:.6g},{},{:.6g}\n", system.step, sim_.balances(),
                           max, mean, imbalance_of(since), p_max, p_mean));
}

template <int D>
void TimingLog<D>::finish(const System<D>& /*system*/) {
  file_.complete();
}

template <int D>
double TimingLog<D>::overall_imbalance() const {
  return imbalance_of(sim_.rank_work_seconds());
}

template class TimingLog<2>;
template class TimingLog<3>;

}  // namespace macromd
