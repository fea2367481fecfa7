#pragma once
// A request to stop a run at the next step boundary, made by a signal handler (SIGINT, SIGTERM:
// app/stop_signals.hpp) and read by the step loop (engine/simulation.cpp). Only a volatile
// sig_atomic_t may be written from a handler (C++20 [support.signal]); the loop reads it once a
// step, which costs nothing next to the step.
#include <csignal>

namespace macromd {

namespace detail {
inline volatile std::sig_atomic_t stop_signal = 0;
}

// Async-signal-safe: the only thing a handler does.
inline void request_stop(int signal_number) noexcept { detail::stop_signal = signal_number; }
// The signal that asked to stop, or 0.
[[nodiscard]] inline int stop_requested() noexcept { return detail::stop_signal; }
inline void clear_stop_request() noexcept { detail::stop_signal = 0; }

}  // namespace macromd
