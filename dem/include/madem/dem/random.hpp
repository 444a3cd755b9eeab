#pragma once
// Portable random numbers for protocols: uniform [0, 1) from a 64-bit Mersenne twister with
// our own conversion (std::uniform_real_distribution differs between standard libraries), so a
// seed gives the same packing and the same indentation spots everywhere.
#include <cstdint>
#include <random>

namespace madem::dem {

struct Uniform {
  std::mt19937_64 rng;
  explicit Uniform(std::uint64_t seed) : rng(seed) {}
  double operator()() { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }
};

}  // namespace madem::dem
