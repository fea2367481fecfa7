#include "macromd/parallel/gather.hpp"

#include <algorithm>

namespace macromd {
namespace {

template <int D>
struct GatherRecord {
  double x[D], v[D], u[D], f[D];  // u: whole-step velocity
  double pe;
  double virial[kSymComponents<D>];
  std::int32_t image[D];
  std::int64_t id;
  std::int32_t species, group;
};

}  // namespace

template <int D>
void gather_system(const Communicator& comm, const System<D>& local,
                   const NoDeduce<Columns<D>>& velocity, GatheredSystem<D>& out) {
  const Particles<D>& p = local.particles;
  std::vector<GatherRecord<D>> mine(p.n_local());
  const bool with_velocity = velocity[0].size() >= p.n_local();
  for (std::size_t i = 0; i < p.n_local(); ++i) {
    GatherRecord<D>& r = mine[i];
    for (int d = 0; d < D; ++d) {
      r.x[d] = p.x[d][i];
      r.v[d] = p.v[d][i];
      r.u[d] = with_velocity ? velocity[d][i] : 0.0;
      r.f[d] = p.f[d][i];
      r.image[d] = p.image[d][i];
    }
    r.pe = p.pe[i];
    for (int k = 0; k < kSymComponents<D>; ++k) r.virial[k] = p.virial[k][i];
    r.id = p.id[i];
    r.species = p.species[i];
    r.group = p.group[i];
  }
  const auto all = comm.gather(as_bytes_of(mine));
  if (!comm.root()) return;

  std::vector<GatherRecord<D>> records;
  for (const auto& bytes : all) {
    const auto part = records_of<GatherRecord<D>>(bytes);
    records.insert(records.end(), part.begin(), part.end());
  }
  std::sort(records.begin(), records.end(),
            [](const GatherRecord<D>& a, const GatherRecord<D>& b) { return a.id < b.id; });

  System<D>& s = out.system;
  s.box = local.box;
  s.pairs = local.pairs;
  s.groups = local.groups;
  s.bonds = local.bonds;
  s.walls = local.walls;
  s.step = local.step;
  s.time = local.time;
  s.lost = local.lost;
  s.exclusion_changes = local.exclusion_changes;
  s.particles = Particles<D>{};
  for (const GatherRecord<D>& r : records) {
    Vec<D> x, v;
    for (int d = 0; d < D; ++d) {
      x[d] = r.x[d];
      v[d] = r.v[d];
    }
    s.particles.add(x, v, r.species, r.id, r.group);
  }
  const std::size_t n = records.size();
  for (int d = 0; d < D; ++d) out.velocity[d].resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const GatherRecord<D>& r = records[i];
    for (int d = 0; d < D; ++d) {
      s.particles.f[d][i] = r.f[d];
      s.particles.image[d][i] = r.image[d];
      out.velocity[d][i] = r.u[d];
    }
    s.particles.pe[i] = r.pe;
    for (int k = 0; k < kSymComponents<D>; ++k) s.particles.virial[k][i] = r.virial[k];
  }
}

void sum_on_root(const Communicator& comm, std::vector<double>& values) {
  const auto all = comm.gather(as_bytes_of(values));
  if (!comm.root()) return;
  std::fill(values.begin(), values.end(), 0.0);
  for (const auto& bytes : all) {
    const auto part = records_of<double>(bytes);
    for (std::size_t k = 0; k < values.size() && k < part.size(); ++k) values[k] += part[k];
  }
}

template void gather_system<2>(const Communicator&, const System<2>&, const Columns<2>&,
                               GatheredSystem<2>&);
template void gather_system<3>(const Communicator&, const System<3>&, const Columns<3>&,
                               GatheredSystem<3>&);

}  // namespace macromd
