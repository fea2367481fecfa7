#include "macromd/io/trajectory_columns.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <utility>

#include "macromd/core/error.hpp"

namespace macromd {
namespace {

struct NamedQuantity {
  std::string_view name;
  TrajectoryQuantity quantity;
};

constexpr std::array<NamedQuantity, 12> kQuantities = {{
    {"id", TrajectoryQuantity::kId},
    {"species", TrajectoryQuantity::kSpecies},
    {"group", TrajectoryQuantity::kGroup},
    {"position", TrajectoryQuantity::kPosition},
    {"velocity", TrajectoryQuantity::kVelocity},
    {"force", TrajectoryQuantity::kForce},
    {"kinetic_energy", TrajectoryQuantity::kKineticEnergy},
    {"potential_energy", TrajectoryQuantity::kPotentialEnergy},
    {"speed", TrajectoryQuantity::kSpeed},
    {"virial", TrajectoryQuantity::kVirial},
    {"coordination", TrajectoryQuantity::kCoordination},
    {"damage", TrajectoryQuantity::kDamage},
}};

[[nodiscard]] std::string known_names() {
  std::string out;
  for (const NamedQuantity& q : kQuantities)
    out += fmt::format("{}{}", out.empty() ? "" : ", ", q.name);
  return out;
}

}  // namespace

std::string_view column_name(TrajectoryQuantity q) {
  for (const NamedQuantity& n : kQuantities)
    if (n.quantity == q) return n.name;
  return "?";
}

template <int D>
int column_width(TrajectoryQuantity q) {
  switch (q) {
    case TrajectoryQuantity::kPosition:
    case TrajectoryQuantity::kVelocity:
    case TrajectoryQuantity::kForce:
      return D;
    case TrajectoryQuantity::kVirial:
      return kSymComponents<D>;
    default:
      return 1;
  }
}

bool is_integer_column(TrajectoryQuantity q) {
  return q == TrajectoryQuantity::kId || q == TrajectoryQuantity::kSpecies ||
         q == TrajectoryQuantity::kGroup;
}

bool needs_state(TrajectoryQuantity q) {
  return q == TrajectoryQuantity::kVelocity || q == TrajectoryQuantity::kKineticEnergy ||
         q == TrajectoryQuantity::kPotentialEnergy || q == TrajectoryQuantity::kSpeed ||
         q == TrajectoryQuantity::kVirial;
}

bool needs_state(std::span<const TrajectoryQuantity> quantities) {
  return std::any_of(quantities.begin(), quantities.end(),
                     [](TrajectoryQuantity q) { return needs_state(q); });
}

bool needs_contacts(TrajectoryQuantity q) {
  return q == TrajectoryQuantity::kCoordination || q == TrajectoryQuantity::kDamage;
}

bool needs_contacts(std::span<const TrajectoryQuantity> quantities) {
  return std::any_of(quantities.begin(), quantities.end(),
                     [](TrajectoryQuantity q) { return needs_contacts(q); });
}

std::vector<TrajectoryQuantity> parse_trajectory_columns(const std::vector<std::string>& names,
                                                         const Origin& origin) {
  std::vector<TrajectoryQuantity> out;
  for (const std::string& name : names) {
    const auto it = std::find_if(kQuantities.begin(), kQuantities.end(),
                                 [&](const NamedQuantity& q) { return q.name == name; });
    if (it == kQuantities.end())
      throw InputError(fmt::format("'{}' is not a trajectory column", name), origin.of("columns"),
                       fmt::format("available columns: {}", known_names()));
    if (std::find(out.begin(), out.end(), it->quantity) != out.end())
      throw InputError(fmt::format("trajectory column '{}' is listed twice", name),
                       origin.of("columns"));
    out.push_back(it->quantity);
  }
  return out;
}

std::vector<TrajectoryQuantity> with_required(std::vector<TrajectoryQuantity> first,
                                              std::span<const TrajectoryQuantity> rest) {
  for (const TrajectoryQuantity q : rest)
    if (std::find(first.begin(), first.end(), q) == first.end()) first.push_back(q);
  return first;
}

template <int D>
std::vector<double> three_components(const ColumnValues& column) {
  if constexpr (D == 3) {
    return column.real;
  } else {
    const std::size_t n = column.real.size() / 2;
    std::vector<double> out;
    out.reserve(3 * n);
    for (std::size_t k = 0; k < n; ++k)
      out.insert(out.end(), {column.real[2 * k], column.real[2 * k + 1], 0.0});
    return out;
  }
}

template <int D>
const ColumnValues* TrajectoryFrame<D>::find(TrajectoryQuantity q) const {
  for (const ColumnValues& c : columns)
    if (c.quantity == q) return &c;
  return nullptr;
}

template <int D>
TrajectoryFrame<D> gather_frame(const System<D>& system, const StepInfo<D>& info,
                                std::span<const TrajectoryQuantity> quantities) {
  const Particles<D>& p = system.particles;
  TrajectoryFrame<D> frame;
  frame.step = system.step;
  frame.time = system.time;
  frame.box = system.box;
  frame.n = p.n_local();
  for (const Species& s : system.pairs.species()) {
    frame.species_names.push_back(s.name);
    frame.species_masses.push_back(s.mass);
  }
  for (const Group<D>& g : system.groups) frame.group_names.push_back(g.name);

  std::vector<std::size_t> order(frame.n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return p.id[a] < p.id[b]; });

