// CLOCK_MONOTONIC on Linux.
#pragma once

#include "hal/clock.h"

namespace tactus::hal {

class MonotonicClock final : public Clock {
 private:
  std::uint64_t DoNowNs() override;
};

}  // namespace tactus::hal
