#include "macromd/core/system_state.hpp"

#include <fmt/format.h>

namespace macromd {
namespace {

void require_count(std::uint64_t saved, std::size_t here, const char* what) {
  if (saved != here)
    throw RunError(fmt::format("the saved state has {} {}, the scenario {}", saved, what, here));
}

}  // namespace

template <int D>
void write_system_state(StateWriter& out, const System<D>& system) {
  out.tag("system");
  out.put(system.step);
  out.put(system.time);
  out.put(system.lost);
  out.put(system.exclusion_changes);
  out.put<std::uint64_t>(system.groups.size());
  for (const Group<D>& g : system.groups) out.put<char>(g.moving);
  out.put<std::uint64_t>(system.walls.size());
  for (const Wall& w : system.walls) {
    out.put(w.position);
    out.put(w.force);
    out.put(w.work);
    out.put(w.step_velocity);
    out.put(w.force_before);
    out.put(w.impulse);
    out.put<char>(w.moving);
  }
  std::vector<char> broken;
  broken.reserve(system.bonds.size());
  for (const Bond& b : system.bonds) broken.push_back(b.broken);
  out.put_vector(broken);
  system.particles.write_state(out);
}

template <int D>
void read_system_state(StateReader& in, System<D>& system) {
  in.expect("system");
  system.step = in.get<std::int64_t>();
  system.time = in.get<double>();
  system.lost = in.get<std::int64_t>();
  system.exclusion_changes = in.get<std::int64_t>();
  require_count(in.get<std::uint64_t>(), system.groups.size(), "groups");
  for (Group<D>& g : system.groups) g.moving = in.get<char>() != 0;
  require_count(in.get<std::uint64_t>(), system.walls.size(), "walls");
  for (Wall& w : system.walls) {
    w.position = in.get<double>();
    w.force = in.get<double>();
    w.work = in.get<double>();
    w.step_velocity = in.get<double>();
    w.force_before = in.get<double>();
    w.impulse = in.get<double>();
    w.moving = in.get<char>() != 0;
  }
  const std::vector<char> broken = in.get_vector<char>();
  require_count(broken.size(), system.bonds.size(), "bonds");
  for (std::size_t k = 0; k < broken.size(); ++k) system.bonds[k].broken = broken[k] != 0;
  system.particles.read_state(in);
  for (const int g : system.particles.group)
    if (g < 0 || g >= static_cast<int>(system.groups.size()))
      throw RunError(fmt::format("a saved particle has group {}, beyond the scenario's {}", g,
                                 system.groups.size()));
  for (const int s : system.particles.species)
    if (s < 0 || s >= system.pairs.size())
      throw RunError(fmt::format("a saved particle has species {}, beyond the scenario's {}", s,
                                 system.pairs.size()));
}

template void write_system_state<2>(StateWriter&, const System<2>&);
template void write_system_state<3>(StateWriter&, const System<3>&);
template void read_system_state<2>(StateReader&, System<2>&);
template void read_system_state<3>(StateReader&, System<3>&);

}  // namespace macromd
