#pragma once
// How `macromd run` is stopped from outside. SIGINT (Ctrl-C) and SIGTERM (kill, a batch
// system's time limit) only set the stop request (core/stop_request.hpp); the step loop ends at
// the next step boundary and the run ends as "interrupted" with exit status 128 + the signal
// (130, 143). A second signal of the same kind, while the run is still writing its ends, takes
// the default action (the handler is installed with SA_RESETHAND), so a stuck run can still be
// killed. SIGXFSZ is ignored for the whole process (ignore_file_size_signal): a file-size limit
// then makes the write fail with EFBIG, which is reported naming the file, as a full disk is.
#include <csignal>
#include <string>

namespace macromd {

// Installs the stop handlers while it lives and restores the previous ones after.
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  struct sigaction previous_int_ {};
  struct sigaction previous_term_ {};
};

void ignore_file_size_signal();
// "SIGINT", "SIGTERM", or "signal N".
[[nodiscard]] std::string signal_name(int signal_number);

}  // namespace macromd
