#include "macromd/observe/tool_ledger.hpp"

#include <fmt/format.h>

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
  members_valid_ = false;
}

template <int D>
void ToolLedger<D>::refresh_members(const System<D>& system) {
  const auto& p = system.particles;
  if (members_valid_ && p.layout_epoch() == members_epoch_) return;
  std::vector<int> account_of(system.groups.size(), -1);
  for (std::size_t a = 0; a < accounts_.size(); ++a) {
    account_of[accounts_[a].group] = static_cast<int>(a);
    members_[a].clear();
  }
  for (std::size_t i = 0; i < p.n_local(); ++i)
    if (const int a = account_of[p.group[i]]; a >= 0)
      members_[a].push_back(static_cast<std::uint32_t>(i));
  members_epoch_ = p.layout_epoch();
  members_valid_ = true;
}

template <int D>
std::vector<typename ToolLedger<D>::GroupForce> ToolLedger<D>::forces_on(
    const System<D>& system, const RankSums& ranks) const {
  // Per account: the D force components and the sum of their magnitudes (the scale of the
  // group's internal forces, which cancel only to round-off).
  constexpr std::size_t kPer = D + 1;
  std::vector<double> sums(kPer * accounts_.size(), 0.0);
  for (std::size_t a = 0; a < accounts_.size(); ++a) {
    Vec<D> f{};
    double scale = 0.0;
    for (const std::uint32_t i : members_[a])
      for (int d = 0; d < D; ++d) {
        f[d] += system.particles.f[d][i];
        scale += std::abs(system.particles.f[d][i]);
      }
    for (int d = 0; d < D; ++d) sums[kPer * a + d] = f[d];
    sums[kPer * a + D] = scale;
  }
  ranks.sum(sums);
  std::vector<GroupForce> out(accounts_.size());
  for (std::size_t a = 0; a < accounts_.size(); ++a) {
    Vec<D> f;
    for (int d = 0; d < D; ++d) f[d] = sums[kPer * a + d];
    const double scale = sums[kPer * a + D];
    // Contact is a net force well above the round-off of the internal forces, not merely a
    // non-zero one.
    out[a] = {f, norm(f) > 1e-9 * scale && norm(f) > 0.0};
  }
  return out;
}

template <int D>
void ToolLedger<D>::start(const System<D>& system, const RankSums& ranks) {
  refresh_members(system);
  const std::vector<GroupForce> forces = forces_on(system, ranks);
  for (std::size_t a = 0; a < accounts_.size(); ++a) {
    accounts_[a].force = forces[a].force;
    accounts_[a].in_contact = forces[a].touched;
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
void ToolLedger<D>::after_forces(const System<D>& system, double dt, const RankSums& ranks) {
  refresh_members(system);
  const std::vector<GroupForce> forces = forces_on(system, ranks);
  for (std::size_t a = 0; a < accounts_.size(); ++a) {
    ToolAccount<D>& acc = accounts_[a];
    const bool touched = forces[a].touched;
    const Vec<D>& force = forces[a].force;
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

template <int D>
void ToolLedger<D>::write_state(StateWriter& out) const {
  out.tag("tool_ledger");
  out.put<std::uint64_t>(accounts_.size());
  for (std::size_t a = 0; a < accounts_.size(); ++a) {
    const ToolAccount<D>& acc = accounts_[a];
    out.put_string(acc.name);
    out.put(acc.force);
    out.put(acc.work);
    out.put(acc.travel);
    out.put(acc.penetration);
    out.put(acc.in_contact);
    out.put(step_velocity_[a]);
  }
}

template <int D>
void ToolLedger<D>::read_state(StateReader& in) {
  in.expect("tool_ledger");
  const auto n = in.get<std::uint64_t>();
  if (n != accounts_.size())
    throw RunError(fmt::format("cannot read the saved state: {} tool accounts saved, {} here", n,
                               accounts_.size()));
  for (std::size_t a = 0; a < accounts_.size(); ++a) {
    ToolAccount<D>& acc = accounts_[a];
    const std::string name = in.get_string();
    if (name != acc.name)
      throw RunError(fmt::format(
          "cannot read the saved state: tool account '{}' saved where '{}' is", name, acc.name));
    acc.force = in.get<Vec<D>>();
    acc.work = in.get<double>();
    acc.travel = in.get<double>();
    acc.penetration = in.get<double>();
    acc.in_contact = in.get<bool>();
    step_velocity_[a] = in.get<Vec<D>>();
  }
}

template class ToolLedger<2>;
template class ToolLedger<3>;

}  // namespace macromd
