#pragma once
// Reproducible noise: one random stream per noisy component, derived from (run seed,
// component id), so adding a sensor never changes another sensor's noise. Bit-identical
// on every platform: splitmix64 to derive, xoshiro256** to draw, Marsaglia's polar method
// for normal deviates (std::normal_distribution differs between standard libraries).

#include <array>
#include <cstdint>
#include <string_view>

namespace hyperdog::sim {

/// splitmix64 (Steele, Lea, Flood 2014): advances `state` and returns the next output.
inline constexpr uint64_t splitmix64_next(uint64_t& state) {
  state += 0x9E3779B97F4A7C15ull;
  uint64_t z = state;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/// Stable 64-bit id of a component name and index (FNV-1a over the name, then the index
/// mixed in), e.g. component_id("servo_current", 5).
inline constexpr uint64_t component_id(std::string_view name, uint64_t index = 0) {
  uint64_t h = 0xCBF29CE484222325ull;
  for (const char ch : name) {
    h ^= static_cast<uint8_t>(ch);
    h *= 0x100000001B3ull;
  }
  uint64_t mix = h ^ index;
  return splitmix64_next(mix);
}

/// One stream: xoshiro256** state plus the spare normal deviate of the polar method.
struct RngStream {
  std::array<uint64_t, 4> s{};  // xoshiro256** state, never all zero
  double spare_normal = 0;      // second deviate of the last polar pair
  bool has_spare = false;
};

/// The stream of component `id` in the run with `seed`.
inline constexpr RngStream make_rng_stream(uint64_t seed, uint64_t id) {
  // key = mix(mix(seed) ^ id): distinct ids give distinct keys within a run
  uint64_t seed_state = seed;
  uint64_t state = splitmix64_next(seed_state) ^ id;
  state = splitmix64_next(state);
  RngStream r;
  for (uint64_t& word : r.s) word = splitmix64_next(state);
  return r;
}

/// xoshiro256** (Blackman, Vigna 2018): the next 64 random bits.
inline constexpr uint64_t rng_next_u64(RngStream& r) {
  const auto rotl = [](uint64_t x, int k) { return (x << k) | (x >> (64 - k)); };
  const uint64_t result = rotl(r.s[1] * 5, 7) * 9;
  const uint64_t t = r.s[1] << 17;
  r.s[2] ^= r.s[0];
  r.s[3] ^= r.s[1];
  r.s[1] ^= r.s[2];
  r.s[0] ^= r.s[3];
  r.s[2] ^= t;
  r.s[3] = rotl(r.s[3], 45);
  return result;
}

/// Uniform in [0, 1), 53 random bits.
inline constexpr double rng_uniform(RngStream& r) {
  return static_cast<double>(rng_next_u64(r) >> 11) * 0x1.0p-53;
}

/// Standard normal deviate N(0, 1) (Marsaglia polar method; uses std::log and std::sqrt).
double rng_normal(RngStream& r);

}  // namespace hyperdog::sim
