// An in-memory CAN bus with the simulated ATI board on it (hal/sim/ati_netcan_sim.h): what
// the driver sends is handled at once, the board's replies wait in the receive queue. Fault
// knobs for tests and the fault matrix: drop replies, garble them, bus-off, a full transmit
// queue. Heap-free.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "hal/can_bus.h"
#include "hal/sim/ati_netcan_sim.h"

namespace tactus::sim {

class AtiCanBus final : public hal::CanBus {
 public:
  explicit AtiCanBus(AtiNetCanSim& board) : board_(board) {}

  bool drop_replies = false;   // the board's answers are lost
  bool tx_full = false;        // every Send says kBusy
  bool garble_length = false;  // replies arrive one byte short
  // The interface's bit rate, bit/s: a board at another rate hears nothing of what is sent
  // and sends nothing that arrives (0: rates are not modelled).
  std::uint32_t bitrate = 0;
  void SetBusOff(bool off);

 private:
  Status DoSend(const CanFrame& frame) override;
  Status DoReceive(CanFrame& frame) override;
  hal::CanBusState DoState() const override { return state_; }
  const hal::CanBusCounters& DoCounters() const override { return counters_; }

  AtiNetCanSim& board_;
  hal::CanBusState state_ = hal::CanBusState::kActive;
  hal::CanBusCounters counters_;
  static constexpr std::size_t kQueue = 32;
  std::array<CanFrame, kQueue> rx_{};
  std::size_t head_ = 0, size_ = 0;
};

}  // namespace tactus::sim
