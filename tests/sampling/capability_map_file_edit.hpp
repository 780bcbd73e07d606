// Deliberate edits of serialized capability maps for the file-format tests: little-endian field
// writes at a byte offset (layout in capability_map_io.hpp), and re-sealing both checksums so an
// edit reaches the payload checks instead of the checksum check.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "igmp/sampling/capability_map_io.hpp"
#include "igmp/sampling/detail/capmap_hash.hpp"

namespace igmp::test {

using CapabilityMapBytes = std::vector<std::byte>;

inline void put_u32(CapabilityMapBytes& b, std::size_t offset, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) b[offset + i] = static_cast<std::byte>((v >> (8 * i)) & 0xffu);
}
inline void put_u64(CapabilityMapBytes& b, std::size_t offset, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) b[offset + i] = static_cast<std::byte>((v >> (8 * i)) & 0xffu);
}

/// Recomputes the header and the file checksum, as a (buggy) writer would have produced them.
inline void reseal(CapabilityMapBytes& b) {
  constexpr std::size_t header = igmp::detail::kCapmapHeaderChecksumOffset;
  put_u64(b, header, igmp::detail::fnv1a64(std::span<const std::byte>(b.data(), header)));
  put_u64(b, b.size() - 8,
          igmp::detail::fnv1a64(std::span<const std::byte>(b.data(), b.size() - 8)));
}

}  // namespace igmp::test
