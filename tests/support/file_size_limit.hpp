#pragma once
// Running a piece of a test in a forked child whose files may not grow past a size limit
// (setrlimit(RLIMIT_FSIZE); SIGXFSZ ignored, so that a write beyond it fails with EFBIG as on a
// full disk instead of killing the child). The child reports the RunError it caught.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <exception>
#include <functional>
#include <string>

#include "macromd/core/error.hpp"

namespace macromd::testing {

struct ChildResult {
  int status = -1;  // 0: RunError caught; 1: none thrown; 2: another exception
  std::string message;
};

[[nodiscard]] inline ChildResult in_child_with_file_limit(rlim_t limit,
                                                          const std::function<void()>& body) {
  int fds[2];
  if (pipe(fds) != 0) return {};
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    std::signal(SIGXFSZ, SIG_IGN);
    const rlimit r{limit, limit};
    setrlimit(RLIMIT_FSIZE, &r);
    int code = 1;
    std::string message;
    try {
      body();
    } catch (const RunError& e) {
      code = 0;
      message = e.what();
    } catch (const std::exception& e) {
      code = 2;
      message = e.what();
    }
    (void)!write(fds[1], message.data(), message.size());
    close(fds[1]);
    _exit(code);
  }
  close(fds[1]);
  ChildResult result;
  char buffer[1024];
  ssize_t got = 0;
  while ((got = read(fds[0], buffer, sizeof buffer)) > 0)
    result.message.append(buffer, static_cast<std::size_t>(got));
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

}  // namespace macromd::testing
