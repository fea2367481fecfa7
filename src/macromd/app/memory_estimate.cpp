#include "macromd/app/memory_estimate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <numbers>
#include <sstream>

#include "macromd/app/field_settings.hpp"
#include "macromd/core/particles.hpp"
#include "macromd/scene/fill.hpp"
#include "macromd/scene/shape.hpp"

namespace macromd {
namespace {

// The longest interaction range of the pair table: the largest pair cutoff (explicit, or
// simulation.cutoff times the pair's sigma, mixed as the arithmetic mean) plus the skin.
double interaction_range(const Scenario& s) {
  double sigma = 0.0;
  for (const SpeciesSection& sp : s.species) sigma = std::max(sigma, sp.sigma);
  double cutoff = s.simulation.cutoff * sigma;
  for (const PairSection& p : s.pairs) {
    if (const auto rc = p.value("cutoff")) cutoff = std::max(cutoff, *rc);
    if (const auto sigma = p.value("sigma"))
      cutoff = std::max(cutoff, s.simulation.cutoff * *sigma);
  }
  return cutoff + s.simulation.skin;
}

double ball_volume(int dimension, double r) {
  return dimension == 2 ? std::numbers::pi * r * r : 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

// Bytes per field bin: the accumulator's counts, masses, energy, virial, mean velocity and
// co-moments, one count per species, and about as much again for the window handed to the
// files.
double bytes_per_bin(int dimension, std::size_t species) {
  const int sym = dimension * (dimension + 1) / 2;
  const double accumulator = 8.0 * (5 + 2 * sym + dimension) + 8.0 * species;
  return 2.0 * accumulator;
}

double product_of_cells(const std::vector<double>& lengths, const std::vector<double>& cell) {
  double cells = 1.0;
  for (std::size_t d = 0; d < lengths.size(); ++d)
    cells *= std::max(1.0, std::ceil(lengths[d] / cell[d]));
  return cells;
}

std::string count_text(double n) {
  return n < 1e6 ? fmt::format("{:.0f}", n) : fmt::format("{:.3g}", n);
}

double parse_size(const std::string& text) {
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  std::string suffix = text.substr(used);
  if (!suffix.empty() && (suffix.back() == 'B' || suffix.back() == 'b')) suffix.pop_back();
  if (!suffix.empty() && (suffix.back() == 'i')) suffix.pop_back();
  double unit = 0.0;
  if (suffix.empty())
    unit = 1.0;
  else if (suffix == "K" || suffix == "k")
    unit = 1024.0;
  else if (suffix == "M" || suffix == "m")
    unit = 1024.0 * 1024.0;
  else if (suffix == "G" || suffix == "g")
    unit = 1024.0 * 1024.0 * 1024.0;
  else if (suffix == "T" || suffix == "t")
    unit = 1024.0 * 1024.0 * 1024.0 * 1024.0;
  if (used == 0 || unit == 0.0 || !(value > 0.0) || !std::isfinite(value))
    throw InputError(
        fmt::format("--max-memory '{}': expected a size such as 4G, 512M or 1e9", text));
  return value * unit;
}

// A number from the first line of a file, or -1 ("max", missing, unreadable).
double number_in(const std::string& path) {
  std::ifstream in(path);
  std::string word;
  if (!(in >> word)) return -1.0;
  try {
    std::size_t used = 0;
    const double v = std::stod(word, &used);
    return used == word.size() ? v : -1.0;
  } catch (const std::exception&) {
    return -1.0;
  }
}

// The room under this process's cgroup memory limit, or -1 when there is none.
double cgroup_room() {
  std::ifstream in("/proc/self/cgroup");
  double best = -1.0;
  for (std::string line; std::getline(in, line);) {
    // v2: "0::/path"; v1: "N:memory:/path" (possibly among other controllers).
    const auto first = line.find(':');
    const auto second = line.find(':', first + 1);
    if (first == std::string::npos || second == std::string::npos) continue;
    const std::string controllers = line.substr(first + 1, second - first - 1);
    const std::string path = line.substr(second + 1);
    double limit = -1.0, usage = -1.0;
    if (controllers.empty()) {
      limit = number_in("/sys/fs/cgroup" + path + "/memory.max");
      usage = number_in("/sys/fs/cgroup" + path + "/memory.current");
    } else if (("," + controllers + ",").find(",memory,") != std::string::npos) {
      limit = number_in("/sys/fs/cgroup/memory" + path + "/memory.limit_in_bytes");
      usage = number_in("/sys/fs/cgroup/memory" + path + "/memory.usage_in_bytes");
      if (limit > 1e18) limit = -1.0;  // v1 writes "no limit" as a huge number
    }
    if (limit < 0.0) continue;
    const double room = std::max(0.0, limit - std::max(usage, 0.0));
    best = best < 0.0 ? room : std::min(best, room);
  }
  return best;
}

double mem_available() {
  std::ifstream in("/proc/meminfo");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("MemAvailable:", 0) != 0) continue;
    std::istringstream words(line.substr(13));
    double kb = -1.0;
    words >> kb;
    return kb >= 0.0 ? kb * 1024.0 : -1.0;
  }
  return -1.0;
}

}  // namespace

