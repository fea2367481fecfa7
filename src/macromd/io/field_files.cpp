#include "macromd/io/field_files.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <system_error>

#include "macromd/core/error.hpp"
#include "macromd/io/atomic_file.hpp"
#include "macromd/io/field_csv.hpp"
#include "macromd/io/field_vti.hpp"

namespace macromd {

namespace fs = std::filesystem;

FieldFiles::FieldFiles(const std::string& run_dir, const std::string& name)
    : name_(name),
      dir_((fs::path(run_dir) / "fields" / name).string()),
      pvd_((fs::path(run_dir) / "fields" / (name + ".pvd")).string()) {}

void FieldFiles::write(const FieldWindow& window) {
  if (!made_) {
    std::error_code error;
    fs::create_directories(dir_, error);
    if (error) throw RunError(fmt::format("cannot create {}: {}", dir_, error.message()));
    made_ = true;
  }
  const std::string stem = field_window_stem(window.step);
  write_file_atomically((fs::path(dir_) / (stem + ".csv")).string(), format_field_csv(window));
  write_file_atomically((fs::path(dir_) / (stem + ".vti")).string(), format_field_vti(window));
  entries_.push_back({window.time, window.step, name_ + "/" + stem + ".vti"});
  write_file_atomically(pvd_, format_pvd(entries_));
}

void FieldFiles::write_state(StateWriter& out) const { write_pvd_entries(out, entries_); }

void FieldFiles::read_state(StateReader& in) { entries_ = read_pvd_entries(in); }

}  // namespace macromd
