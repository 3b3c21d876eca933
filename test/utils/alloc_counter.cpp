// Replaces the global operator new of a test binary to count allocations (alloc_counter.hpp).
// Add this file to the SOURCES of exactly one test binary that needs the counter.
#include "utils/alloc_counter.hpp"

#include <cstdlib>
#include <new>

namespace hfvc::test {
std::atomic<bool> g_count_allocations{false};
std::atomic<std::size_t> g_allocations{0};

int* volatile g_sink = nullptr;
void allocate_for_check() {
  g_sink = new int(1);
  delete g_sink;
}
}  // namespace hfvc::test

namespace {
void* counted(std::size_t size, std::size_t alignment) {
  if (hfvc::test::g_count_allocations.load(std::memory_order_relaxed)) {
    hfvc::test::g_allocations.fetch_add(1, std::memory_order_relaxed);
  }
  void* p = nullptr;
  if (alignment <= alignof(std::max_align_t)) {
    p = std::malloc(size == 0 ? 1 : size);
  } else if (posix_memalign(&p, alignment, size == 0 ? 1 : size) != 0) {
    p = nullptr;
  }
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
}  // namespace

void* operator new(std::size_t size) {
  return counted(size, 0);
}
void* operator new[](std::size_t size) {
  return counted(size, 0);
}
void* operator new(std::size_t size, std::align_val_t a) {
  return counted(size, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t size, std::align_val_t a) {
  return counted(size, static_cast<std::size_t>(a));
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
