#pragma once
// Systems and helpers shared by the field tests: lattices, engines with a field averager
// attached, CSV reading.
#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "macromd/analysis/field_averager.hpp"
#include "support/test_systems.hpp"

namespace macromd::testing {

// A simple-cubic (square in 2D) lattice of spacing a filling a periodic box of n cells of a
// per axis, points at (i + 1/2) a, all moving at u.
template <int D>
System<D> lattice_system(int n, double a, const Vec<D>& u = {}, double cutoff = 2.5) {
  System<D> s;
  for (int d = 0; d < D; ++d) {
    s.box.lo[d] = 0.0;
    s.box.hi[d] = n * a;
    s.box.boundary[d] = Boundary::kPeriodic;
  }
  s.pairs = PairTable({Species{"a", 1.0, 1.0, 1.0}}, cutoff);
  std::int64_t id = 1;
  const int total = D == 2 ? n * n : n * n * n;
  for (int k = 0; k < total; ++k) {
    Vec<D> r;
    int rest = k;
    for (int d = 0; d < D; ++d) {
      r[d] = (rest % n + 0.5) * a;
      rest /= n;
    }
    s.particles.add(r, u, 0, id++);
  }
  return s;
}

// Gaussian velocities of temperature T (each component N(0, T / m)), reproducible.
template <int D>
void maxwell_boltzmann(System<D>& s, double temperature, unsigned seed) {
  std::mt19937_64 gen(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  auto& p = s.particles;
  for (std::size_t i = 0; i < p.n_local(); ++i)
    for (int d = 0; d < D; ++d)
      p.v[d][i] = normal(gen) * std::sqrt(temperature / s.pairs.mass(p.species[i]));
}

// An engine on `system` with one field averager; `averager` points at it.
template <int D>
struct FieldRun {
  std::unique_ptr<Simulation<D>> sim;
  FieldAverager<D>* averager = nullptr;
};

template <int D>
FieldRun<D> field_run(System<D> system, FieldAveragerSettings settings,
                      std::vector<std::unique_ptr<FieldSink>> sinks = {}) {
  FieldRun<D> run;
  ForceField<D> forces = lj_forces(system);
  run.sim = std::make_unique<Simulation<D>>(std::move(system), std::move(forces), EngineSettings{});
  auto averager = std::make_unique<FieldAverager<D>>(std::move(settings), std::move(sinks));
  run.averager = averager.get();
  run.sim->add_observer(std::move(averager));
  return run;
}

inline const std::vector<double>& values(const FieldWindow& w, const std::string& name) {
  const FieldColumn* c = w.table.find(name);
  if (c == nullptr) throw std::runtime_error("no column " + name);
  return c->values;
}

// A field CSV file read back: metadata, header and rows of numbers (strtod reads "nan").
struct CsvFile {
  std::map<std::string, std::string> meta;
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  [[nodiscard]] std::vector<double> column(const std::string& name) const {
    std::size_t k = 0;
    while (k < header.size() && header[k] != name) ++k;
    if (k == header.size()) throw std::runtime_error("no column " + name);
    std::vector<double> out;
    for (const auto& r : rows) out.push_back(r.at(k));
    return out;
  }
};

inline CsvFile read_csv(const std::string& path) {
  CsvFile f;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("# ", 0) == 0) {
      const auto eq = line.find(" = ");
      if (eq != std::string::npos)
        f.meta[line.substr(2, eq - 2)] = line.substr(eq + 3);
      else
        f.meta[line.substr(2)] = "";
      continue;
    }
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (f.header.empty()) {
      f.header = cells;
      continue;
    }
    std::vector<double> row;
    for (const auto& c : cells) row.push_back(std::strtod(c.c_str(), nullptr));
    f.rows.push_back(std::move(row));
  }
  return f;
}

}  // namespace macromd::testing
