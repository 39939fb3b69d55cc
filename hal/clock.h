// Monotonic time in nanoseconds: the Linux clock on the host, SysTick on the board, a
// manual clock in tests and the simulation (which runs faster than real time).
#pragma once

#include <cstdint>

namespace tactus::hal {

class Clock {
 public:
  virtual ~Clock() = default;
  std::uint64_t NowNs() { return DoNowNs(); }

 private:
  virtual std::uint64_t DoNowNs() = 0;
};

// Time that moves only when told: simulations and tests.
class ManualClock final : public Clock {
 public:
  void Advance(std::uint64_t ns) { now_ns_ += ns; }

 private:
  std::uint64_t DoNowNs() override { return now_ns_; }
  std::uint64_t now_ns_ = 0;
};

}  // namespace tactus::hal
