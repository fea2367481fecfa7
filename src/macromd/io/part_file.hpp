#pragma once
// An output file that grows during a run (a trajectory with every frame appended): written as
// `path.part` and renamed to `path` only when complete(), so that a file under its final name is
// always whole. A run that stops early leaves `path.part`, whole up to its last frame (a frame
// whose write failed is cut off again; only a kill in the middle of a write leaves half a one).
#include <cstdio>
#include <functional>
#include <string>
#include <string_view>

namespace macromd {

class PartFile {
 public:
  // Creates (truncates) `path.part`, or opens it at its end when a resumed run continues it
  // (io/output_start.hpp). Throws RunError naming it if it cannot be opened.
  explicit PartFile(std::string path);
  // Closes `path.part` if still open, without renaming it: an incomplete run keeps its name.
  ~PartFile();
  PartFile(const PartFile&) = delete;
  PartFile& operator=(const PartFile&) = delete;

  // Appends `text` and flushes, so that a full disk shows up at the frame that hit it. Throws
  // RunError naming the file; the failed frame is cut off again, so the file ends with its last
  // whole frame. After a failure every further append throws too and complete() leaves it as
  // `path.part`.
  void append(std::string_view text);
  // As append(), for writers that print to a stream themselves (`write` throws RunError on a
  // failed write, as write_extxyz_frame does).
  void append_with(const std::function<void(std::FILE*)>& write);
  // Flushes, closes and renames `path.part` to `path`. Throws RunError naming the file if that
  // fails. Does nothing when already complete or after a failed write.
  void complete();

  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] std::string part_path() const { return path_ + ".part"; }
  [[nodiscard]] bool failed() const { return failed_; }
  // Whether nothing is written yet (a resumed run continues a file that has its header).
  [[nodiscard]] bool empty() const { return file_ && std::ftell(file_) == 0; }

 private:
  [[noreturn]] void fail(std::string_view what, std::string_view reason);
  void check_usable() const;
  void cut_back(long whole);

  std::string path_;
  std::FILE* file_ = nullptr;
  bool failed_ = false;
};

}  // namespace macromd
