#pragma once
// A force term adds its forces (and, on tally steps, its per-particle energy and virial) to the
// owned particles. One virtual call per term per step: the per-pair work inside is inlined.
#include <memory>
#include <string_view>
#include <vector>

#include "macromd/core/system.hpp"
#include "macromd/core/term_energy.hpp"
#include "macromd/neighbor/neighbor_list.hpp"

namespace macromd {

template <int D>
class ForceTerm {
 public:
  virtual ~ForceTerm() = default;
  [[nodiscard]] virtual std::string_view name() const = 0;
  // Adds to system.particles.f; when `tally` also to .pe (energy owned by each particle) and
  // .virial (sum over its pairs of r_ij (x) f_ij / 2, energy units). Positions are read-only.
  virtual void compute(System<D>& system, const NeighborList<D>& neighbors, bool tally) const = 0;
};

// The model's list of force terms, applied in order after zeroing the forces.
template <int D>
class ForceField {
 public:
  void add(std::unique_ptr<ForceTerm<D>> term) { terms_.push_back(std::move(term)); }
  void compute(System<D>& system, const NeighborList<D>& neighbors, bool tally) const;
  [[nodiscard]] const std::vector<std::unique_ptr<ForceTerm<D>>>& terms() const { return terms_; }
  // Where tally steps record each term's energy (shared with the thermo log); none: not kept.
  void record_term_energies(std::shared_ptr<TermEnergies> out) { term_energies_ = std::move(out); }
  [[nodiscard]] TermEnergies* term_energies() const { return term_energies_.get(); }

 private:
  std::vector<std::unique_ptr<ForceTerm<D>>> terms_;
  std::shared_ptr<TermEnergies> term_energies_;
};

}  // namespace macromd
