#include "macromd/observe/damage.hpp"

#include <algorithm>

namespace macromd {

template <int D>
void DamageTracker<D>::update(const System<D>& system) {
  const Particles<D>& p = system.particles;
  const std::size_t n = p.n_local();
  contacts_ = find_contacts(system, factor_);
  step_ = system.step;

  // Partner ids of each particle now, sorted, so that initial and current rows intersect by a
  // merge.
  std::vector<std::int64_t> ids;
  const auto current_ids = [&](std::size_t i) {
    ids.clear();
    for (const std::uint32_t j : contacts_.of(i)) ids.push_back(p.id[j]);
    std::sort(ids.begin(), ids.end());
  };

  if (!recorded_) {
    for (std::size_t i = 0; i < n; ++i) {
      current_ids(i);
      initial_row_.emplace(p.id[i], initial_start_.size() - 1);
      initial_ids_.insert(initial_ids_.end(), ids.begin(), ids.end());
      initial_start_.push_back(initial_ids_.size());
    }
    recorded_ = true;
  }

  coordination_.assign(n, 0.0);
  damage_.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    coordination_[i] = contacts_.count(i);
    const auto row = initial_row_.find(p.id[i]);
    if (row == initial_row_.end()) continue;  // a particle that was not there at the start
    const auto first =
        initial_ids_.begin() + static_cast<std::ptrdiff_t>(initial_start_[row->second]);
    const auto last =
        initial_ids_.begin() + static_cast<std::ptrdiff_t>(initial_start_[row->second + 1]);
    const auto initial = static_cast<std::size_t>(last - first);
    if (initial == 0) continue;
    current_ids(i);
    std::size_t kept = 0;
    auto a = first;
    auto b = ids.begin();
    while (a != last && b != ids.end()) {
      if (*a < *b) {
        ++a;
      } else if (*b < *a) {
        ++b;
      } else {
        ++kept, ++a, ++b;
      }
    }
    damage_[i] = 1.0 - static_cast<double>(kept) / static_cast<double>(initial);
  }
  if (count_fragments_) fragments_ = count_fragments(contacts_);
}

template <int D>
void DamageTracker<D>::write_state(StateWriter& out) const {
  out.tag("damage");
  out.put(step_);
  out.put(recorded_);
  // Rows in id order, so that the bytes do not depend on the hash map's order.
  std::vector<std::pair<std::int64_t, std::size_t>> rows(initial_row_.begin(), initial_row_.end());
  std::sort(rows.begin(), rows.end());
  out.put<std::uint64_t>(rows.size());
  for (const auto& [id, row] : rows) {
    out.put(id);
    out.put<std::uint64_t>(initial_start_[row + 1] - initial_start_[row]);
    for (std::size_t k = initial_start_[row]; k < initial_start_[row + 1]; ++k)
      out.put(initial_ids_[k]);
  }
}

template <int D>
void DamageTracker<D>::read_state(StateReader& in) {
  in.expect("damage");
  step_ = in.get<std::int64_t>();
  recorded_ = in.get<bool>();
  initial_row_.clear();
  initial_start_.assign(1, 0);
  initial_ids_.clear();
  const auto n = in.get<std::uint64_t>();
  for (std::uint64_t r = 0; r < n; ++r) {
    const auto id = in.get<std::int64_t>();
    const auto count = in.get<std::uint64_t>();
    initial_row_.emplace(id, initial_start_.size() - 1);
    for (std::uint64_t k = 0; k < count; ++k) initial_ids_.push_back(in.get<std::int64_t>());
    initial_start_.push_back(initial_ids_.size());
  }
  contacts_ = {};
  coordination_.clear();
  damage_.clear();
  fragments_ = {};
}

template class DamageTracker<2>;
template class DamageTracker<3>;

}  // namespace macromd
