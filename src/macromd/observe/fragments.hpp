#pragma once
// Fragments: the connected clusters of the contact graph (observe/contacts.hpp), found by
// union-find. A slab is one fragment; a slab cut in two is two; a particle with no contact is a
// fragment of its own. What a user of the penetration and explosion runs asks first: into how
// many pieces did it break, and how big is the largest?
#include <cstdint>
#include <vector>

#include "macromd/observe/contacts.hpp"

namespace macromd {

struct FragmentCount {
  std::int64_t fragments = 0;  // connected clusters (0 for no particles)
  std::int64_t largest = 0;    // particles in the largest one
};

// The cluster of each particle of the contact list, numbered 0, 1, ... in order of each
// cluster's lowest index, so the labels do not depend on how the search ran.
[[nodiscard]] std::vector<std::uint32_t> fragment_labels(const ContactList& contacts);

[[nodiscard]] FragmentCount count_fragments(const ContactList& contacts);

}  // namespace macromd
