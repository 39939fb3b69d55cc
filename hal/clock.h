// Monotonic time in nanoseconds: the Linux clock on the host, SysTick on the board, a
// manual clock in tests and the simulation (which runs faster than real time).
#pragma once

#include <cstdint>

namespace tactus::hal {

class Clock {
 public:
  std::uint64_t NowNs() { return DoNowNs(); }

 private:
  virtual std::uint64_t DoNowNs() = 0;

 protected:
  // Not deleted through the interface (nothing is heap-allocated): no virtual destructor,
  // so no deleting destructor pulling operator delete into a firmware image.
  ~Clock() = default;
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
