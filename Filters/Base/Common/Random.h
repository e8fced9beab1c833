// A small deterministic random generator (SplitMix64): the same seed gives the same numbers on every
// machine, which generated test polycubes and plane jitter need.
#pragma once

#include <cstdint>

namespace polycube
{

struct SplitMix64
{
  uint64_t state;
  uint64_t Next()
  {
    uint64_t z = (this->state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  double Uniform() { return static_cast<double>(this->Next() >> 11) * (1.0 / 9007199254740992.0); } // [0,1)
  // An integer in [low, high].
  int Between(int low, int high) { return low + static_cast<int>(this->Next() % static_cast<uint64_t>(high - low + 1)); }
};

} // namespace polycube
