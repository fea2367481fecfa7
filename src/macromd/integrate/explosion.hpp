#pragma once
// An explosion: a one-shot deposit of kinetic energy E in the free particles inside a region,
// at the first whole step at or after a given time (the engine applies it, engine/simulation).
//   radial   dv_i = alpha (r_i - c): outward, in proportion to the distance from the centre c;
//   thermal  dv_i = beta w_i, w_i = xi_i / sqrt(m_i) with xi_i standard normal numbers from the
//            counter-based generator (seed, particle id, step, kExplosion), minus their
//            mass-weighted mean, so that the net momentum the blast adds is zero.
// The scale is chosen so that the kinetic energy rises by exactly E, the existing velocities
// included: with A = sum m |w|^2 and B = sum m v . w (w = r - c for radial),
//   K' - K = B s + A s^2 / 2 = E   =>   s = 2E / (B + sqrt(B^2 + 2 A E)),
// the positive root, written in the form that does not cancel when B > 0.
//
// Leap-frog carries v(n-1/2), but the kinetic energy is that of the whole-step velocity
// v(n) = v(n-1/2) + F(n) dt / 2m. The blast changes velocities and not positions, so F(n) stays
// and adding the same dv to v(n-1/2) adds it to v(n): the scale is computed from v(n), and the
// kinetic energy observers see at step n is exactly E higher.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "macromd/core/particles.hpp"
#include "macromd/core/system.hpp"
#include "macromd/integrate/step_operation.hpp"

namespace macromd {

template <int D>
class Shape;  // scene/shape.hpp; declared only, so that the engine's users do not see scene/

enum class ExplosionMode { kRadial, kThermal };

template <int D>
struct Explosion {
  std::string name;
  double time = 0.0;
  std::shared_ptr<const Shape<D>> region;
  Vec<D> center{};
  double energy = 0.0;
  ExplosionMode mode = ExplosionMode::kRadial;
  int index = 0;  // which explosion of the run: separates the random streams of two blasts
};

// Free particles inside the region, in index order.
template <int D>
[[nodiscard]] std::vector<std::size_t> explosion_members(const System<D>& system,
                                                         const Explosion<D>& blast);

// Applies the blast to the system's half-step velocities, given the whole-step velocities
// `whole` of the owned particles. Returns how many particles it moved (on every rank); throws
// RunError when the region holds no particle that can take the energy. On several ranks each
// rank moves the members it owns, with the sums A, B (and the thermal mode's mean) totalled by
// `ranks`, so that every rank uses the same scale; the random numbers are keyed by id.
template <int D>
std::size_t explode(System<D>& system, const Explosion<D>& blast, const NoDeduce<Columns<D>>& whole,
                    std::uint64_t seed, const RankSums& ranks = kOneRank);

// The run's explosions as a step operation: each is applied once, at the end of the first whole
// step whose time is not before its own (before observers of that step look), including step 0.
template <int D>
class Explosions final : public StepOperation<D> {
 public:
  explicit Explosions(std::vector<Explosion<D>> blasts) : pending_(std::move(blasts)) {}

  [[nodiscard]] std::string_view name() const override { return "explosions"; }
  [[nodiscard]] unsigned hooks() const override { return kEndOfStep; }
  void end_of_step(System<D>& system, const StepContext<D>& context) override;
  // The state is which explosions are still to come (by Explosion::index).
  void write_state(StateWriter& out) const override;
  void read_state(StateReader& in) override;

  [[nodiscard]] const std::vector<Explosion<D>>& pending() const { return pending_; }

 private:
  std::vector<Explosion<D>> pending_;  // not yet applied
  Columns<D> whole_;                   // scratch: whole-step velocities
};

}  // namespace macromd
