#pragma once
// A seeded random source whose sequence is fixed by this file alone (std::*_distribution
// differ between standard libraries), so sampled fixtures are the same everywhere.
#include <cstdint>

namespace mlslice {

class Random {
 public:
  explicit Random(std::uint64_t seed);
  std::uint64_t next_u64();  // xoshiro256**
  double uniform();          // [0, 1)
  double uniform(double lo, double hi);
  double normal();  // standard normal (Marsaglia polar method)

 private:
  std::uint64_t s_[4];
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace mlslice
