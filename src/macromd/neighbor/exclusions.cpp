#include "macromd/neighbor/exclusions.hpp"

#include <algorithm>
#include <unordered_map>

namespace macromd {

void Exclusions::build(std::span<const Bond> bonds, std::span<const std::int64_t> ids) {
  start_.clear();
  partners_.clear();
  const bool any = std::any_of(bonds.begin(), bonds.end(),
                               [](const Bond& b) { return b.exclude_lj && !b.broken; });
  if (!any) return;
  std::unordered_map<std::int64_t, std::uint32_t> index;
  index.reserve(ids.size());
  for (std::size_t i = 0; i < ids.size(); ++i) index.emplace(ids[i], static_cast<std::uint32_t>(i));

  start_.assign(ids.size() + 1, 0);
  // (owned index, excluded id): each end that is owned here excludes the other, which may be a
  // ghost of a particle another rank owns (or one that has left the box).
  std::vector<std::pair<std::uint32_t, std::int64_t>> entries;
  for (const Bond& b : bonds) {
    if (!b.exclude_lj || b.broken) continue;
    const auto ia = index.find(b.a), ib = index.find(b.b);
    if (ia != index.end()) {
      entries.emplace_back(ia->second, b.b);
      ++start_[ia->second + 1];
    }
    if (ib != index.end()) {
      entries.emplace_back(ib->second, b.a);
      ++start_[ib->second + 1];
    }
  }
  for (std::size_t i = 0; i < ids.size(); ++i) start_[i + 1] += start_[i];
  partners_.resize(start_.back());
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (const auto& [i, partner] : entries) partners_[fill[i]++] = partner;
  for (std::size_t i = 0; i < ids.size(); ++i)
    std::sort(partners_.begin() + start_[i], partners_.begin() + start_[i + 1]);
  if (partners_.empty()) start_.clear();
}

}  // namespace macromd
