#include "macromd/app/system_frame.hpp"

#include <fmt/format.h>

#include <cctype>

namespace macromd {
namespace {

// Atom lines are split at whitespace (extended XYZ), so a name keeps its words joined by '_'.
std::string one_word(std::string name) {
  for (char& c : name)
    if (std::isspace(static_cast<unsigned char>(c))) c = '_';
  return name.empty() ? "_" : name;
}

template <int D>
XyzFrame frame_of(const System<D>& system, std::int64_t step, double time,
                  const std::array<std::vector<double>, D>& x,
                  const std::array<std::vector<double>, D>& v, const std::vector<std::int64_t>& ids,
                  const std::vector<int>& species_of, const std::vector<int>& group_of,
                  std::size_t n) {
  XyzFrame frame;
  frame.n = n;
  frame.has_lattice = true;
  for (int d = 0; d < 3; ++d) {
    frame.lattice[4 * d] = d < D ? system.box.length(d) : 1.0;
    frame.pbc[d] = d < D && system.box.periodic(d);
  }
  std::string origin;
  for (int d = 0; d < 3; ++d)
    origin += fmt::format("{}{}", d ? " " : "", d < D ? system.box.lo[d] : 0.0);
  frame.info["Origin"] = origin;  // the writer quotes it (it holds spaces)
  frame.info["Time"] = fmt::format("{}", time);
  frame.info["Step"] = fmt::format("{}", step);

  XyzColumn species{"species", 'S', 1, {}, {}, {}};
  XyzColumn pos{"pos", 'R', 3, {}, {}, {}};
  XyzColumn velo{"velo", 'R', 3, {}, {}, {}};
  XyzColumn id{"id", 'I', 1, {}, {}, {}};
  XyzColumn body{"body", 'S', 1, {}, {}, {}};
  for (std::size_t i = 0; i < n; ++i) {
    species.text.push_back(one_word(system.pairs.species()[species_of[i]].name));
    for (int d = 0; d < 3; ++d) {
      pos.real.push_back(d < D ? x[d][i] : 0.0);
      velo.real.push_back(d < D ? v[d][i] : 0.0);
    }
    id.integer.push_back(ids[i]);
    body.text.push_back(one_word(system.groups[group_of[i]].name));
  }
  frame.columns = {species, pos, velo, id, body};
  return frame;
}

}  // namespace

template <int D>
XyzFrame system_frame(const System<D>& system) {
  const Particles<D>& p = system.particles;
  return frame_of<D>(system, system.step, system.time, p.x, p.v, p.id, p.species, p.group,
                     p.n_local());
}

template <int D>
XyzFrame last_good_frame(const System<D>& system, const LastGoodState<D>& good) {
  XyzFrame frame = frame_of<D>(system, good.step, good.time, good.positions(), good.v, good.id,
                               good.species, good.group, good.id.size());
  frame.info["Velocity"] = "half_step";
  return frame;
}

template XyzFrame system_frame<2>(const System<2>&);
template XyzFrame system_frame<3>(const System<3>&);
template XyzFrame last_good_frame<2>(const System<2>&, const LastGoodState<2>&);
template XyzFrame last_good_frame<3>(const System<3>&, const LastGoodState<3>&);

}  // namespace macromd
