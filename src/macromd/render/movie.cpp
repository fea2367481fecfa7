#include "macromd/render/movie.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

extern char** environ;

namespace macromd {
namespace {

// Sends all of `data`; false if the reader has gone (ffmpeg stopped early). A socket rather
// than a pipe so that MSG_NOSIGNAL turns that case into EPIPE instead of a SIGPIPE that would
// kill the run.
bool send_all(int fd, const std::string& data) {
  std::size_t sent = 0;
  while (sent < data.size()) {
    const ssize_t k = ::send(fd, data.data() + sent, data.size() - sent, MSG_NOSIGNAL);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    sent += static_cast<std::size_t>(k);
  }
  return true;
}

}  // namespace

std::optional<std::string> find_program(std::string_view name) {
  const char* path = std::getenv("PATH");
  if (path == nullptr || name.empty()) return std::nullopt;
  std::string_view rest(path);
  while (true) {
    const std::size_t colon = rest.find(':');
    const std::string_view dir = rest.substr(0, colon);
    // An empty PATH entry means the current directory.
    const std::filesystem::path folder = dir.empty() ? std::filesystem::path(".") : dir;
    const std::string candidate = (folder / name).string();
    std::error_code ec;
    if (std::filesystem::is_regular_file(candidate, ec) && ::access(candidate.c_str(), X_OK) == 0)
      return candidate;
    if (colon == std::string_view::npos) return std::nullopt;
    rest.remove_prefix(colon + 1);
  }
}

MovieResult make_movie(const std::string& ffmpeg, std::span<const std::string> frames,
                       const std::string& path, int fps) {
  const std::string temporary = path + ".tmp";
  const std::string rate = fmt::format("{}", fps);
  std::vector<std::string> args = {
      ffmpeg,       "-hide_banner", "-loglevel",  "error",   "-y",
      "-f",         "image2pipe",   "-framerate", rate,      "-c:v",
      "png",        "-i",           "pipe:0",     "-vf",     "pad=ceil(iw/2)*2:ceil(ih/2)*2",
      "-c:v",       "libx264",      "-pix_fmt",   "yuv420p", "-movflags",
      "+faststart", "-f",           "mp4",        temporary};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  int fds[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0)
    return {false, fmt::format("cannot connect to ffmpeg: {}", std::strerror(errno))};
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDIN_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int spawned = ::posix_spawn(&pid, ffmpeg.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[1]);
  if (spawned != 0) {
    ::close(fds[0]);
    return {false, fmt::format("cannot start {}: {}", ffmpeg, std::strerror(spawned))};
  }

  std::string problem;
  for (const std::string& frame : frames) {
    std::ifstream in(frame, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!in.good() && !in.eof()) {
      problem = fmt::format("cannot read {}", frame);
      break;
    }
    if (!send_all(fds[0], bytes)) break;  // ffmpeg's exit status says why
  }
  ::close(fds[0]);  // end of input
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (problem.empty() && !(WIFEXITED(status) && WEXITSTATUS(status) == 0))
    problem = WIFEXITED(status) ? fmt::format("ffmpeg failed (exit status {})", WEXITSTATUS(status))
                                : "ffmpeg was killed";
  std::error_code ec;
  if (problem.empty()) {
    std::filesystem::rename(temporary, path, ec);
    if (!ec) return {true, {}};
    problem = fmt::format("cannot rename {} to {}: {}", temporary, path, ec.message());
  }
  std::filesystem::remove(temporary, ec);
  return {false, problem};
}

}  // namespace macromd
