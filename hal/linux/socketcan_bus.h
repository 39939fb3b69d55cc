// SocketCAN (a raw AF_CAN socket on can0, vcan0, ...) as an hal::CanBus: non-blocking,
// receive filters by ID, error frames decoded into the bus state (warning, passive, bus-off,
// restarted), and a full transmit queue (ENOBUFS, the default txqueuelen of 10) reported as
// kBusy rather than blocking the control loop. docs/hardware.md has the link set-up.
#pragma once

#include <sys/types.h>
#include <unistd.h>

#include <array>
#include <cstdint>
#include <string>

#include "hal/can_bus.h"

namespace tactus::hal {

struct CanFilter {
  std::uint32_t id = 0;
  std::uint32_t mask = 0;  // SocketCAN semantics: received when (frame.id & mask) == (id & mask)
};

struct SocketCanConfig {
  std::string interface = "can0";
  // Up to 8 filters; none given: every frame. The ATI driver wants {base << 4, 0x7F0}.
  std::array<CanFilter, 8> filters{};
  std::size_t filter_count = 0;
  bool error_frames = true;  // ask for the controller's error frames (state, bus-off)
  // The bus's bit rate (bit/s): a real interface set to another one is refused at Open, with
  // the commands that set it (hal/linux/can_link.h); a virtual one passes. 0 checks nothing.
  std::uint32_t bitrate = 0;
};

// What an error frame (CAN_ERR_FLAG set) says about the bus; `state` is the new state, or
// the old one when the frame does not change it.
CanBusState ApplyCanErrorFrame(CanBusState state, std::uint32_t can_id, const std::uint8_t* data,
                               CanBusCounters& counters);

class SocketCanBus final : public CanBus {
 public:
  SocketCanBus() = default;
  SocketCanBus(const SocketCanBus&) = delete;
  SocketCanBus& operator=(const SocketCanBus&) = delete;
  ~SocketCanBus();

  // "" on success, else why not (no AF_CAN in this kernel, no such interface, ...).
  std::string Open(const SocketCanConfig& config);
  void Close();

  // The write system call, for tests: a full transmit queue (ENOBUFS) cannot be provoked on
  // vcan or on a machine without a CAN card, so a test hands the bus a descriptor it owns
  // and a write that fails as the kernel would. The bus closes `fd` like its own.
  using WriteFn = ssize_t (*)(int fd, const void* data, std::size_t length);
  void UseForTest(int fd, WriteFn write);

 private:
  Status DoSend(const CanFrame& frame) override;
  Status DoReceive(CanFrame& frame) override;
  CanBusState DoState() const override { return state_; }
  const CanBusCounters& DoCounters() const override { return counters_; }

  int fd_ = -1;
  WriteFn write_ = ::write;
  CanBusState state_ = CanBusState::kActive;
  CanBusCounters counters_;
};

}  // namespace tactus::hal