double MemoryEstimate::total() const {
  double sum = 0.0;
  for (const MemoryItem& item : items) sum += item.bytes;
  return sum;
}

template <int D>
MemoryEstimate estimate_memory(const Scenario& scenario) {
  MemoryEstimate out;
  Bounds<D> box;
  std::vector<double> lengths(D);
  for (int d = 0; d < D; ++d) {
    box.lo[d] = scenario.box.lo[d];
    box.hi[d] = scenario.box.hi[d];
    lengths[d] = box.hi[d] - box.lo[d];
  }
  const double range = interaction_range(scenario);

  // Bodies first: the particle count drives most of the rest.
  double densest = 0.0;
  std::vector<MemoryItem> bodies;
  for (const BodySection& body : scenario.bodies) {
    if (!body.shape || !body.lattice) continue;  // an import: bounded by its file
    const std::unique_ptr<Shape<D>> shape = make_shape<D>(*body.shape);
    const double n = estimate_fill_count<D>(*shape, *body.lattice, box);
    const double volume = shape_volume(*shape, box);
    if (volume > 0.0 && std::isfinite(volume) && std::isfinite(n))
      densest = std::max(densest, n / volume);
    out.particles += n;
    bodies.push_back(
        {fmt::format("body '{}' (about {} particles)", body.name, count_text(n)), n,
         body.lattice->origin.table.line > 0 ? body.lattice->origin.table : body.origin.table});
  }
  // Per particle: x, v, f, x at the last build, the last good x and v, the whole-step velocity
  // scratch (D doubles each), pe, the virial, species, group, id, cell-grid indices.
  constexpr double kPerParticle =
      8.0 * (7 * D + 1 + kSymComponents<D>)+4 * 2 + 8 + 4 * 2 + 8 + 4 * 2;
  double ghosts = 0.0;
  for (int d = 0; d < D; ++d)
    if (scenario.box.boundary[d] == "periodic") ghosts += 2.0 * range / lengths[d];
  for (MemoryItem& b : bodies) {
    b.bytes *= kPerParticle * (1.0 + std::min(ghosts, 8.0));
    out.items.push_back(b);
  }
  const double slots = std::ceil(densest * ball_volume(D, range) * 1.25);  // + lane padding
  out.items.push_back({fmt::format("neighbour table (about {} slots a particle)", slots),
                       out.particles * slots * 4.0, scenario.simulation.origin.of("skin")});
  std::vector<double> cell(D, range);
  std::vector<double> padded(D);
  for (int d = 0; d < D; ++d) padded[d] = lengths[d] + 2.0 * range;
  const double grid_cells = product_of_cells(padded, cell);
  out.items.push_back({fmt::format("neighbour cell grid ({} cells)", count_text(grid_cells)),
                       grid_cells * 8.0, scenario.box.origin.of("hi")});

  const std::size_t species = scenario.species.size();
  for (const OutputSpec& spec : scenario.output.fields) {
    const FieldOutputSettings f = read_field_settings(spec, scenario);
    const double bins = product_of_cells(lengths, f.averager.cell_size);
    out.items.push_back({fmt::format("field '{}' ({} cells)", f.name, count_text(bins)),
                         bins * bytes_per_bin(D, species), spec.origin.of("cell_size")});
  }
  for (const OutputSpec& spec : scenario.output.profiles) {
    const ProfileSettings p = read_profile_settings(spec, scenario);
    const double bins = static_cast<double>(p.bins);
    out.items.push_back({fmt::format("profile '{}' ({} bins)", p.name, count_text(bins)),
                         bins * bytes_per_bin(D, species), spec.origin.of("bins")});
  }
  for (const OutputSpec& spec : scenario.output.probes) {
    const ProbeSettings p = read_probe_settings(spec, scenario);
    const double bins = static_cast<double>(p.points.size());
    out.items.push_back({fmt::format("probe '{}' ({} points)", p.name, count_text(bins)),
                         bins * bytes_per_bin(D, species), spec.origin.of("points")});
  }
  for (const OutputSpec& spec : scenario.output.trajectories)
    out.items.push_back({fmt::format("{} trajectory frame buffer", spec.format),
                         out.particles * 200.0, spec.origin.table});
  // While a checkpoint is written the state is held three times over: the columns' copies,
  // the engine section and the encoded file (positions, half-step velocities, forces and the
  // neighbour list's build positions, D doubles each; id, species, group).
  // It grows with the particles: a refusal points at the biggest body, as for the particles.
  const double state = out.particles * (4.0 * D * 8.0 + 16.0);
  SourcePosition blame = scenario.output.origin.table;
  double biggest = -1.0;
  for (const MemoryItem& b : bodies)
    if (b.bytes > biggest) {
      biggest = b.bytes;
      blame = b.where;
    }
  out.items.push_back({"checkpoint being written", 3.0 * state, blame});
  return out;
}