  // Only valid on tallied steps; a writer that asks for no such quantity never reads it.
  const std::array<std::vector<double>, D>* velocity = info.velocity;
  if (needs_state(quantities)) {
    bool complete = velocity != nullptr;
    for (int d = 0; d < D && complete; ++d) complete = (*velocity)[d].size() == frame.n;
    if (!complete)
      throw std::logic_error("trajectory: whole-step velocities missing on a tallied step");
  }
  // Contacts are found by the engine on due steps when a run tracks them.
  const DamageTracker<D>* damage = info.damage;
  if (needs_contacts(quantities) && (damage == nullptr || damage->step() != system.step))
    throw std::logic_error("trajectory: coordination or damage asked for, but not tracked");
  const auto vel = [&](int d, std::size_t i) { return (*velocity)[d][i]; };
  const auto speed2 = [&](std::size_t i) {
    double s = 0.0;
    for (int d = 0; d < D; ++d) s += vel(d, i) * vel(d, i);
    return s;
  };

  for (const TrajectoryQuantity q : quantities) {
    ColumnValues& c = frame.columns.emplace_back();
    c.quantity = q;
    c.width = column_width<D>(q);
    if (is_integer_column(q)) {
      c.integer.reserve(frame.n);
      for (const std::size_t i : order) {
        switch (q) {
          case TrajectoryQuantity::kId:
            c.integer.push_back(p.id[i]);
            break;
          case TrajectoryQuantity::kSpecies:
            c.integer.push_back(p.species[i]);
            break;
          default:
            c.integer.push_back(p.group[i]);
            break;
        }
      }
      continue;
    }
    c.real.reserve(frame.n * static_cast<std::size_t>(c.width));
    for (const std::size_t i : order) {
      switch (q) {
        case TrajectoryQuantity::kPosition:
          for (int d = 0; d < D; ++d) c.real.push_back(p.x[d][i]);
          break;
        case TrajectoryQuantity::kVelocity:
          for (int d = 0; d < D; ++d) c.real.push_back(vel(d, i));
          break;
        case TrajectoryQuantity::kForce:
          for (int d = 0; d < D; ++d) c.real.push_back(p.f[d][i]);
          break;
        case TrajectoryQuantity::kKineticEnergy:
          c.real.push_back(0.5 * system.pairs.mass(p.species[i]) * speed2(i));
          break;
        case TrajectoryQuantity::kPotentialEnergy:
          c.real.push_back(p.pe[i]);
          break;
        case TrajectoryQuantity::kSpeed:
          c.real.push_back(std::sqrt(speed2(i)));
          break;
        case TrajectoryQuantity::kCoordination:
          c.real.push_back(damage->coordination()[i]);
          break;
        case TrajectoryQuantity::kDamage:
          c.real.push_back(damage->damage()[i]);
          break;
        default:  // virial
          for (int k = 0; k < kSymComponents<D>; ++k) c.real.push_back(p.virial[k][i]);
          break;
      }
    }
  }
  return frame;
}

template int column_width<2>(TrajectoryQuantity);
template int column_width<3>(TrajectoryQuantity);
template std::vector<double> three_components<2>(const ColumnValues&);
template std::vector<double> three_components<3>(const ColumnValues&);
template struct TrajectoryFrame<2>;
template struct TrajectoryFrame<3>;
template TrajectoryFrame<2> gather_frame(const System<2>&, const StepInfo<2>&,
                                         std::span<const TrajectoryQuantity>);
template TrajectoryFrame<3> gather_frame(const System<3>&, const StepInfo<3>&,
                                         std::span<const TrajectoryQuantity>);

}  // namespace macromd
