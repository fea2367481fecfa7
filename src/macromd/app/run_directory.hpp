#pragma once
// The run directory: where one run's outputs go (default runs/<name>/). An existing directory
// is never overwritten silently: it is refused unless --force, which removes it first.
#include <string>

namespace macromd {

// Creates `path` (and parents). Throws InputError if it exists and `force` is false.
void create_run_directory(const std::string& path, bool force);

}  // namespace macromd
