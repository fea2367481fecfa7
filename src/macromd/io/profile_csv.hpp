#pragma once
// CSV files of profiles and probes (docs/fields.md).
//   profile: profiles/<name>/window_<step, 9 digits>.csv, one per window: `# key = value`
//            metadata (macromd profile 1, dimension, step, time, samples, start, end, bins,
//            width, min_samples), then columns distance,x,y[,z],samples,valid,<fields>, one row
//            per bin from start to end;
//   probe:   probes/<name>.csv, one file for the run: metadata (macromd probe 1, dimension,
//            radius, min_samples, point.<k> = x y [z]), then columns step,time,samples (snapshots),
//            and for each probe k: p<k>.samples, p<k>.valid, p<k>.<field>...; one row per window.
// The probe file grows during the run as probes/<name>.csv.part and is renamed when the run
// is over (io/part_file.hpp).
#include <memory>
#include <string>
#include <vector>

#include "macromd/io/part_file.hpp"
#include "macromd/observe/profile_window.hpp"

namespace macromd {

struct ProfileMeta {
  std::vector<double> start, end;
  std::int64_t bins = 0;
  double width = 0.0;
};

[[nodiscard]] std::string format_profile_csv(const ProfileWindow& window, const ProfileMeta& meta);

// Writes each window of a profile to <dir>/window_<step>.csv atomically (creating dir).
class ProfileFiles {
 public:
  ProfileFiles(std::string dir, ProfileMeta meta) : dir_(std::move(dir)), meta_(std::move(meta)) {}
  void write(const ProfileWindow& window);

 private:
  std::string dir_;
  ProfileMeta meta_;
  bool made_ = false;
};

class ProbeFile {
 public:
  ProbeFile(std::string path, int dimension, double radius, std::int64_t min_samples,
            std::vector<std::vector<double>> points);
  void write(const ProbeWindow& window);
  void complete();

 private:
  std::string path_;
  std::string header_;
  std::unique_ptr<PartFile> file_;  // opened at the first window
};

}  // namespace macromd
