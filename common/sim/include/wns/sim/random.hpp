// Reproducible random streams: run k of a Monte Carlo with base seed S draws
// every quantity of one error source from its own generator seeded from
// (S, k, source), so one run can be reproduced alone and adding a source does
// not shift the others. Normal deviates by Box-Muller on the generator's own
// bits, so results do not depend on the standard library's distributions.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

namespace wns::sim {

enum class Stream : std::uint32_t {
  kBiases = 1,
  kGyro = 2,
  kSteps = 3,
  kClock = 4,
  kMultipath = 5,
  kPseudorange = 6,
  kPhase = 7
};

class Rng {
 public:
  Rng(std::uint64_t seed, std::uint64_t run, Stream stream) {
    std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                      static_cast<std::uint32_t>(run), static_cast<std::uint32_t>(run >> 32),
                      static_cast<std::uint32_t>(stream)};
    engine_.seed(seq);
  }

  /// Uniform in (0, 1), 53 random bits.
  double uniform() { return (static_cast<double>(engine_() >> 11) + 0.5) * (1.0 / 9007199254740992.0); }

  /// Standard normal deviate.
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double r = std::sqrt(-2.0 * std::log(uniform()));
    const double a = 6.283185307179586476925 * uniform();
    spare_ = r * std::sin(a);
    has_spare_ = true;
    return r * std::cos(a);
  }

  double normal(double sigma) { return sigma * normal(); }

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace wns::sim
