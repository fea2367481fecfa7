#include "macromd/app/view/safe_path.hpp"

#include <algorithm>
#include <string>

namespace macromd::view {

namespace fs = std::filesystem;

ResolvedPath resolve_inside(const fs::path& root, std::string_view relative) {
  if (relative.empty() || relative.front() == '/' ||
      relative.find_first_of(std::string_view("\\%\0", 3)) != std::string_view::npos)
    return {};
  std::size_t start = 0;
  while (start <= relative.size()) {
    const std::size_t end = std::min(relative.find('/', start), relative.size());
    const std::string_view part = relative.substr(start, end - start);
    if (part.empty() || part == "." || part == "..") return {};
    start = end + 1;
  }
  std::error_code ec;
  const fs::path wanted = root / fs::path(std::string(relative));
  if (!fs::exists(fs::symlink_status(wanted, ec))) return {PathVerdict::kNotFound, {}};
  const fs::path real = fs::canonical(wanted, ec);
  if (ec) return {PathVerdict::kNotFound, {}};
  // Component-wise prefix: /run2 is not inside /run.
  auto [r, w] = std::mismatch(root.begin(), root.end(), real.begin(), real.end());
  if (r != root.end()) return {};
  if (!fs::is_regular_file(real, ec)) return {PathVerdict::kNotFound, {}};
  return {PathVerdict::kInside, real};
}

}  // namespace macromd::view
