#pragma once
// Where each key of an input table was written, so that errors found long after parsing (a body
// outside the box, a shape with a bad radius) still point at `file:line:column`.
#include <map>
#include <string>

#include "macromd/core/error.hpp"

namespace macromd {

// Where each key of a table was written: key name -> position. `table` is the table itself.
struct Origin {
  SourcePosition table;
  std::map<std::string, SourcePosition> keys;
  // Position of `key`, or of the table when the key was not written (a default).
  [[nodiscard]] SourcePosition of(const std::string& key) const {
    const auto it = keys.find(key);
    return it != keys.end() ? it->second : table;
  }
};

}  // namespace macromd
