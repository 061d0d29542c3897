// advance() allocates no memory once running: this executable replaces malloc and its kin
// (glibc's own entry points remain available as __libc_*) and counts the calls made while a
// test says so. The allocations of SUNDIALS' C code are counted as well as C++'s new.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdlib>

#include "lwr/integrator/integrator.h"
#include "test_helpers.h"
#include "test_systems.h"

extern "C" {
void* __libc_malloc(size_t size);
void* __libc_calloc(size_t count, size_t size);
void* __libc_realloc(void* pointer, size_t size);
void* __libc_memalign(size_t alignment, size_t size);
void __libc_free(void* pointer);
}

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
void count() {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

extern "C" {
void* malloc(size_t size) {
  count();
  return __libc_malloc(size);
}
void* calloc(size_t count_, size_t size) {
  count();
  return __libc_calloc(count_, size);
}
void* realloc(void* pointer, size_t size) {
  count();
  return __libc_realloc(pointer, size);
}
void* aligned_alloc(size_t alignment, size_t size) {
  count();
  return __libc_memalign(alignment, size);
}
void* memalign(size_t alignment, size_t size) {
  count();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** pointer, size_t alignment, size_t size) {
  count();
  *pointer = __libc_memalign(alignment, size);
  return *pointer == nullptr ? 12 /* ENOMEM */ : 0;
}
void free(void* pointer) { __libc_free(pointer); }
}

namespace lwr::integrator {
namespace {

using testing::PendulumChain;
using testing::settings_for;

/// Allocations made by `work`.
template <typename Work>
long allocations_of(Work&& work) {
  allocations = 0;
  counting = true;
  work();
  counting = false;
  return allocations.load();
}

TEST(AllocationCounter, SeesAllocations) {
  // The counter itself must work, or the test below proves nothing.
  // Through volatile pointers, which the compiler may not elide as it may a new-expression.
  void* (*volatile allocate)(size_t) = std::malloc;
  void* (*volatile allocate_new)(size_t) = ::operator new;
  const long counted = allocations_of([&] {
    std::free(allocate(64));
    ::operator delete(allocate_new(16));
  });
  EXPECT_EQ(counted, 2);
  // And it sees SUNDIALS' C code, linked statically: creating a solver allocates.
  testing::ExponentialDecay decay(1.0);
  const long by_construction = allocations_of([&] {
    Integrator integrator(decay, Settings{}, 0.0, Eigen::VectorXd::Ones(1));
  });
  EXPECT_GT(by_construction, 10);
}

class Allocation : public ::testing::TestWithParam<Method> {};

// Everything is allocated by the constructor, the first advance included. The pendulum chain
// with walls and inputs that jump every step, so that the code paths of restarts, stiff
// phases and step rejections are all taken, with both restart policies.
TEST_P(Allocation, AdvanceAllocatesNothing) {
  for (Restart restart : {Restart::every_advance, Restart::on_input_change}) {
    Settings settings = settings_for(GetParam(), 1e-7);
    settings.restart = restart;
    PendulumChain chain(1e6, 1e4);
    Eigen::VectorXd x0 = Eigen::VectorXd::Zero(14);
    x0.head(7).setConstant(0.45);
    Integrator integrator(chain, settings, 0.0, x0);
    Snapshot snapshot = integrator.save();  // sized here, reused below
    long k = 0;
    const long counted = allocations_of([&] {
      for (; k < 300; ++k) {
        for (int i = 0; i < 7; ++i) chain.u[i] = 80.0 * std::sin(0.37 * k + i);
        if (k % 3 == 0) integrator.notify_input_change();
        if (k == 150) integrator.save(snapshot);
        if (k == 200) integrator.restore(snapshot);
        if (!integrator.advance(static_cast<double>(k + 1) * 1e-3).ok()) break;
      }
    });
    EXPECT_EQ(k, 300) << "an advance failed";
    EXPECT_EQ(counted, 0) << method_name(GetParam())
                          << (restart == Restart::every_advance ? " every_advance" : " on_input_change");
  }
}

INSTANTIATE_TEST_SUITE_P(Methods, Allocation, ::testing::ValuesIn(kAllMethods),
                         testing::method_test_name);

}  // namespace
}  // namespace lwr::integrator
