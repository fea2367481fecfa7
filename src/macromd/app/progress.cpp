#include "macromd/app/progress.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace macromd {

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const auto s = static_cast<long long>(std::llround(seconds));
  if (s >= 3600) return fmt::format("{}h {:02}m", s / 3600, (s % 3600) / 60);
  if (s >= 60) return fmt::format("{}m {:02}s", s / 60, s % 60);
  return fmt::format("{}s", s);
}

template <int D>
Progress<D>::Progress(std::FILE* out, bool terminal, std::int64_t first_step,
                      std::int64_t total_steps)
    : Observer<D>(1),
      out_(out),
      terminal_(terminal),
      first_step_(first_step),
      total_steps_(std::max<std::int64_t>(total_steps, 1)),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

template <int D>
void Progress<D>::observe(const System<D>& system, const StepInfo<D>&) {
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_draw_).count();
  if (since < (terminal_ ? 0.25 : 5.0)) return;
  last_draw_ = now;
  draw(system, false);
}

template <int D>
void Progress<D>::draw(const System<D>& system, bool final_line) {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const std::int64_t done = system.step - first_step_;
  const double fraction = static_cast<double>(done) / static_cast<double>(total_steps_);
  const double rate =
      elapsed > 0 ? static_cast<double>(done) * system.particles.n_local() / elapsed : 0.0;
  const double left = done > 0 ? elapsed * (total_steps_ - done) / done : NAN;
  const std::string line =
      fmt::format("step {} / {} ({:.1f}%)  t = {:.4g}  {:.3g} atom-steps/s  elapsed {}  {} {}",
                  done, total_steps_, 100.0 * fraction, system.time, rate, format_duration(elapsed),
                  final_line ? "done" : "ETA", final_line ? "" : format_duration(left));
  if (terminal_) {
    fmt::print(out_, "\r\033[K{}", line);
    if (final_line) fmt::print(out_, "\n");
  } else {
    fmt::print(out_, "{}\n", line);
  }
  std::fflush(out_);
  drawn_ = !final_line;
}

template <int D>
void Progress<D>::clear_line() {
  if (terminal_ && drawn_) {
    fmt::print(out_, "\r\033[K");
    std::fflush(out_);
    drawn_ = false;
  }
}

template <int D>
void Progress<D>::finish(const System<D>& system) {
  draw(system, true);
}

template class Progress<2>;
template class Progress<3>;

}  // namespace macromd
