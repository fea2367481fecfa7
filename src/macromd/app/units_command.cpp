// `macromd units`: what a scenario's reduced units are in SI ([units], docs/units.md): the
// derivation from the material when there is one, the table of units, the time step and the
// run's length, the velocities of moving bodies, and the paper's scaling with the number of
// particles (section 5: tool velocity proportional to N^(1/D)).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "macromd/app/commands.hpp"
#include "macromd/app/scenario_loading.hpp"
#include "macromd/setup/build_model.hpp"
#include "macromd/setup/scenario_units.hpp"

namespace macromd {
namespace {

std::string vector_text(const std::vector<double>& v, double scale, int digits) {
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i)
    out += fmt::format("{}{:.{}g}", i ? ", " : "", v[i] * scale, digits);
  return out + "]";
}

double norm(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x * x;
  return std::sqrt(s);
}

void print_derivation(const UnitsReport& r, int dim) {
  const UnitSystem& u = r.units;
  const LatticeElasticity& c = r.crystal;
  const char* lattice = dim == 2 ? "hex" : "fcc";
  fmt::print("derived from body '{}' (species {}, {} lattice):\n", r.body, r.species, lattice);
  if (r.body_extent > 0)
    fmt::print("  size          {} along x = {:.6g} sigma  ->  sigma = {}\n",
               format_si(r.body_extent * u.sigma, "m"), r.body_extent, format_si(u.sigma, "m"));
  fmt::print("  spacing       {:.6g} sigma = {}\n", r.body_spacing, format_si(r.spacing_si, "m"));
  const double strain = r.body_spacing / r.zero_pressure_spacing - 1.0;
  if (std::abs(strain) > 0.01)
    fmt::print(
        "  note          the body is filled {:.1f}% {} than the crystal at rest ({:.6g} sigma): "
        "it starts under {}\n",
        std::abs(strain) * 100, strain > 0 ? "wider" : "closer", r.zero_pressure_spacing,
        strain > 0 ? "tension" : "compression");
  if (dim == 2) fmt::print("  thickness     {} (out of the plane)\n", format_si(u.thickness, "m"));
  fmt::print("  particle      {}: {} of material at {}\n", format_si(r.particle_mass_si, "kg"),
             format_si(r.volume_si, "m^3"), format_si(r.density_si, "kg/m^3"));
  fmt::print(
      "  crystal       at rest at spacing {:.6g} sigma, {} neighbours within the cutoff: C11 = "
      "{:.6g}, C12 = {:.6g}, {} = {:.6g} epsilon/sigma^{}\n",
      c.spacing, c.neighbors, c.c11, c.c12, dim == 2 ? "C66" : "C44", c.c44, dim);
  fmt::print(
      "                sound speed {:.6g} sigma/tau, Young's modulus {:.6g} epsilon/sigma^{}\n",
      c.sound_speed(), c.youngs_modulus(), dim);
  fmt::print(
      "  matched       {} {} = {:.6g} in reduced units  ->  epsilon = {}\n", r.matched,
      r.matched == "sound speed" ? format_si(r.matched_si, "m/s") : format_si(r.matched_si, "Pa"),
      r.matched_reduced, format_si(u.epsilon, "J"));
}

int units_of(const Scenario& scenario, const std::vector<double>& sizes) {
  const int dim = scenario.simulation.dimension;
  const std::optional<UnitsReport> report = scenario_units(scenario);
  // Building the particles also checks the scenario as `check` would.
  const std::size_t particles = with_dimension(
      scenario, [&]<int D>() { return build_model<D>(scenario).system.particles.n_local(); });
  const double dt = scenario.simulation.timestep;
  const std::int64_t steps = scenario.total_steps();
  fmt::print("scenario {} ('{}'): {}D, {} particles\n", scenario.file, scenario.simulation.name,
             dim, particles);

  if (!report) {
    fmt::print("no [units] section: every value is in reduced units (docs/units.md)\n");
  } else {
    const UnitSystem& u = report->units;
    if (report->derived) print_derivation(*report, dim);
    const std::string h = dim == 2 ? " h" : "";
    const std::string per_volume = dim == 2 ? "sigma^2 h" : "sigma^3";
    fmt::print("units:\n");
    fmt::print("  {:<14} {:<20} {}\n", "length", "sigma", format_si(u.sigma, "m"));
    fmt::print("  {:<14} {:<20} {}\n", "energy", "epsilon", format_si(u.epsilon, "J"));
    fmt::print("  {:<14} {:<20} {}\n", "mass", "m", format_si(u.mass, "kg"));
    fmt::print("  {:<14} {:<20} {}\n", "time", "tau = sigma/v_T", format_si(u.time(), "s"));
    fmt::print("  {:<14} {:<20} {}\n", "velocity", "v_T = sqrt(eps/m)",
               format_si(u.velocity(), "m/s"));
    fmt::print("  {:<14} {:<20} {}\n", "force", "epsilon/sigma", format_si(u.force(), "N"));
    fmt::print("  {:<14} {:<20} {}\n", "pressure", "epsilon/" + per_volume,
               format_si(u.pressure(), "Pa"));
    fmt::print("  {:<14} {:<20} {}\n", "temperature", "epsilon/k_B",
               format_si(u.temperature(), "K"));
    fmt::print("  {:<14} {:<20} {}\n", "density", "m/" + per_volume,
               format_si(u.mass_density(), "kg/m^3"));
    if (dim == 2)
      fmt::print("  (h = {}, the thickness a 2D particle stands for)\n",
                 format_si(u.thickness, "m"));
  }

  const double tau = report ? report->units.time() : 0.0;
  const auto si_time = [&](double t) {
    return report ? fmt::format(" = {}", format_si(t * tau, "s")) : std::string();
  };
  fmt::print("time step       {:.6g} tau{}\n", dt, si_time(dt));
  fmt::print("run             {} steps = {:.6g} tau{}\n", steps, steps * dt, si_time(steps * dt));
  for (const StageSection& s : scenario.stages)
    fmt::print("  stage {:<12} {} steps = {:.6g} tau{}\n", s.name, s.steps, s.steps * dt,
               si_time(s.steps * dt));
  if (report) fmt::print("steps per ms    {:.6g}\n", 1e-3 / (dt * tau));

  // Moving bodies: tools at their prescribed velocity, free bodies at their initial one.
  double fastest = 0.0;
  bool any_moving = false;
  for (const BodySection& b : scenario.bodies) {
    if (b.role == "fixed" || norm(b.velocity) == 0.0) continue;
    if (!any_moving) fmt::print("velocities:\n");
    any_moving = true;
    fastest = std::max(fastest, norm(b.velocity));
    const std::string si =
        report ? fmt::format(" = {} m/s (speed {})",
                             vector_text(b.velocity, report->units.velocity(), 6),
                             format_si(norm(b.velocity) * report->units.velocity(), "m/s"))
               : "";
    fmt::print("  {:<14} {:<5} {} sigma/tau{}\n", b.name, b.role, vector_text(b.velocity, 1.0, 6),
               si);
  }

  // The paper's scaling (section 5): K times the particles means every side K^(1/D) longer.
  std::vector<double> ns = sizes;
  if (ns.empty()) {
    const double n = static_cast<double>(particles);
    ns = {n / 4.0, n, 4.0 * n, 16.0 * n};
  }
  fmt::print("sizes: K times the particles makes every side K^(1/{}) longer\n", dim);
  fmt::print(
      "  paper's rule (Fig. 2): the same reduced material, tool or projectile speed ~ N^(1/{}):\n"
      "    the process takes as many steps at every size; each size is another physical system\n",
      dim);
  if (report)
    fmt::print(
        "  the same object and material in SI: sigma and tau ~ N^(-1/{}), the same reduced\n"
        "    speed, more steps for the same real time (steps: this run's length at that size)\n",
        dim);
  fmt::print("  {:>12} {:>9} {:>14}", "particles", "side x", "speed");
  if (report) fmt::print(" {:>12} {:>12} {:>14}", "sigma", "tau", "steps (same s)");
  fmt::print("\n");
  for (double n : ns) {
    const double k = std::pow(n / static_cast<double>(particles), 1.0 / dim);
    const std::string tool = any_moving ? fmt::format("{:.6g}", fastest * k) : "-";
    fmt::print("  {:>12.0f} {:>9.4g} {:>14}", n, k, tool);
    if (report)
      fmt::print(" {:>12} {:>12} {:>14.0f}", format_si(report->units.sigma / k, "m"),
                 format_si(tau / k, "s"), std::round(static_cast<double>(steps) * k));
    fmt::print("\n");
  }
  return 0;
}

}  // namespace

int units_command(const CommonOptions& options, const std::vector<double>& sizes) {
  return units_of(load_with_overrides(options), sizes);
}

}  // namespace macromd
