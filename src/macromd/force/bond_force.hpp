#pragma once
// Harmonic springs with dashpots between bonded particles (the sheet and parachute of paper
// section 5; core/bond.hpp holds one bond). With r = r_a - r_b to the nearest copy of b,
// r = |r|, u = r / r, k the stiffness and c the damping:
//   F_a = -k (r - r0) u - c ((v_a - v_b) . u) u = -F_b,    E = 1/2 k (r - r0)^2,
// F in epsilon / sigma, E in epsilon; energy and virial r (x) F_a split half to each partner,
// as for a pair. The dashpot only dissipates (no energy). Velocities are leap-frog's half-step
// v(n - 1/2), stored when F(n) is computed: the dashpot lags by half a step, first order in dt
// (see force/drag.hpp).
//
// Breaking: a bond whose strain (r - r0) / r0 exceeds its break_strain when F(n) is computed is
// marked broken and exerts nothing at step n or later. Each bond is decided from positions
// alone by the one thread that evaluates it, so the same bonds break at the same step for any
// number of threads.
//
// Pair exclusion: the partners of a bond with exclude_lj are left out of the neighbour list
// (neighbor/exclusions.hpp), so they feel only the spring and this term adds nothing for them.
// In the step a bond breaks, this term adds the pair interaction of the two partners (the
// nearest copy, the model's potential, force/potentials.hpp's PairEvaluator) that the list
// left out, and bumps System::exclusion_changes so that the list takes the pair back in from
// the next step: the pair interacts from the step the bond breaks, as it would have if it had
// never been excluded.
//
// Periodic boxes: the partner is the nearest of its copies (owned or ghost, domain/periodic_halo),
// so a bond may cross a periodic face if it is shorter than the ghost layer (cutoff + skin) and
// than half the box; a bond found longer at a rebuild stops the run (RunError).
//
// Several MPI ranks: a rank evaluates every bond with an end it owns, reaching the other end
// through its ghosts (a ghost from a neighbouring rank carries its source's id, position and
// velocity), and adds the result to the ends it owns only. A bond across a rank border is thus
// evaluated on both sides, from the same numbers in the same way (up to the round-off of a
// periodic shift), each side applying its half of F_a = -F_b; each side decides its breaking,
// and the engine shares broken flags over the ranks (parallel/rank_bonds) before the list is
// rebuilt and before observers look. A bond's partner must then be within the ghost layer
// (cutoff + skin) of a sub-domain border, as across a periodic face.
//
// Indices change at every neighbour-list rebuild; whenever they have (a new sort epoch,
// Particles::layout_epoch) the term maps ids to indices, finds each bond's partner copies, and
// lays the bonds out in the order of their first particle, with their parameters beside them,
// so that a step walks memory in the particles' cell order (mutable caches: a term serves one
// simulation, whose steps run one after the other). Parameters and broken flags of
// System::bonds are read at that refresh: change them before a run, not in the middle of one.
#include <array>
#include <cstdint>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "macromd/core/species.hpp"
#include "macromd/force/force_term.hpp"
#include "macromd/force/potentials.hpp"

namespace macromd {

template <int D>
class BondForce final : public ForceTerm<D> {
 public:
  // Springs only: the model has no pair term, and a breaking bond gives nothing back.
  BondForce() = default;
  // The model's pair term is made from `pairs`: a bond with exclude_lj that breaks gives its
  // partners their pair interaction in the step it breaks.
  explicit BondForce(const PairTable& pairs);

  [[nodiscard]] std::string_view name() const override { return "bonds"; }
  void compute(System<D>& system, const NeighborList<D>& neighbors, bool tally) const override;

 private:
  static constexpr int kSym = kSymComponents<D>;

  void refresh(const System<D>& system, const NeighborList<D>& neighbors) const;
  template <bool kTally>
  void evaluate(System<D>& system) const;

  template <bool kTally>
  void give_back_pair_terms(System<D>& system) const;

  std::optional<PairEvaluator> pair_;

  // Caches, valid for one layout of the particles (the sort epoch they were made at).
  mutable std::uint64_t key_epoch_ = 0;
  mutable std::size_t key_bonds_ = 0;
  // Per slot (the unbroken bonds with an owned end and the other present, ordered by the index
  // of the owned end), as columns for a vectorised pass: the bond in System::bonds, the
  // index of a (owned, or on several ranks the ghost copy of a nearest to an owned b), of b for
  // its velocity (owned, or that ghost), the copy of b nearest to a (b itself or one of its
  // ghosts), the bond's parameters and state (excluded_: the bond excludes its pair from the
  // neighbour list).
  mutable std::vector<std::uint32_t> bond_, a_, b_, b_copy_;
  mutable std::vector<double> rest_length_, stiffness_, damping_;
  mutable std::vector<double> max_stretch_;  // break_strain * rest_length (infinite: never)
  mutable std::vector<std::uint8_t> excluded_, broken_, broke_;
  // Per owned particle, its slots as 2 * slot + (1 if it is the bond's b), in bond order.
  mutable std::vector<std::uint32_t> row_start_, row_;
  // Scratch of a refresh, kept for its capacity; index_a_ holds per bond the index of a, then
  // the bond's slot.
  mutable std::vector<std::uint32_t> index_a_, ghost_start_, ghosts_, fill_;
  // Per bond, where its a and the copy of b nearest to a are; ghosts of particles other ranks
  // own, as (id, index) sorted by id.
  mutable std::vector<std::uint32_t> at_a_, at_b_;
  mutable std::vector<std::pair<std::int64_t, std::uint32_t>> foreign_;
  // Per slot, the force on a, the energy and the virial of the last evaluation.
  mutable std::array<std::vector<double>, D> force_;
  mutable std::vector<double> energy_;
  mutable std::array<std::vector<double>, kSym> virial_;
};

}  // namespace macromd