std::optional<MemoryLimit> memory_limit(const std::string& max_memory) {
  if (!max_memory.empty()) return MemoryLimit{parse_size(max_memory), "--max-memory"};
  const double available = mem_available();
  const double room = cgroup_room();
  if (available < 0.0 && room < 0.0) return std::nullopt;
  if (room >= 0.0 && (available < 0.0 || room < available))
    return MemoryLimit{room, "the room under this process's cgroup memory limit"};
  return MemoryLimit{available, "MemAvailable in /proc/meminfo"};
}

void require_memory(const MemoryEstimate& estimate, const std::optional<MemoryLimit>& limit) {
  const double total = estimate.total();
  if (!limit || (total <= limit->bytes && std::isfinite(total))) return;
  const MemoryItem* largest = nullptr;
  for (const MemoryItem& item : estimate.items)
    if (!largest || !(item.bytes <= largest->bytes)) largest = &item;
  std::string parts;
  for (const MemoryItem& item : estimate.items)
    if (item.bytes >= 0.01 * total || !std::isfinite(item.bytes))
      parts +=
          fmt::format("{}{} {}", parts.empty() ? "" : ", ", item.what, format_bytes(item.bytes));
  throw InputError(
      fmt::format("the run needs about {} of memory ({}), more than the {} available ({})",
                  format_bytes(total), parts, format_bytes(limit->bytes), limit->source),
      largest ? largest->where : SourcePosition{},
      "make it smaller here, or give --max-memory SIZE if more will be free when it runs");
}

std::string format_bytes(double bytes) {
  if (!std::isfinite(bytes)) return "more bytes than a double holds";
  const char* units[] = {"B", "kB", "MB", "GB", "TB", "PB", "EB"};
  int u = 0;
  while (bytes >= 1000.0 && u < 6) {
    bytes /= 1000.0;
    ++u;
  }
  if (bytes >= 1000.0) return fmt::format("{:.3g} EB", bytes);
  return fmt::format("{:.3g} {}", bytes, units[u]);
}

template MemoryEstimate estimate_memory<2>(const Scenario&);
template MemoryEstimate estimate_memory<3>(const Scenario&);

}  // namespace macromd
