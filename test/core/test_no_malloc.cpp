// solve() must not allocate after set-up: Eigen's guard (EIGEN_RUNTIME_NO_MALLOC) aborts on any
// Eigen allocation, and a counting global operator new catches everything else.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "hfvc/io/problem_file.hpp"
#include "hfvc/macros.hpp"
#include "hfvc/solver.hpp"

namespace {
std::atomic<long> g_allocations{0};
int* volatile g_escape = nullptr;  // keeps the compiler from eliding the probe allocation
}  // namespace

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}

namespace {

void expect_no_allocation(const char* name, const hfvc::Settings& settings) {
  const hfvc::Problem p =
      hfvc::io::read_problem_file(std::string(HFVC_PROBLEMS_DIR) + "/" + name + ".json");
  hfvc::Solver solver(p, settings);
  hfvc::Action action = solver.make_action();
  hfvc::Action previous = solver.make_action();
  ASSERT_EQ(solver.solve(p, previous), hfvc::Status::kSolved);
  const long before = g_allocations.load();
  HFVC_EIGEN_MALLOC_NOT_ALLOWED();
  const hfvc::Status first = solver.solve(p, action);
  const hfvc::Status second = solver.solve(p, action, &previous);
  HFVC_EIGEN_MALLOC_ALLOWED();
  EXPECT_EQ(first, hfvc::Status::kSolved);
  EXPECT_EQ(second, hfvc::Status::kSolved);
  EXPECT_EQ(g_allocations.load() - before, 0) << name;
}

TEST(NoMalloc, SolveDoesNotAllocate) {
  hfvc::Settings settings;
  for (const char* name : {"block_tilting_00deg", "bottle_rotation_200mrad"})
    expect_no_allocation(name, settings);
  settings.force_objective = hfvc::ForceObjective::kMaximumMargin;
  settings.velocity_method = hfvc::VelocityMethod::kSampling;
  for (const char* name : {"block_tilting_00deg", "bottle_rotation_200mrad"})
    expect_no_allocation(name, settings);
}

TEST(NoMalloc, TheCounterSeesAllocations) {
  const long before = g_allocations.load();
  g_escape = new int(1);
  delete g_escape;
  EXPECT_EQ(g_allocations.load() - before, 1);
}

}  // namespace
