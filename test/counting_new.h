#pragma once
// Counting replacements of the global operator new/delete for the allocation tests. Include in
// exactly one .cc of a test binary: while naokick_test::g_counting is true, every operator new
// adds one to naokick_test::g_news. Not under AddressSanitizer, which owns the allocator
// (NAOKICK_COUNT_ALLOCATIONS is defined when the replacements are active).
#include <atomic>
#include <cstdlib>
#include <new>

namespace naokick_test {
[[maybe_unused]] inline std::atomic<long> g_news{0};
[[maybe_unused]] inline std::atomic<bool> g_counting{false};
}  // namespace naokick_test

#if !defined(__SANITIZE_ADDRESS__)
#define NAOKICK_COUNT_ALLOCATIONS 1
void* operator new(std::size_t n) {
  if (naokick_test::g_counting.load(std::memory_order_relaxed)) naokick_test::g_news.fetch_add(1);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new(std::size_t n, std::align_val_t a) {
  if (naokick_test::g_counting.load(std::memory_order_relaxed)) naokick_test::g_news.fetch_add(1);
  const std::size_t align = static_cast<std::size_t>(a);
  void* p = std::aligned_alloc(align, (n + align - 1) & ~(align - 1));
  if (!p) throw std::bad_alloc();
  return p;
}
void* operator new[](std::size_t n, std::align_val_t a) { return operator new(n, a); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
#endif
