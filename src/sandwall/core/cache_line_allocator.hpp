// CacheLineAllocator: a std::allocator whose blocks start on a cache line (64 bytes),
// so that a run of kLanes rows of Vec3 at a lane-block boundary fills whole lines —
// what a store that bypasses the caches (lanes.hpp, stream_rows) needs.
#pragma once

#include <cstddef>
#include <new>
#include <vector>

namespace sandwall {

inline constexpr std::size_t kCacheLine = 64;  // bytes

template <class T>
struct CacheLineAllocator {
  using value_type = T;
  CacheLineAllocator() = default;
  template <class U>
  CacheLineAllocator(const CacheLineAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) { return static_cast<T*>(::operator new (n * sizeof(T), std::align_val_t{kCacheLine})); }
  void deallocate(T* p, std::size_t) noexcept { ::operator delete (p, std::align_val_t{kCacheLine}); }
  template <class U>
  bool operator==(const CacheLineAllocator<U>&) const noexcept {
    return true;
  }
};

template <class T>
using CacheLineVector = std::vector<T, CacheLineAllocator<T>>;

}  // namespace sandwall
