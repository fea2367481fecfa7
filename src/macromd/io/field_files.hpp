#pragma once
// The files of a field output named <name> in a run directory (docs/fields.md):
//   fields/<name>/window_<step, 9 digits>.csv and .vti, one pair per window;
//   fields/<name>.pvd, the ParaView series of the .vti files, rewritten after every window.
// Each file is written whole under a temporary name and renamed (io/atomic_file.hpp), so a run
// that stops early leaves complete windows and a series listing exactly them.
#include <string>
#include <vector>

#include "macromd/io/vtu_writer.hpp"
#include "macromd/observe/field_sink.hpp"

namespace macromd {

class FieldFiles final : public FieldSink {
 public:
  FieldFiles(const std::string& run_dir, const std::string& name);
  void write(const FieldWindow& window) override;
  void write_state(StateWriter& out) const override;
  void read_state(StateReader& in) override;

  [[nodiscard]] const std::string& directory() const { return dir_; }
  [[nodiscard]] const std::string& pvd_path() const { return pvd_; }

 private:
  std::string name_;
  std::string dir_;
  std::string pvd_;
  std::vector<PvdEntry> entries_;
  bool made_ = false;
};

}  // namespace macromd
