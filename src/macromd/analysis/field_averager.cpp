#include "macromd/analysis/field_averager.hpp"

namespace macromd {

template <int D>
FieldAverager<D>::FieldAverager(FieldAveragerSettings settings,
                                std::vector<std::unique_ptr<FieldSink>> sinks)
    : Observer<D>(settings.every), settings_(std::move(settings)), sinks_(std::move(sinks)) {}

template <int D>
void FieldAverager<D>::make_grid(const System<D>& system) {
  std::vector<double> lo(D), hi(D);
  for (int d = 0; d < D; ++d) {
    lo[d] = system.box.lo[d];
    hi[d] = system.box.hi[d];
  }
  grid_ = FieldGrid::over_box(D, lo, hi, settings_.cell_size);
  sums_.emplace(grid_->size(), system.pairs.size());
  species_.clear();
  for (const auto& s : system.pairs.species()) species_.push_back(s.name);
}

template <int D>
void FieldAverager<D>::write_state(StateWriter& out) const {
  out.tag("field averager");
  out.put(window_);
  out.put(written_);
  out.put<char>(sums_.has_value());
  if (sums_) sums_->write_state(out);
  for (const auto& sink : sinks_) sink->write_state(out);
}

template <int D>
void FieldAverager<D>::read_state(StateReader& in, const System<D>& system) {
  in.expect("field averager");
  window_ = in.get<std::int64_t>();
  written_ = in.get<std::int64_t>();
  if (in.get<char>() != 0) {
    make_grid(system);
    sums_->read_state(in);
  }
  for (const auto& sink : sinks_) sink->read_state(in);
}

template <int D>
void FieldAverager<D>::observe(const System<D>& system, const StepInfo<D>& info) {
  const std::int64_t step = system.step;
  const WindowClock clock{settings_.every, settings_.samples};
  if (!clock.samples_at(step)) return;  // the run's final step, off the sampling grid
  if (!grid_) make_grid(system);
  const std::int64_t window = clock.window_of(step);
  if (window != window_) {
    sums_->reset();
    window_ = window;
  }

  sums_->begin_snapshot();
  const auto& p = system.particles;
  const auto& v = *info.velocity;
  const FieldGrid& g = *grid_;
  for (std::size_t i = 0; i < p.n_local(); ++i) {
    std::int64_t c[3] = {0, 0, 0};
    for (int d = 0; d < D; ++d) c[d] = g.index(d, p.x[d][i]);
    sums_->add(g.flat(c[0], c[1], c[2]), system, v, i);
  }

  if (!clock.completes(step, sums_->snapshots())) return;
  FieldWindow w;
  w.step = step;
  w.time = system.time;
  w.samples = sums_->snapshots();
  w.min_samples = settings_.min_samples;
  w.grid = g;
  const std::vector<double> volume(g.size(), g.cell_volume());
  w.table = sums_->table(volume, settings_.fields, settings_.min_samples, species_);
  w.overlays = collect_overlays(system, settings_.outline);
  for (const auto& sink : sinks_) sink->write(w);
  last_ = std::move(w);
  ++written_;
  sums_->reset();
}

template <int D>
void FieldAverager<D>::finish(const System<D>&) {
  for (const auto& sink : sinks_) sink->finish();
}

template class FieldAverager<2>;
template class FieldAverager<3>;

}  // namespace macromd
