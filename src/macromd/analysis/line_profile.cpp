#include "macromd/analysis/line_profile.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace macromd {

template <int D>
LineProfile<D>::LineProfile(WindowClock clock, std::int64_t min_samples, std::vector<double> start,
                            std::vector<double> end, std::int64_t bins, double width,
                            FieldSelection fields, Sink sink)
    : Observer<D>(clock.every),
      clock_(clock),
      min_samples_(min_samples),
      bins_(bins),
      fields_(fields),
      sink_(std::move(sink)) {
  for (int d = 0; d < D; ++d) {
    start_[d] = start[d];
    direction_[d] = end[d] - start[d];
  }
  length_ = std::sqrt(dot(direction_, direction_));
  for (int d = 0; d < D; ++d) direction_[d] /= length_;
  half_width_ = 0.5 * width;
  const double cross = D == 2 ? width : std::numbers::pi * half_width_ * half_width_;
  bin_volume_ = length_ / static_cast<double>(bins_) * cross;
}

template <int D>
void LineProfile<D>::write_state(StateWriter& out) const {
  out.tag("profile");
  out.put(window_);
  out.put<char>(sums_.has_value());
  if (sums_) sums_->write_state(out);
}

template <int D>
void LineProfile<D>::read_state(StateReader& in, const System<D>& system) {
  in.expect("profile");
  window_ = in.get<std::int64_t>();
  if (in.get<char>() != 0) {
    sums_.emplace(static_cast<std::size_t>(bins_), system.pairs.size());
    sums_->read_state(in);
  }
}

template <int D>
void LineProfile<D>::observe(const System<D>& system, const StepInfo<D>& info) {
  const std::int64_t step = system.step;
  if (!clock_.samples_at(step)) return;
  if (!sums_) sums_.emplace(static_cast<std::size_t>(bins_), system.pairs.size());
  if (const std::int64_t w = clock_.window_of(step); w != window_) {
    sums_->reset();
    window_ = w;
  }
  sums_->begin_snapshot();
  const auto& p = system.particles;
  const double bin_length = length_ / static_cast<double>(bins_);
  for (std::size_t i = 0; i < p.n_local(); ++i) {
    Vec<D> r;
    for (int d = 0; d < D; ++d) r[d] = p.x[d][i] - start_[d];
    const double s = dot(r, direction_);
    if (s < 0.0 || s > length_) continue;
    double off2 = 0.0;
    for (int d = 0; d < D; ++d) off2 += (r[d] - s * direction_[d]) * (r[d] - s * direction_[d]);
    if (off2 > half_width_ * half_width_) continue;
    const auto k = std::min<std::int64_t>(static_cast<std::int64_t>(s / bin_length), bins_ - 1);
    sums_->add(static_cast<std::size_t>(k), system, *info.velocity, i);
  }
  if (!clock_.completes(step, sums_->snapshots())) return;

  ProfileWindow w;
  w.step = step;
  w.time = system.time;
  w.samples = sums_->snapshots();
  w.min_samples = min_samples_;
  w.dimension = D;
  for (std::int64_t k = 0; k < bins_; ++k) {
    const double s = (static_cast<double>(k) + 0.5) * bin_length;
    w.distance.push_back(s);
    std::vector<double> c(D);
    for (int d = 0; d < D; ++d) c[d] = start_[d] + s * direction_[d];
    w.position.push_back(std::move(c));
  }
  std::vector<std::string> species;
  for (const auto& sp : system.pairs.species()) species.push_back(sp.name);
  const std::vector<double> volume(static_cast<std::size_t>(bins_), bin_volume_);
  w.table = sums_->table(volume, fields_, min_samples_, species);
  if (sink_) sink_(w);
  last_ = std::move(w);
  sums_->reset();
}

template class LineProfile<2>;
template class LineProfile<3>;

}  // namespace macromd
