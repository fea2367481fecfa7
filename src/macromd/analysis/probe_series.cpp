#include "macromd/analysis/probe_series.hpp"

#include <numbers>

namespace macromd {

template <int D>
ProbeSeries<D>::ProbeSeries(WindowClock clock, std::int64_t min_samples,
                            std::vector<std::vector<double>> points, double radius,
                            FieldSelection fields, Sink sink, std::function<void()> done)
    : Observer<D>(clock.every),
      clock_(clock),
      min_samples_(min_samples),
      radius_(radius),
      volume_(D == 2 ? std::numbers::pi * radius * radius
                     : 4.0 / 3.0 * std::numbers::pi * radius * radius * radius),
      fields_(fields),
      sink_(std::move(sink)),
      done_(std::move(done)) {
  for (const auto& p : points) {
    Vec<D> r;
    for (int d = 0; d < D; ++d) r[d] = p[d];
    points_.push_back(r);
  }
}

template <int D>
void ProbeSeries<D>::write_state(StateWriter& out) const {
  out.tag("probe");
  out.put(window_);
  out.put<char>(sums_.has_value());
  if (sums_) sums_->write_state(out);
}

template <int D>
void ProbeSeries<D>::read_state(StateReader& in, const System<D>& system) {
  in.expect("probe");
  window_ = in.get<std::int64_t>();
  if (in.get<char>() != 0) {
    sums_.emplace(points_.size(), system.pairs.size());
    sums_->read_state(in);
  }
}

template <int D>
void ProbeSeries<D>::observe(const System<D>& system, const StepInfo<D>& info) {
  const std::int64_t step = system.step;
  if (!clock_.samples_at(step)) return;
  if (!sums_) sums_.emplace(points_.size(), system.pairs.size());
  if (const std::int64_t w = clock_.window_of(step); w != window_) {
    sums_->reset();
    window_ = w;
  }
  sums_->begin_snapshot();
  const auto& p = system.particles;
  const double r2max = radius_ * radius_;
  for (std::size_t i = 0; i < p.n_local(); ++i)
    for (std::size_t k = 0; k < points_.size(); ++k) {
      double r2 = 0.0;
      for (int d = 0; d < D; ++d) r2 += (p.x[d][i] - points_[k][d]) * (p.x[d][i] - points_[k][d]);
      if (r2 <= r2max) sums_->add(k, system, *info.velocity, i);
    }
  if (!clock_.completes(step, sums_->snapshots())) return;

  ProbeWindow w;
  w.step = step;
  w.time = system.time;
  w.samples = sums_->snapshots();
  std::vector<std::string> species;
  for (const auto& sp : system.pairs.species()) species.push_back(sp.name);
  const std::vector<double> volume(points_.size(), volume_);
  w.table = sums_->table(volume, fields_, min_samples_, species);
  if (sink_) sink_(w);
  last_ = std::move(w);
  sums_->reset();
}

template class ProbeSeries<2>;
template class ProbeSeries<3>;

}  // namespace macromd
