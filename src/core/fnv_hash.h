// SPDX-License-Identifier: MIT
/// @file FNV-1a, 64 bits: the hash that identifies the raw data a calibration or a frame came
/// from (not for security).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

namespace hx {

class Fnv1a64 {
 public:
  void add(const void* data, std::size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) hash_ = (hash_ ^ bytes[i]) * kPrime;
  }
  std::uint64_t value() const { return hash_; }
  /// Sixteen hex digits, as the calibration files write it.
  std::string hex() const {
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash_));
    return text;
  }

 private:
  static constexpr std::uint64_t kPrime = 1099511628211ull;
  std::uint64_t hash_ = 14695981039346656037ull;
};

}  // namespace hx
