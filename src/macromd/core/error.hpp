#pragma once
// Errors a user can cause (bad input) as opposed to programming errors (assertions).
// InputError carries, where known, the file position of the offending value and a hint; the
// command line prints it as `file:line:column: message` and exits with status 2.
#include <stdexcept>
#include <string>

namespace macromd {

struct SourcePosition {
  std::string file;  // empty when the value did not come from a file
  int line = 0;      // 1-based; 0 when unknown
  int column = 0;    // 1-based; 0 when unknown
};

class InputError : public std::runtime_error {
 public:
  explicit InputError(std::string message, SourcePosition where = {}, std::string hint = {})
      : std::runtime_error(std::move(message)), where_(std::move(where)), hint_(std::move(hint)) {}

  [[nodiscard]] const SourcePosition& where() const noexcept { return where_; }
  [[nodiscard]] const std::string& hint() const noexcept { return hint_; }
  // `file:line:column: message (hint)`, with the parts that are known.
  [[nodiscard]] std::string formatted() const;

 private:
  SourcePosition where_;
  std::string hint_;
};

// A run that started correctly but cannot go on (it went unstable, a disk filled up).
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace macromd
