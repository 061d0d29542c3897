// A program with one deliberate defect per mode, built only into sanitized builds
// (scripts/sanitize): ctest expects the sanitizer's report of it. Without these a sanitizer
// run that silently lost its instrumentation (a flag dropped from a CMake file) would pass.
//   sanitizer_canary race       two threads write one int unsynchronised (ThreadSanitizer)
//   sanitizer_canary overflow   a heap buffer is read one past its end (AddressSanitizer)
//   sanitizer_canary shift      a shift by more than the width (UndefinedBehaviorSanitizer)
//   sanitizer_canary leak       an allocation is never freed (LeakSanitizer)
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <thread>

namespace {

int shared_counter = 0;

void increment_many_times() {
  for (int i = 0; i < 100000; ++i) ++shared_counter;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: sanitizer_canary race|overflow|shift|leak\n");
    return 2;
  }
  // volatile: the optimiser may not see through the defects and remove them.
  volatile int width = 40;
  if (std::strcmp(argv[1], "race") == 0) {
    std::thread a(increment_many_times), b(increment_many_times);
    a.join();
    b.join();
    std::printf("%d\n", shared_counter);
  } else if (std::strcmp(argv[1], "overflow") == 0) {
    // Through memcpy, which AddressSanitizer checks (a plain load is UBSan's object-size check),
    // (of a length the compiler cannot see, so that it stays a call).
    int* buffer = new int[4]();
    volatile std::size_t length = 4 * sizeof(int);
    int copy[5] = {};
    std::memcpy(copy, buffer + 1, length);
    std::printf("%d\n", copy[0]);
    delete[] buffer;
  } else if (std::strcmp(argv[1], "shift") == 0) {
    volatile int one = 1;
    std::printf("%d\n", one << width);
  } else if (std::strcmp(argv[1], "leak") == 0) {
    int* volatile lost = new int[1000];
    lost[0] = width;
    lost = nullptr;
    std::printf("%p\n", static_cast<void*>(lost));
  } else {
    std::fprintf(stderr, "sanitizer_canary: unknown mode %s\n", argv[1]);
    return 2;
  }
  return 0;
}
