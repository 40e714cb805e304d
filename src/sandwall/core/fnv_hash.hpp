// 64-bit FNV-1a over bytes: the state hash of the determinism checks.
#pragma once

#include <cstddef>
#include <cstdint>

namespace sandwall {

inline constexpr std::uint64_t kFnvOffsetBasis = 14695981039346656037ull;

inline void fnv1a_bytes(std::uint64_t& h, const void* data, std::size_t size) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (std::size_t k = 0; k < size; ++k) {
    h ^= bytes[k];
    h *= 1099511628211ull;
  }
}

}  // namespace sandwall
