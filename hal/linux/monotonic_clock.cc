#include "hal/linux/monotonic_clock.h"

#include <time.h>

namespace tactus::hal {

std::uint64_t MonotonicClock::DoNowNs() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<std::uint64_t>(t.tv_sec) * 1'000'000'000ull +
         static_cast<std::uint64_t>(t.tv_nsec);
}

}  // namespace tactus::hal
