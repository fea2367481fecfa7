#include "macromd/observe/fragments.hpp"

#include <algorithm>
#include <numeric>

namespace macromd {
namespace {

// Union-find with path halving; roots are the lowest index of their set, which makes the
// labelling below a single forward pass.
class DisjointSets {
 public:
  explicit DisjointSets(std::size_t n) : parent_(n) {
    std::iota(parent_.begin(), parent_.end(), std::uint32_t{0});
  }
  std::uint32_t root(std::uint32_t i) {
    while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
    return i;
  }
  void join(std::uint32_t a, std::uint32_t b) {
    a = root(a);
    b = root(b);
    if (a == b) return;
    if (a < b) std::swap(a, b);
    parent_[a] = b;
  }

 private:
  std::vector<std::uint32_t> parent_;
};

}  // namespace

std::vector<std::uint32_t> fragment_labels(const ContactList& contacts) {
  const std::size_t n = contacts.size();
  DisjointSets sets(n);
  for (std::size_t i = 0; i < n; ++i)
    for (const std::uint32_t j : contacts.of(i)) sets.join(static_cast<std::uint32_t>(i), j);
  constexpr std::uint32_t kNone = ~std::uint32_t{0};
  std::vector<std::uint32_t> label_of_root(n, kNone), label(n);
  std::uint32_t next = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t r = sets.root(static_cast<std::uint32_t>(i));
    if (label_of_root[r] == kNone) label_of_root[r] = next++;
    label[i] = label_of_root[r];
  }
  return label;
}

FragmentCount count_fragments(const ContactList& contacts) {
  const std::vector<std::uint32_t> label = fragment_labels(contacts);
  FragmentCount out;
  std::vector<std::int64_t> sizes;
  for (const std::uint32_t l : label) {
    if (l >= sizes.size()) sizes.resize(l + 1, 0);
    ++sizes[l];
  }
  out.fragments = static_cast<std::int64_t>(sizes.size());
  out.largest = sizes.empty() ? 0 : *std::max_element(sizes.begin(), sizes.end());
  return out;
}

}  // namespace macromd
