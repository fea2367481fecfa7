#pragma once
// The run directory: where one run's (or one sweep's) outputs go, default runs/<name>/.
//
// Nothing of the user's is ever deleted. An existing directory is refused unless --force, and
// --force replaces only a directory that macromd itself made (a run directory whose
// manifest.json says "program": "macromd", or a sweep directory with its sweep.json marker),
// that no live run holds, and that holds neither the current directory nor a file the run
// reads. While a run writes, it holds an exclusive flock(2) on `macromd.lock` inside the
// directory, so that a second writer (or a --force aimed at it) is refused.
#include <string>
#include <vector>

namespace macromd {

inline constexpr const char* kLockFileName = "macromd.lock";
inline constexpr const char* kSweepMarkerName = "sweep.json";

enum class RunDirectoryKind { kRun, kSweep };

// A directory this process has created and holds locked until the object is destroyed.
class RunDirectory {
 public:
  // Creates `path` (and parents) and locks it. If it exists: without `force`, throws InputError;
  // with `force`, replaces it if it is ours of the same kind, unlocked, and contains none of
  // `inputs` nor the current directory, and throws InputError otherwise, leaving it intact.
  static RunDirectory create(const std::string& path, bool force, RunDirectoryKind kind,
                             const std::vector<std::string>& inputs = {});

  // Locks the existing run directory `path` to continue it (`macromd resume`). Throws
  // InputError when it is not a run directory of macromd, or a live run holds it.
  static RunDirectory reopen(const std::string& path);

  RunDirectory(RunDirectory&& other) noexcept;
  RunDirectory& operator=(RunDirectory&& other) noexcept;
  RunDirectory(const RunDirectory&) = delete;
  RunDirectory& operator=(const RunDirectory&) = delete;
  ~RunDirectory();

  [[nodiscard]] const std::string& path() const noexcept { return path_; }

 private:
  RunDirectory(std::string path, int lock_fd) : path_(std::move(path)), lock_fd_(lock_fd) {}

  std::string path_;
  int lock_fd_ = -1;
};

// Why `path` may not be replaced by a run (or sweep) of macromd, or empty if it may be: not
// made by macromd, the current directory or above it, holding one of `inputs`.
[[nodiscard]] std::string reason_not_replaceable(const std::string& path, RunDirectoryKind kind,
                                                 const std::vector<std::string>& inputs);

}  // namespace macromd
