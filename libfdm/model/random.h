#pragma once
// Counter-based random numbers (Philox4x32-10 via Random123): a stream is a pure function of
// (key, counter), so a run's draws depend only on its seed, never on thread or rank count.
// Transforms to uniform and normal are our own (std:: distributions differ between libraries).
#include <cstdint>
#include <string_view>

namespace sortie {

struct RngStream {
  std::uint64_t key = 0;      // derived from (campaign seed, run index, stream name)
  std::uint64_t counter = 0;  // advances by one per 128-bit block

  double uniform();  // [0, 1), 53-bit resolution
  double normal();   // standard normal (Box-Muller on two uniforms, no cached spare)
  std::uint64_t next_u64();
};

// Key of a named stream: a hash mix of the seed, the run index and the name (FNV-1a of the name,
// then SplitMix64 finalisation). Stable across platforms and releases. Exactly:
//   key = sm(sm(sm(seed) ^ run_index) ^ fnv1a64(name))
// with sm the SplitMix64 step (add 0x9E3779B97F4A7C15, then the 30/27/31 xor-shift-multiply
// finaliser). Each uniform()/next_u64()/normal() call consumes one Philox block
// (counter += 1): uniform and next_u64 use its first 64 bits, normal all 128.
std::uint64_t stream_key(std::uint64_t seed, std::uint64_t run_index, std::string_view name);

}  // namespace sortie
