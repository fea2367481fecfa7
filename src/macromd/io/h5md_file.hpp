#pragma once
// The few HDF5 operations the H5MD writer needs, behind a small class so that <hdf5.h> stays in
// one .cpp: groups, attributes, fixed datasets and time series (an H5MD time-dependent element:
// `step`, `time` and an extendible, chunked `value`). Every failure throws RunError with what
// was being done and HDF5's own reason (its error stack is not printed to stderr).
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace macromd {

class H5mdFile {
 public:
  enum class Type { kInt32, kInt64, kFloat64 };

  // Creates (truncates) the HDF5 file at `path`; `error_prefix` starts every error message
  // ("cannot write out.h5 (kept as out.h5.part)").
  H5mdFile(const std::string& path, std::string error_prefix);
  // Opens the existing file at `path` to write on (a resumed run): its series are reopened
  // with reopen_series(), in the order they were made.
  struct Existing {};
  H5mdFile(const std::string& path, std::string error_prefix, Existing);
  // Closes every handle, ignoring failures (finish() reports them through close()).
  ~H5mdFile();
  H5mdFile(const H5mdFile&) = delete;
  H5mdFile& operator=(const H5mdFile&) = delete;

  // Creates group `path` (and its parents), e.g. "particles/all/box".
  void group(const std::string& path);
  // Attributes on the object at `object`: an integer or real array (a scalar when `scalar`),
  // a string (scalar) or an array of strings (fixed length, NUL-terminated).
  void attribute(const std::string& object, const std::string& name,
                 std::span<const std::int32_t> values, bool scalar = false);
  void attribute(const std::string& object, const std::string& name,
                 std::span<const double> values);
  void attribute(const std::string& object, const std::string& name, const std::string& value);
  void attribute(const std::string& object, const std::string& name,
                 std::span<const std::string> values);

  // A time-independent dataset of `count` values of `type`.
  void fixed(const std::string& path, Type type, std::size_t count, const void* data);

  // A time series at group `path` whose value has shape [frames, frame_shape...]; chunks are one
  // frame deep and about 1 MiB; `compression` 1 ... 9 adds shuffle + deflate. Returns its handle
  // for append().
  int series(const std::string& path, Type type, std::vector<std::uint64_t> frame_shape,
             int compression);
  // Reopens the time series at `path` that series() made, cut back to its first `frames`
  // frames (a resumed run drops what came after its checkpoint). Returns its handle.
  int reopen_series(const std::string& path, Type type, std::vector<std::uint64_t> frame_shape,
                    std::uint64_t frames);
  // Appends one frame (step, time, values in C order of frame_shape) to series `s`; with
  // `replace_last`, overwrites its last frame instead (there must be one).
  void append(int s, std::int64_t step, double time, const void* values, bool replace_last = false);

  // Writes what HDF5 holds in memory to the file, so that a full disk shows up now.
  void flush();
  // Closes the file; throws if the last writes fail.
  void close();

 private:
  struct Series {
    std::int64_t group, step, time, value;  // hid_t
    Type type;
    std::vector<std::uint64_t> frame_shape;
    std::uint64_t frames = 0;
  };
  [[noreturn]] void fail(const std::string& what) const;
  std::int64_t open_object(const std::string& path) const;

  std::string error_prefix_;
  std::int64_t file_ = -1;  // hid_t
  std::vector<Series> series_;
};

}  // namespace macromd
