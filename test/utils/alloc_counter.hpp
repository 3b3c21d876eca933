/// @file
/// @brief Counts calls of the global operator new while a CountAllocations object is alive.
#pragma once

#include <atomic>
#include <cstddef>

namespace hfvc::test {

extern std::atomic<bool> g_count_allocations;
extern std::atomic<std::size_t> g_allocations;

/// Allocates and frees once, out of the optimiser's sight: proves a counter sees allocations.
void allocate_for_check();

/// Counts global allocations for its lifetime (all threads).
class CountAllocations {
 public:
  CountAllocations() {
    g_allocations = 0;
    g_count_allocations = true;
  }
  ~CountAllocations() { g_count_allocations = false; }
  std::size_t count() const { return g_allocations.load(); }
};

}  // namespace hfvc::test
