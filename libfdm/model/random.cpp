#include "libfdm/model/random.h"

#include <Random123/philox.h>

#include <array>
#include <cmath>

namespace sortie {

namespace {

// One Philox4x32-10 block: counter (64 bits, upper 64 zero) under a 64-bit key.
std::array<std::uint32_t, 4> block(std::uint64_t key, std::uint64_t counter) {
  r123::Philox4x32 gen;
  r123::Philox4x32::ctr_type c = {
      {static_cast<std::uint32_t>(counter), static_cast<std::uint32_t>(counter >> 32), 0u, 0u}};
  r123::Philox4x32::key_type k = {
      {static_cast<std::uint32_t>(key), static_cast<std::uint32_t>(key >> 32)}};
  auto r = gen(c, k);
  return {r[0], r[1], r[2], r[3]};
}

std::uint64_t join(std::uint32_t lo, std::uint32_t hi) {
  return (static_cast<std::uint64_t>(hi) << 32) | lo;
}

// Top 53 bits of a 64-bit word as a double in [0, 1).
double unit53(std::uint64_t x) { return static_cast<double>(x >> 11) * 0x1.0p-53; }

std::uint64_t splitmix64(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace

std::uint64_t RngStream::next_u64() {
  auto r = block(key, counter++);
  return join(r[0], r[1]);
}

double RngStream::uniform() { return unit53(next_u64()); }

// Both uniforms come from one block, so a normal draw advances the counter by exactly one.
double RngStream::normal() {
  auto r = block(key, counter++);
  double u1 = 1.0 - unit53(join(r[0], r[1]));  // (0, 1]: log is finite
  double u2 = unit53(join(r[2], r[3]));
  constexpr double kTwoPi = 6.283185307179586476925286766559;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
}

std::uint64_t stream_key(std::uint64_t seed, std::uint64_t run_index, std::string_view name) {
  std::uint64_t h = 0xcbf29ce484222325ull;  // FNV-1a 64 offset basis
  for (unsigned char ch : name) {
    h ^= ch;
    h *= 0x100000001b3ull;  // FNV-1a 64 prime
  }
  return splitmix64(splitmix64(splitmix64(seed) ^ run_index) ^ h);
}

}  // namespace sortie
