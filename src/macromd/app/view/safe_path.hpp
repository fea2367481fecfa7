#pragma once
// Which file of a run directory a request may read: the one place that decides, so that the
// rules are tested once (tests/app/view_server_test.cpp).
#include <filesystem>
#include <string_view>

namespace macromd::view {

enum class PathVerdict { kInside, kNotFound, kForbidden };

struct ResolvedPath {
  PathVerdict verdict = PathVerdict::kForbidden;
  std::filesystem::path path;  // canonical, when kInside
};

// `relative` as the HTTP library hands it over (percent-decoded once). Forbidden: empty, an
// absolute path, a backslash, a NUL, a '%' left after decoding (double encoding), a "." or ".."
// component, and any path whose canonical form (symlinks resolved) is not inside `root`. Not
// found: a path inside that does not exist or is not a regular file. `root` must be canonical.
[[nodiscard]] ResolvedPath resolve_inside(const std::filesystem::path& root,
                                          std::string_view relative);

}  // namespace macromd::view
