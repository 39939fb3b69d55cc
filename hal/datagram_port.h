// A datagram port: whole messages to and from one configured peer, non-blocking. UDP on
// Linux (hal/linux/udp_port.h), an in-memory pair in tests and the simulation, the board's
// Ethernet on the co-processor. Datagrams from anyone but the allowed peers are dropped by
// the backend and counted, never returned.
#pragma once

#include <cstddef>
#include <cstdint>

#include "common/status.h"

namespace tactus::hal {

struct DatagramCounters {
  std::uint32_t sent = 0;
  std::uint32_t received = 0;
  std::uint32_t send_busy = 0;  // sends refused: the socket's buffer was full
  std::uint32_t rejected = 0;   // from a peer not on the allow-list
  std::uint32_t truncated = 0;  // longer than the caller's buffer (dropped)
};

class DatagramPort {
 public:
  // kOk, kBusy (would block: dropped, counted), kInvalidArgument (too long for the port).
  [[nodiscard]] Status Send(const std::uint8_t* data, std::size_t length) {
    return DoSend(data, length);
  }
  // kOk with one datagram of `length` bytes; kBusy when none is waiting. A datagram
  // longer than `capacity` is dropped and counted.
  [[nodiscard]] Status Receive(std::uint8_t* data, std::size_t capacity, std::size_t& length) {
    return DoReceive(data, capacity, length);
  }
  const DatagramCounters& Counters() const { return DoCounters(); }

 private:
  virtual Status DoSend(const std::uint8_t* data, std::size_t length) = 0;
  virtual Status DoReceive(std::uint8_t* data, std::size_t capacity, std::size_t& length) = 0;
  virtual const DatagramCounters& DoCounters() const = 0;

 protected:
  ~DatagramPort() = default;
};

}  // namespace tactus::hal
