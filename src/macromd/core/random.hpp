#pragma once
// Counter-based random numbers (Random123 Philox-4x64): a draw is a pure function of
// (seed, purpose, particle id, step), so it does not depend on the order particles are
// visited, the number of threads or the number of MPI ranks.
#include <Random123/philox.h>

#include <Random123/boxmuller.hpp>
#include <Random123/uniform.hpp>
#include <array>
#include <cstdint>

namespace macromd {

// Each use of randomness has its own stream, so adding one never shifts another.
enum class RandomPurpose : std::uint64_t {
  kInitialVelocity = 1,
  kLangevin = 2,
  kRandomPlacement = 3,
  kExplosion = 4,
  kPerturbation = 5,
};

class CounterRandom {
 public:
  explicit CounterRandom(std::uint64_t seed) : key_{{seed, 0x6d6163726f6d64ULL}} {}

  // Four uniform numbers in (0, 1].
  [[nodiscard]] std::array<double, 4> uniform(std::uint64_t id, std::uint64_t step,
                                              RandomPurpose purpose) const {
    const auto r = draw(id, step, purpose);
    return {r123::u01<double>(r[0]), r123::u01<double>(r[1]), r123::u01<double>(r[2]),
            r123::u01<double>(r[3])};
  }

  // Four independent standard normal numbers (Box-Muller on the four words).
  [[nodiscard]] std::array<double, 4> normal(std::uint64_t id, std::uint64_t step,
                                             RandomPurpose purpose) const {
    const auto r = draw(id, step, purpose);
    const auto a = r123::boxmuller(r[0], r[1]);
    const auto b = r123::boxmuller(r[2], r[3]);
    return {a.x, a.y, b.x, b.y};
  }

 private:
  [[nodiscard]] r123::Philox4x64::ctr_type draw(std::uint64_t id, std::uint64_t step,
                                                RandomPurpose purpose) const {
    const r123::Philox4x64::ctr_type counter{{id, step, static_cast<std::uint64_t>(purpose), 0}};
    return r123::Philox4x64{}(counter, key_);
  }

  r123::Philox4x64::key_type key_;
};

}  // namespace macromd
