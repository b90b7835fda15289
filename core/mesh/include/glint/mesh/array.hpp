#pragma once
// The flat arrays of the core (per vertex, per face, per edge). Large ones are mapped in 2 MiB
// transparent huge pages where the kernel offers them: the first touch of fresh memory costs
// about 3–5 s per GiB in 4 KiB pages on the machines Glint is built on, and far less in huge
// pages, which makes loading and per-pose work on million-triangle meshes markedly faster.
// Small arrays use the ordinary allocator.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>
#include <sys/mman.h>
#include <vector>

namespace glint {

template <typename T>
struct HugePageAllocator {
  using value_type = T;
  static constexpr std::size_t kHugePage = std::size_t{2} << 20;
#if defined(__SANITIZE_ADDRESS__)
  // AddressSanitizer checks only what the ordinary allocator hands out.
  static constexpr std::size_t kThreshold = std::size_t(-1);
#else
  static constexpr std::size_t kThreshold = std::size_t{1} << 20;  // below: ordinary allocation
#endif

  HugePageAllocator() = default;
  template <typename U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (n > std::size_t(-1) / sizeof(T)) throw std::bad_alloc();
    if (bytes < kThreshold) return std::allocator<T>().allocate(n);
    // Map a huge page more than needed and trim, so the block starts on a huge-page boundary.
    const std::size_t length = round_up(bytes);
    void* raw = ::mmap(nullptr, length + kHugePage, PROT_READ | PROT_WRITE,
                       MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (raw == MAP_FAILED) throw std::bad_alloc();
    auto* start = static_cast<std::uint8_t*>(raw);
    const std::size_t head =
        (kHugePage - reinterpret_cast<std::uintptr_t>(start) % kHugePage) % kHugePage;
    if (head > 0) ::munmap(start, head);
    if (kHugePage - head > 0) ::munmap(start + head + length, kHugePage - head);
    ::madvise(start + head, length, MADV_HUGEPAGE);  // advice only: fine if refused
    return reinterpret_cast<T*>(start + head);
  }

  void deallocate(T* p, std::size_t n) noexcept {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kThreshold) {
      std::allocator<T>().deallocate(p, n);
      return;
    }
    ::munmap(p, round_up(bytes));
  }

  template <typename U>
  bool operator==(const HugePageAllocator<U>&) const noexcept {
    return true;
  }

 private:
  static std::size_t round_up(std::size_t bytes) {
    return (bytes + kHugePage - 1) / kHugePage * kHugePage;
  }
};

template <typename T>
using Array = std::vector<T, HugePageAllocator<T>>;

}  // namespace glint
