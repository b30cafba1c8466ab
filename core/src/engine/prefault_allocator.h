// An allocator for the engines' whole-grid arrays: blocks of 64 KiB and more
// come from mmap with MAP_POPULATE, so the kernel maps every page in one call
// instead of one page fault per 4 KiB on first touch. On the development VM
// a fault costs 12-35 us; the first search on a 512x512 map touched ~400
// pages of fresh arrays, several milliseconds that dwarfed a JPS search.
#pragma once

#include <sys/mman.h>

#include <atomic>
#include <cstddef>
#include <memory>
#include <new>
#include <vector>

namespace replan::search {

// Bytes currently mapped by PrefaultAllocator (replan/memory_stats.h).
inline std::atomic<size_t>& mappedBytes() {
  static std::atomic<size_t> bytes{0};
  return bytes;
}

template <class T>
struct PrefaultAllocator {
  using value_type = T;
  static constexpr size_t kMapBytes = size_t{1} << 16;

  PrefaultAllocator() = default;
  template <class U>
  PrefaultAllocator(const PrefaultAllocator<U>&) {}

  T* allocate(size_t n) {
    const size_t bytes = n * sizeof(T);
    if (bytes < kMapBytes) return std::allocator<T>().allocate(n);
    void* p = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_POPULATE, -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();
    mappedBytes() += bytes;
    return static_cast<T*>(p);
  }
  void deallocate(T* p, size_t n) {
    const size_t bytes = n * sizeof(T);
    if (bytes < kMapBytes) return std::allocator<T>().deallocate(p, n);
    munmap(p, bytes);
    mappedBytes() -= bytes;
  }
  template <class U>
  bool operator==(const PrefaultAllocator<U>&) const { return true; }
};

template <class T>
using GridVector = std::vector<T, PrefaultAllocator<T>>;

}  // namespace replan::search
