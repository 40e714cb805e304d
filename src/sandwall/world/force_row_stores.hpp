// ForceRowStores: how the pair pass writes each pair's force and torques.
#pragma once

#include <cstddef>
#include <cstdint>

namespace sandwall {

// How the pair pass stores the force rows (contact_forces.cpp): through the caches,
// or past them (lanes.hpp, stream_rows) — which saves reading each line from memory
// before it is written, and loses where the rows would still be in a cache when the
// gather reads them. Either gives the same bits.
enum class ForceRowStores : std::uint8_t {
  automatic,  // streamed where the rows exceed kStreamedForceRowBytes
  cached,
  streamed,
};

// Force rows above this size are streamed (ForceRowStores::automatic). Measured on
// the generated packings with `sandwall bench --force-rows cached|streamed`
// (docs/engine.md "One step"): streaming gains
// 0.5–7 % at 10⁶ spheres (245 MB of rows) and loses 1–11 % at 10⁵ (24 MB) and in the
// paper-size wall shear box (~18 MB); the limit lies between, not tuned further.
inline constexpr std::size_t kStreamedForceRowBytes = std::size_t{64} << 20;

}  // namespace sandwall
