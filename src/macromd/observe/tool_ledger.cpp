#include "macromd/observe/tool_ledger.hpp"

#include <cmath>

namespace macromd {

template <int D>
void ToolLedger<D>::open(const System<D>& system) {
  accounts_.clear();
  for (std::size_t g = 0; g < system.groups.size(); ++g) {
    const Group<D>& group = system.groups[g];
    if (group.motion == Motion::kFree) continue;
    ToolAccount<D> a;
    a.group = static_cast<int>(g);
    a.name = group.name;
    a.kinematic = group.motion == Motion::kKinematic;
    accounts_.push_back(a);
  }
  members_.assign(accounts_.size(), {});
  step_velocity_.assign(accounts_.size(), Vec<D>{});
  members_at_rebuild_ = -1;
}

template <int D>
void ToolLedger<D>::refresh_members(const System<D>& system, std::int64_t rebuilds) {
  const auto& p = system.particles;
  if (rebuilds == members_at_rebuild_ && p.n_local() == members_for_n_) return;
  std::vector<int> account_of(system.groups.size(), -1);
  for (std::size_t a = 0; a < accounts_.size(); ++a) {
    account_of[accounts_[a].group] = static_cast<int>(a);
    members_[a].clear();
  }
  for (std::size_t i = 0; i < p.n_local(); ++i)
    if (const int a = account_of[p.group[i]]; a >= 0)
      members_[a].push_back(static_cast<std::uint32_t>(i));
  members_at_rebuild_ = rebuilds;
  members_for_n_ = p.n_local();
}

template <int D>
Vec<D> ToolLedger<D>::force_on(const System<D>& system, std::size_t account, bool* touched) const {
  Vec<D> f{};
  double scale = 0.0;
  for (const std::uint32_t i : members_[account])
    for (int d = 0; d < D; ++d) {
      f[d] += system.particles.f[d][i];
      scale += std::abs(system.particles.f[d][i]);
    }
  // The group's internal forces cancel only to round-off: contact is a net force well above
  // that, not merely a non-zero one.
  if (touched) *touched = norm(f) > 1e-9 * scale && norm(f) > 0.0;
  return f;
}

template <int D>
void ToolLedger<D>::start(const System<D>& system, std::int64_t rebuilds) {
  refresh_members(system, rebuilds);
  for (std::size_t a = 0; a < accounts_.size(); ++a) {
    bool touched = false;
    accounts_[a].force = force_on(system, a, &touched);
    accounts_[a].in_contact = touched;
  }
}

template <int D>
void ToolLedger<D>::before_step(const System<D>& system) {
  for (std::size_t a = 0; a < accounts_.size(); ++a)
    step_velocity_[a] = accounts_[a].kinematic
                            ? system.groups[accounts_[a].group].velocity_at(system.time)
                            : Vec<D>{};
}

template <int D>
void ToolLedger<D>::after_forces(const System<D>& system, double dt, std::int64_t rebuilds) {
  refresh_members(system, rebuilds);
  for (std::size_t a = 0; a < accounts_.size(); ++a) {
    ToolAccount<D>& acc = accounts_[a];
    bool touched = false;
    const Vec<D> force = force_on(system, a, &touched);
    if (acc.kinematic) {
      const Vec<D>& u = step_velocity_[a];
      acc.work -= 0.5 * dot(acc.force + force, u) * dt;
      const double moved = norm(u) * dt;
      acc.travel += moved;
      if (acc.in_contact) acc.penetration += moved;
    }
    acc.force = force;
    acc.in_contact = acc.in_contact || touched;
  }
}

template class ToolLedger<2>;
template class ToolLedger<3>;

}  // namespace macromd
