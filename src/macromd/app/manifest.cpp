#include "macromd/app/manifest.hpp"

#include <fmt/chrono.h>
#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "macromd/core/error.hpp"
#include "macromd/io/atomic_file.hpp"
#include "macromd/version.hpp"

namespace macromd {

std::string manifest_json(const Manifest& m) {
  nlohmann::ordered_json j = {
      {"program", "macromd"},
      {"version", kVersion},
      {"git_commit", kGitCommit},
      {"command_line", m.command_line},
      {"scenario", m.scenario_file},
      {"name", m.name},
      {"dimension", m.dimension},
      {"seed", m.seed},
      {"threads", m.threads},
      {"omp_wait_policy", m.omp_wait_policy},
      {"host", m.host},
      {"start_time", m.start_time},
      {"end_time", m.end_time},
      {"particles", m.particles},
      {"steps", m.steps},
      {"planned_steps", m.planned_steps},
      {"wall_seconds", m.wall_seconds},
      {"atom_steps_per_second", m.atom_steps_per_second},
      {"neighbor_rebuilds", m.neighbor_rebuilds},
      {"lost_particles", m.lost},
      {"status", m.status},
      {"error", m.error},
      {"exit_status", m.exit_status},
      {"thermo", {{"norm", m.thermo_norm}, {"com", m.thermo_com}}},
  };
  if (m.resumed_at_step)
    j["resumed"] = {{"step", *m.resumed_at_step}, {"checkpoint", m.resumed_from}};
  if (m.units) {
    // Every unit in SI, so that a reader converts any reduced column without macromd.
    const UnitSystem& u = *m.units;
    j["units"] = {{"sigma_m", u.sigma},
                  {"epsilon_J", u.epsilon},
                  {"mass_kg", u.mass},
                  {"tau_s", u.time()},
                  {"velocity_m_per_s", u.velocity()},
                  {"force_N", u.force()},
                  {"pressure_Pa", u.pressure()},
                  {"temperature_K", u.temperature()},
                  {"mass_density_kg_per_m3", u.mass_density()}};
    if (u.dimension == 2) j["units"]["thickness_m"] = u.thickness;
  }
  if (m.ranks > 1) {
    j["ranks"] = m.ranks;
    j["processors"] = m.processors;
    if (m.imbalance) {
      j["imbalance"] = *m.imbalance;
      j["balance_every"] = m.balance_every;
      j["balances"] = m.balances;
    }
  }
  if (!m.timings.empty()) {
    nlohmann::ordered_json t = nlohmann::ordered_json::object();
    for (const auto& [phase, seconds] : m.timings) t[phase] = seconds;
    j["timings"] = t;
  }
  return j.dump(2) + "\n";
}

namespace {

// Spaces after the JSON of a run's first manifest (JSON allows trailing whitespace): room that
// the last one can take by overwriting in place when a full disk or a file-size limit refuses
// the atomic rewrite, so that the status is still told.
constexpr std::size_t kReserve = 4096;

bool overwrite_in_place(const std::string& path, const std::string& content) {
  std::FILE* f = std::fopen(path.c_str(), "r+b");
  if (!f) return false;
  bool ok = std::fseek(f, 0, SEEK_END) == 0;
  const long size = ok ? std::ftell(f) : -1;
  ok = ok && size >= 0 && content.size() <= static_cast<std::size_t>(size);
  if (ok) {
    std::string padded = content;
    padded.resize(static_cast<std::size_t>(size) - 1, ' ');
    padded += '\n';
    ok = std::fseek(f, 0, SEEK_SET) == 0 &&
         std::fwrite(padded.data(), 1, padded.size(), f) == padded.size() && std::fflush(f) == 0 &&
         fsync(fileno(f)) == 0;
  }
  return std::fclose(f) == 0 && ok;
}

}  // namespace

void write_manifest(const std::string& path, const Manifest& m) {
  std::string json = manifest_json(m);
  if (m.status == "running") json += std::string(kReserve, ' ') + "\n";
  try {
    write_file_atomically(path, json);
  } catch (const RunError& e) {
    if (m.status == "running" || !overwrite_in_place(path, json)) throw;
    throw RunError(
        fmt::format("{} (the status was written over the first manifest instead)", e.what()));
  }
}

std::string utc_now_iso8601() {
  const auto now = std::chrono::system_clock::now();
  return fmt::format("{:%Y-%m-%dT%H:%M:%SZ}",
                     fmt::gmtime(std::chrono::system_clock::to_time_t(now)));
}

std::string host_name() {
  char buffer[256] = {};
  if (gethostname(buffer, sizeof buffer - 1) != 0) return "unknown";
  return buffer;
}

}  // namespace macromd
