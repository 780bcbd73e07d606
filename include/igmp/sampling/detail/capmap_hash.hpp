/// @file capmap_hash.hpp
/// Internal: the hashes the capability map uses — FNV-1a 64 (file checksums, kinematics
/// fingerprints) and SplitMix64 (counter-based random numbers, so that FK sample i of a map build
/// is the same configuration no matter which thread draws it).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>

namespace igmp::detail {

/// SplitMix64 finaliser (Steele, Lea, Flood 2014): a bijective 64-bit mixer.
constexpr std::uint64_t capmap_mix64(std::uint64_t x) noexcept {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

/// A well-mixed 64-bit value for the pair (a, b).
constexpr std::uint64_t capmap_mix64(std::uint64_t a, std::uint64_t b) noexcept {
  return capmap_mix64(capmap_mix64(a) ^ (b + 0x632be59bd9b4e019ull + (a << 6) + (a >> 2)));
}

/// Uniform double in [0, 1) from the 53 high bits of a hash value.
constexpr double capmap_unit_double(std::uint64_t bits) noexcept {
  return static_cast<double>(bits >> 11) * 0x1.0p-53;
}

/// Incremental FNV-1a 64 over bytes.
class Fnv1a64 {
 public:
  static constexpr std::uint64_t kOffsetBasis = 0xcbf29ce484222325ull;
  static constexpr std::uint64_t kPrime = 0x100000001b3ull;

  void update(std::span<const std::byte> bytes) noexcept {
    for (const std::byte b : bytes) {
      state_ ^= static_cast<std::uint64_t>(b);
      state_ *= kPrime;
    }
  }
  /// Feeds the 8 little-endian bytes of `value`.
  void update_u64(std::uint64_t value) noexcept {
    for (int i = 0; i < 8; ++i) {
      state_ ^= (value >> (8 * i)) & 0xffu;
      state_ *= kPrime;
    }
  }
  /// Feeds a double rounded to 1e-9 (so harmless last-bit differences between compilers, e.g. from
  /// fused multiply-add, do not change a fingerprint); non-finite values get fixed sentinels.
  void update_quantized(double value) noexcept {
    if (std::isnan(value)) {
      update_u64(0x7ff8000000000001ull);
    } else if (std::isinf(value)) {
      update_u64(value > 0 ? 0x7ff0000000000001ull : 0xfff0000000000001ull);
    } else if (std::abs(value) > 1e9) {
      std::uint64_t bits;
      std::memcpy(&bits, &value, sizeof bits);
      update_u64(bits);
    } else {
      update_u64(static_cast<std::uint64_t>(std::llround(value * 1e9)));
    }
  }
  [[nodiscard]] std::uint64_t value() const noexcept { return state_; }

 private:
  std::uint64_t state_ = kOffsetBasis;
};

/// FNV-1a 64 of a byte range.
inline std::uint64_t fnv1a64(std::span<const std::byte> bytes) noexcept {
  Fnv1a64 h;
  h.update(bytes);
  return h.value();
}

}  // namespace igmp::detail
