// A CAN bus reached through a datagram port (common/can_datagram.h: one frame per
// datagram), for a board behind a CAN-to-Ethernet gateway or the loopback rig's simulated
// ATI board. The tunnel has no controller of its own, so its state stays kActive; frames
// flagged as error frames are counted (error_frames) and never returned as data, and
// datagrams that do not decode are counted as malformed. Heap-free; builds for the M7.
#pragma once

#include <cstdint>

#include "hal/can_bus.h"
#include "hal/datagram_port.h"

namespace tactus::hal {

class DatagramCanBus final : public CanBus {
 public:
  explicit DatagramCanBus(DatagramPort& port) : port_(port) {}
  std::uint32_t malformed() const { return malformed_; }

 private:
  Status DoSend(const CanFrame& frame) override;
  Status DoReceive(CanFrame& frame) override;
  CanBusState DoState() const override { return CanBusState::kActive; }
  const CanBusCounters& DoCounters() const override { return counters_; }

  DatagramPort& port_;
  CanBusCounters counters_;
  std::uint32_t malformed_ = 0;
};

}  // namespace tactus::hal
