#pragma once
// Writing a whole file so that it is never seen half-written: the content goes to
// `path.tmp`, is flushed and closed, and only then renamed over `path`.
#include <string>

namespace macromd {

// Throws RunError naming the path and the system's reason on any failure (and removes the
// temporary file).
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace macromd
