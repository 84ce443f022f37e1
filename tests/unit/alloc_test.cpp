// Proves that Planner::plan performs zero heap allocations: global operator new and
// malloc are replaced by counting versions for this test binary.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <memory>
#include <new>

#include "rtplan/default_scene.hpp"
#include "rtplan/planner.hpp"
#include "support/test_paths.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

extern "C" void* __libc_malloc(std::size_t);
extern "C" void* __libc_calloc(std::size_t, std::size_t);
extern "C" void* __libc_realloc(void*, std::size_t);
extern "C" void* malloc(std::size_t n) {
  ++g_allocations;
  return __libc_malloc(n);
}
extern "C" void* calloc(std::size_t n, std::size_t m) {
  ++g_allocations;
  return __libc_calloc(n, m);
}
extern "C" void* realloc(void* p, std::size_t n) {
  ++g_allocations;
  return __libc_realloc(p, n);
}
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = __libc_malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace rtplan {
namespace {

TEST(ZeroAllocation, CounterWorks) {
  const long before = g_allocations.load();
  auto p = std::make_unique<int>(3);
  EXPECT_GT(g_allocations.load(), before);
}

TEST(ZeroAllocation, PlanAllocatesNothing) {
  auto planner = std::make_unique<Planner>();
  auto out = std::make_unique<PlannerOutput>();
  ASSERT_EQ(planner->init(PlannerConfig{}, default_reference_path()), PlanStatus::Ok);
  PlannerInput in = default_planner_input();
  const long before = g_allocations.load();
  for (int cycle = 0; cycle < 20; ++cycle) {
    in.ego.x = 30.0 + cycle;
    EXPECT_TRUE(is_outcome(planner->plan(in, *out)));
  }
  // The fallback and error paths too.
  in.ego.v = NAN;
  planner->plan(in, *out);
  EXPECT_EQ(g_allocations.load(), before);
}

TEST(ZeroAllocation, FallbackAllocatesNothing) {
  auto planner = std::make_unique<Planner>();
  auto out = std::make_unique<PlannerOutput>();
  PlannerConfig config;
  config.sampling = {0.3, 0.3, 1, -3.0, 3.0, 2, 10.0, 20.0, 2};
  ASSERT_EQ(planner->init(config, test::straight_path(300.0)), PlanStatus::Ok);
  PlannerInput in;
  in.ego = {20.0, 0.5, 0.1, 15.0, 0.0, 0.0};
  const long before = g_allocations.load();
  EXPECT_EQ(planner->plan(in, *out), PlanStatus::Fallback);
  EXPECT_EQ(g_allocations.load(), before);
}

}  // namespace
}  // namespace rtplan
