#pragma once
// Movies from snapshot frames, through the `ffmpeg` program when it is installed. A movie is a
// convenience on top of the frames, which are the output: failing to make one is reported, not
// thrown.
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace macromd {

// Full path of the executable `name` in the directories of PATH, or nullopt.
[[nodiscard]] std::optional<std::string> find_program(std::string_view name);

struct MovieResult {
  bool made = false;
  std::string problem;  // why not, when not made
};

// Encodes the PNG `frames` (all of one size), in order, as an H.264 MP4 at `path`: yuv420p
// (what players expect), padded by one pixel where a dimension is odd (yuv420p needs even
// ones), `fps` frames per second. The frames are fed to `ffmpeg` (a program path) through its
// standard input, so that no file name is ever parsed as a pattern. Written to `path.tmp`
// and renamed when ffmpeg succeeds.
[[nodiscard]] MovieResult make_movie(const std::string& ffmpeg, std::span<const std::string> frames,
                                     const std::string& path, int fps);

}  // namespace macromd
