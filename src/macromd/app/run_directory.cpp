#include "macromd/app/run_directory.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <utility>

#include "macromd/core/error.hpp"

namespace macromd {
namespace {

namespace fs = std::filesystem;

// The absolute, symlink-free form of `path`, also for parts that do not exist yet.
fs::path canonical_form(const std::string& path) {
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::absolute(path), ec);
  if (ec) p = fs::absolute(path).lexically_normal();
  if (p.has_relative_path() && p.filename().empty()) p = p.parent_path();  // "dir/" -> "dir"
  return p;
}

// True if `inner` is `outer` or lies below it (both canonical).
bool is_within(const fs::path& inner, const fs::path& outer) {
  const auto [o, i] = std::mismatch(outer.begin(), outer.end(), inner.begin(), inner.end());
  return o == outer.end();
}

// True if `file` is a JSON object written by macromd ("program": "macromd"), of `kind` if given.
bool is_macromd_json(const fs::path& file, const char* kind) {
  std::ifstream in(file);
  if (!in) return false;
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object()) return false;
  const auto program = j.find("program");
  if (program == j.end() || *program != "macromd") return false;
  if (!kind) return true;
  const auto k = j.find("kind");
  return k != j.end() && *k == kind;
}

int open_lock_file(const fs::path& dir, bool create) {
  const int flags = O_RDWR | O_CLOEXEC | (create ? O_CREAT : 0);
  return ::open((dir / kLockFileName).c_str(), flags, 0644);
}

bool try_lock(int fd) { return ::flock(fd, LOCK_EX | LOCK_NB) == 0; }

// What the holder of a lock wrote into it ("pid 123 on host"), for the message.
std::string lock_holder(const fs::path& dir) {
  std::ifstream in(dir / kLockFileName);
  std::string line;
  std::getline(in, line);
  return line.empty() ? "another process" : line;
}

void write_holder(int fd) {
  char host[256] = {};
  if (::gethostname(host, sizeof host - 1) != 0) std::strcpy(host, "unknown");
  const std::string text = fmt::format("pid {} on {}\n", ::getpid(), host);
  if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, text.data(), text.size(), 0) < 0)
    throw RunError(fmt::format("cannot write the lock file: {}", std::strerror(errno)));
}

}  // namespace

std::string reason_not_replaceable(const std::string& path, RunDirectoryKind kind,
                                   const std::vector<std::string>& inputs) {
  const fs::path dir = canonical_form(path);
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return "it is not a directory";
  if (is_within(canonical_form("."), dir)) return "it is, or holds, the current directory";
  if (kind == RunDirectoryKind::kRun && !is_macromd_json(dir / "manifest.json", nullptr))
    return "it has no manifest.json written by macromd, so macromd did not make it";
  if (kind == RunDirectoryKind::kSweep && !is_macromd_json(dir / kSweepMarkerName, "sweep"))
    return fmt::format("it has no {} written by macromd, so it is not a sweep directory of ours",
                       kSweepMarkerName);
  for (const std::string& input : inputs)
    if (!input.empty() && is_within(canonical_form(input), dir))
      return fmt::format("it holds '{}', which this run reads", input);
  return {};
}

RunDirectory RunDirectory::create(const std::string& path, bool force, RunDirectoryKind kind,
                                  const std::vector<std::string>& inputs) {
  const char* what = kind == RunDirectoryKind::kRun ? "run" : "sweep";
  const fs::path dir = canonical_form(path);
  std::error_code ec;
  fs::path aside;  // the replaced directory, renamed out of the way until the new one is held
  int old_lock = -1;
  if (fs::exists(fs::symlink_status(path, ec))) {
    if (!force)
      throw InputError(fmt::format("{} directory '{}' already exists", what, path), {},
                       "choose another with --out, or replace it with --force");
    if (const std::string reason = reason_not_replaceable(path, kind, inputs); !reason.empty())
      throw InputError(fmt::format("--force will not replace '{}': {}", path, reason), {},
                       "nothing was deleted; choose another --out, or remove it yourself");
    old_lock = open_lock_file(dir, false);
    if (old_lock >= 0 && !try_lock(old_lock)) {
      const std::string holder = lock_holder(dir);
      ::close(old_lock);
      throw InputError(
          fmt::format("--force will not replace '{}': a live run is writing it ({})", path, holder),
          {}, "nothing was deleted; wait for that run to end, or choose another --out");
    }
    aside = dir.parent_path() / fmt::format(".{}.replaced-{}", dir.filename().string(), ::getpid());
    fs::rename(dir, aside, ec);
    if (ec) {
      if (old_lock >= 0) ::close(old_lock);
      throw RunError(fmt::format("cannot move '{}' aside to replace it: {}", path, ec.message()));
    }
  }
  fs::create_directories(dir, ec);
  if (ec)
    throw RunError(fmt::format("cannot create {} directory '{}': {}", what, path, ec.message()));
  const int fd = open_lock_file(dir, true);
  if (fd < 0)
    throw RunError(
        fmt::format("cannot create '{}' in '{}': {}", kLockFileName, path, std::strerror(errno)));
  if (!try_lock(fd)) {
    ::close(fd);
    throw InputError(fmt::format("{} directory '{}' was taken by another run ({}) as it was made",
                                 what, path, lock_holder(dir)));
  }
  RunDirectory held(path, fd);
  write_holder(fd);
  if (!aside.empty()) {
    fs::remove_all(aside, ec);
    if (ec)
      std::cerr << fmt::format("warning: the replaced directory is left at '{}': {}\n",
                               aside.string(), ec.message());
  }
  if (old_lock >= 0) ::close(old_lock);
  return held;
}

RunDirectory RunDirectory::reopen(const std::string& path) {
  const fs::path dir = canonical_form(path);
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw InputError(fmt::format("run directory '{}' does not exist", path));
  if (!is_macromd_json(dir / "manifest.json", nullptr))
    throw InputError(
        fmt::format("'{}' is not a run directory of macromd (no manifest.json of ours)", path));
  const int fd = open_lock_file(dir, true);
  if (fd < 0)
    throw RunError(
        fmt::format("cannot open '{}' in '{}': {}", kLockFileName, path, std::strerror(errno)));
  if (!try_lock(fd)) {
    const std::string holder = lock_holder(dir);
    ::close(fd);
    throw InputError(fmt::format("a live run is writing '{}' ({})", path, holder), {},
                     "wait for that run to end");
  }
  RunDirectory held(path, fd);
  write_holder(fd);
  return held;
}

RunDirectory::RunDirectory(RunDirectory&& other) noexcept
    : path_(std::move(other.path_)), lock_fd_(std::exchange(other.lock_fd_, -1)) {}

RunDirectory& RunDirectory::operator=(RunDirectory&& other) noexcept {
  if (this != &other) {
    if (lock_fd_ >= 0) ::close(lock_fd_);
    path_ = std::move(other.path_);
    lock_fd_ = std::exchange(other.lock_fd_, -1);
  }
  return *this;
}

RunDirectory::~RunDirectory() {
  if (lock_fd_ >= 0) ::close(lock_fd_);  // closing the last descriptor releases the flock
}

}  // namespace macromd
