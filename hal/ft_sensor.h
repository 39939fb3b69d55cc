// A wrist force/torque sensor, as the control core sees it: one raw wrench per read, in
// the sensor frame, with the device's status. Drivers (ATI Net CAN OEM), the simulated
// sensor and test fakes implement it. Public non-virtual call, private virtual step
// (the Pigweed pattern), injected through constructors.
#pragma once

#include <cstdint>

#include "common/math.h"
#include "common/status.h"

namespace tactus::hal {

struct FtSample {
  std::uint64_t timestamp_ns = 0;
  Wrench raw;                       // N and N*m, sensor frame, before bias or gravity removal
  std::uint16_t device_status = 0;  // the device's own status word (0: no fault)
  // Status bits the device reports that are not faults but an operator must hear of
  // (hal::kFtNotice*); the sample is good.
  std::uint16_t device_notice = 0;
};

inline constexpr std::uint16_t kFtNoticeWatchdogReset = 1;  // the device reset by its watchdog
inline constexpr std::uint16_t kFtNoticeInvalidConfig = 2;  // its configuration is invalid

class FtSensor {
 public:
  // kOk with a sample, or the reason there is none (kBusy: not yet; kNotFinite: garbage).
  [[nodiscard]] Status Read(std::uint64_t now_ns, FtSample& out) { return DoRead(now_ns, out); }

 private:
  virtual Status DoRead(std::uint64_t now_ns, FtSample& out) = 0;

 protected:
  // Not deleted through the interface (nothing is heap-allocated): no virtual destructor,
  // so no deleting destructor pulling operator delete into a firmware image.
  ~FtSensor() = default;
};

}  // namespace tactus::hal
