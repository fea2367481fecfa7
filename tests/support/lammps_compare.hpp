#pragma once
// Helpers of the tests that run LAMMPS (`lmp`) and macromd on the same system and compare them:
// a shell, a fresh folder, thermo.csv and LAMMPS log columns, the last frame of a text dump.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "support/read_text.hpp"

namespace macromd::testing_lammps {

namespace fs = std::filesystem;

using Columns = std::map<std::string, std::vector<double>>;

using macromd::testing::read_text;

inline int shell(const std::string& command) { return std::system(command.c_str()); }

inline fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Runs `lmp -in SCRIPT` in `dir` with its log in LOG; true on success.
inline bool run_lmp(const fs::path& dir, const std::string& script, const std::string& log) {
  return shell(fmt::format("cd {} && lmp -in {} -log {} -screen none > {}.out 2>&1", dir.string(),
                           script, log, log)) == 0;
}

inline Columns read_csv(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  for (std::stringstream s(line); std::getline(s, line, ',');) header.push_back(line);
  Columns out;
  while (std::getline(in, line)) {
    std::stringstream s(line);
    std::string cell;
    for (std::size_t k = 0; k < header.size() && std::getline(s, cell, ','); ++k)
      out[header[k]].push_back(std::stod(cell));
  }
  return out;
}

// The thermo table of a LAMMPS log (the rows of every run, one after the other; the first row
// of each later run repeats the last of the one before and is skipped).
inline Columns read_lammps_thermo(const fs::path& log) {
  std::ifstream in(log);
  std::string line;
  std::vector<std::string> header;
  Columns out;
  bool in_table = false, first_row = false;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::vector<std::string> w;
    for (std::string x; row >> x;) w.push_back(x);
    if (w.empty()) continue;
    if (!in_table) {
      if (w[0] == "Step") {
        first_row = !header.empty();
        header = w;
        in_table = true;
      }
      continue;
    }
    if (w[0] == "Loop") {
      in_table = false;
      continue;
    }
    if (w.size() != header.size()) continue;
    if (first_row) {
      first_row = false;
      continue;
    }
    for (std::size_t k = 0; k < w.size(); ++k) out[header[k]].push_back(std::stod(w[k]));
  }
  return out;
}

// id -> position of a LAMMPS text dump's last frame (columns id ... x y z ...).
inline std::map<std::int64_t, std::array<double, 3>> dump_by_id(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  std::map<std::int64_t, std::array<double, 3>> out;
  std::vector<std::string> columns;
  while (std::getline(in, line)) {
    if (line.rfind("ITEM: ATOMS", 0) == 0) {
      out.clear();
      columns.clear();
      std::istringstream s(line.substr(11));
      for (std::string c; s >> c;) columns.push_back(c);
      continue;
    }
    if (line.rfind("ITEM", 0) == 0) {
      columns.clear();
      continue;
    }
    if (columns.empty()) continue;
    std::istringstream s(line);
    std::map<std::string, double> v;
    for (const std::string& c : columns) s >> v[c];
    out[static_cast<std::int64_t>(v["id"])] = {v["x"], v["y"], v["z"]};
  }
  return out;
}

// Largest relative difference of a column over the rows, against max(|a|, |b|, floor).
inline double worst_relative(const std::vector<double>& a, const std::vector<double>& b,
                             double floor = 0.0) {
  double worst = 0.0;
  for (std::size_t k = 0; k < a.size() && k < b.size(); ++k)
    worst = std::max(
        worst, std::abs(a[k] - b[k]) / std::max({std::abs(a[k]), std::abs(b[k]), floor, 1e-300}));
  return worst;
}

inline double largest_abs(const std::vector<double>& a) {
  double m = 0.0;
  for (double x : a) m = std::max(m, std::abs(x));
  return m;
}

// The box lengths of a LAMMPS text dump's last frame along its periodic axes ("pp" in ITEM: BOX
// BOUNDS), 0 along the others.
inline std::array<double, 3> periodic_lengths(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  std::array<double, 3> out{0.0, 0.0, 0.0};
  while (std::getline(in, line)) {
    if (line.rfind("ITEM: BOX BOUNDS", 0) != 0) continue;
    std::istringstream flags(line.substr(16));
    for (int d = 0; d < 3; ++d) {
      std::string flag;
      flags >> flag;
      std::getline(in, line);
      std::istringstream bounds(line);
      double lo = 0.0, hi = 0.0;
      bounds >> lo >> hi;
      out[static_cast<std::size_t>(d)] = flag == "pp" ? hi - lo : 0.0;
    }
  }
  return out;
}

// Largest distance between the atoms of two dumps matched by id (inf if the ids differ), as the
// nearest periodic image along axes of `periodic` length > 0: LAMMPS wraps atoms back into a
// periodic box only when it rebuilds its neighbour lists, macromd at every step.
inline double worst_distance(const std::map<std::int64_t, std::array<double, 3>>& a,
                             const std::map<std::int64_t, std::array<double, 3>>& b,
                             const std::array<double, 3>& periodic) {
  if (a.size() != b.size()) return INFINITY;
  double worst = 0.0;
  for (const auto& [id, r] : a) {
    const auto it = b.find(id);
    if (it == b.end()) return INFINITY;
    double d2 = 0.0;
    for (std::size_t d = 0; d < 3; ++d) {
      double dx = r[d] - it->second[d];
      if (periodic[d] > 0.0) dx -= periodic[d] * std::round(dx / periodic[d]);
      d2 += dx * dx;
    }
    worst = std::max(worst, std::sqrt(d2));
  }
  return worst;
}

// Largest distance between the atoms of two dumps matched by id (inf if the ids differ).
inline double worst_distance(const std::map<std::int64_t, std::array<double, 3>>& a,
                             const std::map<std::int64_t, std::array<double, 3>>& b) {
  if (a.size() != b.size()) return INFINITY;
  double worst = 0.0;
  for (const auto& [id, r] : a) {
    const auto it = b.find(id);
    if (it == b.end()) return INFINITY;
    worst = std::max(worst,
                     std::hypot(r[0] - it->second[0], r[1] - it->second[1], r[2] - it->second[2]));
  }
  return worst;
}

}  // namespace macromd::testing_lammps
