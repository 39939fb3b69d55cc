// Status codes and Result<T>: recoverable errors are returned values, never exceptions.
#pragma once

#include <cstdint>

namespace tactus {

enum class Status : std::uint8_t {
  kOk = 0,
  kInvalidArgument,      // a parameter is out of its documented range
  kNotFinite,            // NaN or Inf in an input
  kForceTooSmall,        // |F| below what the solver can use
  kSaturated,            // a sensor axis at or beyond its range
  kOffTip,               // the line of action misses the fingertip (e.g. a shaft contact)
  kOutsideFrictionCone,  // the force is tilted beyond the configured friction cone
  kInconsistent,         // the wrench does not fit a single tip contact (residual test)
  kIllPosed,             // the data cannot determine the unknowns (e.g. calibration poses)
  kNotEnoughData,        // fewer samples or poses than the estimate needs
  kBusy,                 // an operation is still collecting data
  kUnreachable,          // a target outside the arm's reach
  kJointLimit,           // reachable, but only outside the joint limits
  kSingular,             // at or near a kinematic singularity
  kCorrupt,              // a malformed message: framing, version, length or checksum
  kOffline,              // a device, link or bus that does not answer or is off (bus-off)
};

// A stable, human-readable name for logs and telemetry ("ok", "off_tip", ...).
const char* StatusName(Status status);

// A value with the status that produced it. The value is always initialised, so a
// caller that ignores a failure still reads finite defaults, never garbage.
template <typename T>
class [[nodiscard]] Result {
 public:
  constexpr Result(const T& value) : value_(value), status_(Status::kOk) {}  // NOLINT
  constexpr Result(Status status, const T& fallback = T{}) : value_(fallback), status_(status) {}

  constexpr bool ok() const { return status_ == Status::kOk; }
  constexpr Status status() const { return status_; }
  constexpr const T& value() const { return value_; }
  constexpr T& value() { return value_; }

 private:
  T value_;
  Status status_;
};

}  // namespace tactus
