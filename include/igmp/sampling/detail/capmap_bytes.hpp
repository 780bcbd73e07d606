/// @file capmap_bytes.hpp
/// Internal: little-endian byte writer and bounds-checked reader for the capability-map file.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <vector>

#include "igmp/core/error.hpp"

namespace igmp::detail {

/// Appends fixed-width little-endian values to a byte vector (independent of the host's order).
class CapmapWriter {
 public:
  explicit CapmapWriter(std::vector<std::byte>& out) : out_(out) {}
  void u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out_.push_back(static_cast<std::byte>((v >> (8 * i)) & 0xffu));
  }
  void u64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) out_.push_back(static_cast<std::byte>((v >> (8 * i)) & 0xffu));
  }
  void f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }
  void bytes(std::span<const std::byte> b) { out_.insert(out_.end(), b.begin(), b.end()); }

 private:
  std::vector<std::byte>& out_;
};

/// Reads little-endian values from a byte span; every read is bounds-checked and a read past the
/// end throws FileFormatError(kTruncated), so no input can cause an out-of-bounds access.
class CapmapReader {
 public:
  explicit CapmapReader(std::span<const std::byte> in) : in_(in) {}
  std::uint32_t u32() {
    need(4);
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i)
      v |= static_cast<std::uint32_t>(std::to_integer<std::uint8_t>(in_[pos_ + i])) << (8 * i);
    pos_ += 4;
    return v;
  }
  std::uint64_t u64() {
    need(8);
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i)
      v |= static_cast<std::uint64_t>(std::to_integer<std::uint8_t>(in_[pos_ + i])) << (8 * i);
    pos_ += 8;
    return v;
  }
  double f64() { return std::bit_cast<double>(u64()); }
  [[nodiscard]] std::size_t position() const noexcept { return pos_; }
  [[nodiscard]] std::size_t remaining() const noexcept { return in_.size() - pos_; }

 private:
  void need(std::size_t n) const {
    if (in_.size() - pos_ < n)
      throw FileFormatError(FileFormatError::Reason::kTruncated,
                            "capability map file is truncated (need " + std::to_string(n) +
                                " bytes at offset " + std::to_string(pos_) + ", file has " +
                                std::to_string(in_.size()) + ")");
  }
  std::span<const std::byte> in_;
  std::size_t pos_ = 0;
};

}  // namespace igmp::detail
