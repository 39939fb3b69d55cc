// A CAN bus as drivers see it: non-blocking send and receive of classic frames, and the
// controller's state. SocketCAN on Linux (hal/linux/socketcan_bus.h), an in-memory bus
// in tests and the simulation (hal/sim/can_loopback.h), the board's FDCAN on the
// co-processor.
#pragma once

#include <cstdint>

#include "common/can_frame.h"
#include "common/status.h"

namespace tactus::hal {

enum class CanBusState : std::uint8_t {
  kActive,   // error-active: normal
  kWarning,  // error counters past 96
  kPassive,  // error-passive: past 127
  kBusOff,   // the controller left the bus: nothing is sent until it restarts
};

struct CanBusCounters {
  std::uint32_t sent = 0;
  std::uint32_t received = 0;
  std::uint32_t tx_busy = 0;       // sends refused because the transmit queue was full
  std::uint32_t error_frames = 0;  // error frames seen (any class)
  std::uint32_t bus_off = 0;       // times the bus went off
  std::uint32_t restarts = 0;      // times it came back
};

class CanBus {
 public:
  // kOk: queued for transmission; kBusy: the transmit queue is full, try again next
  // cycle (SocketCAN's ENOBUFS); kOffline: bus-off; kInvalidArgument: len > 8.
  [[nodiscard]] Status Send(const CanFrame& frame) { return DoSend(frame); }
  // kOk with a frame; kBusy when none is waiting. Error frames are consumed here (they
  // update State() and the counters) and never returned as data.
  [[nodiscard]] Status Receive(CanFrame& frame) { return DoReceive(frame); }
  CanBusState State() const { return DoState(); }
  const CanBusCounters& Counters() const { return DoCounters(); }

 private:
  virtual Status DoSend(const CanFrame& frame) = 0;
  virtual Status DoReceive(CanFrame& frame) = 0;
  virtual CanBusState DoState() const = 0;
  virtual const CanBusCounters& DoCounters() const = 0;

 protected:
  ~CanBus() = default;  // never deleted through the interface (see hal/clock.h)
};

}  // namespace tactus::hal
