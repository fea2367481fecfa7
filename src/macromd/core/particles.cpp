#include "macromd/core/particles.hpp"

#include <atomic>
#include <cassert>

namespace macromd {
namespace {

// The last sort epoch handed out, process-wide (Particles::layout_epoch).
std::atomic<std::uint64_t> last_epoch{0};

// Appends a ghost's value to a column, growing it by an eighth when full rather than doubling
// it: a column of 1e6 owned particles would otherwise hold room for 2e6 for its 1e4 ghosts.
// `value` by value: it may be an element of the column itself, which the reserve moves.
template <typename T>
void append(std::vector<T>& column, std::type_identity_t<T> value) {
  if (column.size() == column.capacity()) column.reserve(column.size() + column.size() / 8 + 16);
  column.push_back(value);
}

template <typename T>
void permute_column(std::vector<T>& column, std::span<const std::uint32_t> order) {
  // The new column keeps the old one's capacity: room for the ghosts that follow each sort.
  std::vector<T> out;
  out.reserve(column.capacity());
  out.resize(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) out[k] = column[order[k]];
  column.swap(out);
}

template <typename T>
void compact_column(std::vector<T>& column, std::span<const char> remove) {
  std::size_t kept = 0;
  for (std::size_t i = 0; i < remove.size(); ++i)
    if (!remove[i]) column[kept++] = column[i];
  column.resize(kept);
}

}  // namespace

template <int D>
void Particles<D>::add(const Vec<D>& r, const Vec<D>& u, int species_index, std::int64_t global_id,
                       int group_index) {
  assert(n_ghost() == 0);
  for (int d = 0; d < D; ++d) {
    x[d].push_back(r[d]);
    v[d].push_back(u[d]);
    image[d].push_back(0);
  }
  species.push_back(species_index);
  id.push_back(global_id);
  group.push_back(group_index);
  ++n_local_;
  resize_owned_columns();
  new_layout();
}

template <int D>
void Particles<D>::clear_ghosts() {
  for (int d = 0; d < D; ++d) {
    x[d].resize(n_local_);
    v[d].resize(n_local_);
  }
  species.resize(n_local_);
  id.resize(n_local_);
  group.resize(n_local_);
  new_layout();
}

template <int D>
void Particles<D>::add_ghost(std::size_t source, const Vec<D>& shift) {
  for (int d = 0; d < D; ++d) {
    append(x[d], x[d][source] + shift[d]);
    append(v[d], v[d][source]);
  }
  append(species, species[source]);
  append(id, id[source]);
  append(group, group[source]);
  new_layout();
}

template <int D>
void Particles<D>::add_ghost(const Vec<D>& r, const Vec<D>& u, int species_index,
                             std::int64_t global_id, int group_index) {
  for (int d = 0; d < D; ++d) {
    append(x[d], r[d]);
    append(v[d], u[d]);
  }
  append(species, species_index);
  append(id, global_id);
  append(group, group_index);
  new_layout();
}

template <int D>
void Particles<D>::add_far_ghost(const Vec<D>& r) {
  for (int d = 0; d < D; ++d) {
    append(x[d], r[d]);
    append(v[d], 0.0);
  }
  append(species, 0);
  append(id, -1);
  append(group, 0);
  new_layout();
}

template <int D>
void Particles<D>::permute(std::span<const std::uint32_t> order) {
  assert(n_ghost() == 0 && order.size() == n_local_);
  for (int d = 0; d < D; ++d) {
    permute_column(x[d], order);
    permute_column(v[d], order);
    permute_column(image[d], order);
  }
  permute_column(species, order);
  permute_column(id, order);
  permute_column(group, order);
  new_layout();
}

template <int D>
void Particles<D>::remove_flagged(std::span<const char> remove) {
  assert(n_ghost() == 0 && remove.size() == n_local_);
  for (int d = 0; d < D; ++d) {
    compact_column(x[d], remove);
    compact_column(v[d], remove);
    compact_column(image[d], remove);
  }
  compact_column(species, remove);
  compact_column(id, remove);
  compact_column(group, remove);
  n_local_ = id.size();
  resize_owned_columns();
  new_layout();
}

template <int D>
void Particles<D>::write_state(StateWriter& out) const {
  out.tag("particles");
  out.put<std::int32_t>(D);
  const auto owned = [this](const std::vector<double>& column) {
    return std::vector<double>(column.begin(), column.begin() + n_local_);
  };
  for (int d = 0; d < D; ++d) {
    out.put_vector(owned(x[d]));
    out.put_vector(owned(v[d]));
    out.put_vector(owned(f[d]));
  }
  out.put_vector(std::vector<int>(species.begin(), species.begin() + n_local_));
  out.put_vector(std::vector<std::int64_t>(id.begin(), id.begin() + n_local_));
  out.put_vector(std::vector<int>(group.begin(), group.begin() + n_local_));
  for (int d = 0; d < D; ++d) out.put_vector(image[d]);
}

template <int D>
void Particles<D>::read_state(StateReader& in) {
  in.expect("particles");
  if (in.get<std::int32_t>() != D) throw RunError("the saved particles are of another dimension");
  for (int d = 0; d < D; ++d) {
    x[d] = in.get_vector<double>();
    v[d] = in.get_vector<double>();
    f[d] = in.get_vector<double>();
  }
  species = in.get_vector<int>();
  id = in.get_vector<std::int64_t>();
  group = in.get_vector<int>();
  for (int d = 0; d < D; ++d) image[d] = in.get_vector<int>();
  n_local_ = id.size();
  bool consistent = species.size() == n_local_ && group.size() == n_local_;
  for (int d = 0; d < D; ++d)
    consistent = consistent && x[d].size() == n_local_ && v[d].size() == n_local_ &&
                 f[d].size() == n_local_ && image[d].size() == n_local_;
  if (!consistent) throw RunError("the saved particle columns differ in length");
  pe.assign(n_local_, 0.0);
  for (auto& column : virial) column.assign(n_local_, 0.0);
  new_layout();
}

template <int D>
void Particles<D>::new_layout() {
  layout_epoch_ = last_epoch.fetch_add(1, std::memory_order_relaxed) + 1;
}

template <int D>
void Particles<D>::resize_owned_columns() {
  for (int d = 0; d < D; ++d) f[d].resize(n_local_);
  pe.resize(n_local_);
  for (auto& c : virial) c.resize(n_local_);
}

template class Particles<2>;
template class Particles<3>;

}  // namespace macromd
