// Zero heap allocations per step: malloc and operator new counted while step() runs.
#include <gtest/gtest.h>

#include <cstdlib>
#include <new>
#include <vector>

#include "hyperdog/controller/controller.hpp"
#include "test_params.hpp"

// glibc's real allocator, behind our counting wrappers.
extern "C" void* __libc_malloc(size_t);
extern "C" void* __libc_calloc(size_t, size_t);
extern "C" void* __libc_realloc(void*, size_t);
extern "C" void __libc_free(void*);

namespace {
bool g_counting = false;
long g_allocations = 0;
void count() {
  if (g_counting) ++g_allocations;
}
}  // namespace

extern "C" void* malloc(size_t n) { count(); return __libc_malloc(n); }
extern "C" void* calloc(size_t n, size_t m) { count(); return __libc_calloc(n, m); }
extern "C" void* realloc(void* p, size_t n) { count(); return __libc_realloc(p, n); }
extern "C" void free(void* p) { __libc_free(p); }
void* operator new(size_t n) {
  count();
  if (void* p = __libc_malloc(n)) return p;
  throw std::bad_alloc();
}
void* operator new[](size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { __libc_free(p); }
void operator delete[](void* p) noexcept { __libc_free(p); }
void operator delete(void* p, size_t) noexcept { __libc_free(p); }
void operator delete[](void* p, size_t) noexcept { __libc_free(p); }

namespace hyperdog::controller {
namespace {

// The counter works.
TEST(Alloc, CounterSeesAllocations) {
  g_allocations = 0;
  g_counting = true;
  std::vector<int>* v = new std::vector<int>(100);
  g_counting = false;
  delete v;
  EXPECT_GE(g_allocations, 2);
}

// Every kind of step: inactive, trot, walk, give hand, failsafes, rejected inputs.
TEST(Alloc, StepAllocatesNothing) {
  const ControllerParams p = test::model_params();
  ControllerState s;
  init(p, s);
  ControllerInput in;
  ControllerOutput out;
  in.sensors.imu.valid = true;
  g_allocations = 0;
  long steps = 0;
  const auto run = [&](int ms, bool messages) {
    for (int i = 0; i < ms; ++i) {
      in.gamepad_message = messages && in.time_us % 20000 == 0;
      g_counting = true;
      step(p, s, in, out);
      g_counting = false;
      in.time_us += 1000;
      ++steps;
    }
  };
  const auto tap = [&](int b) {
    in.gamepad.buttons[b] = 1;
    run(20, true);
    in.gamepad.buttons[b] = 0;
    run(400, true);
  };
  run(100, true);
  tap(kButtonStart);
  in.gamepad.axes[kAxisRightY] = 0.5f;
  in.gamepad.axes[kAxisLeftX] = 0.2f;
  for (int gait : {kButtonB, kButtonX, kButtonY, kButtonA}) {
    tap(gait);
    tap(kButtonBack);
    run(3000, true);
    tap(kButtonBack);
    run(1000, true);
  }
  tap(kButtonBack);
  run(3000, false);                        // link hold, then link lost
  in.sensors.servo_current_A[1] = NAN;     // rejected sensors
  in.gamepad.axes[0] = INFINITY;           // rejected gamepad
  run(500, true);
  in.sensors.imu.roll_rad = 1.3f;          // a fall
  run(1000, true);
  EXPECT_EQ(g_allocations, 0) << "over " << steps << " steps";
  EXPECT_GT(steps, 20000);
}

}  // namespace
}  // namespace hyperdog::controller
