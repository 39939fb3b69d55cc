// The host link over a serial line (or any byte stream: a pty, a USB CDC device) as an
// hal::DatagramPort: each Send writes one host-link frame's bytes, each Receive returns one
// whole frame, re-framed from the byte stream by the link's decoder (common/host_link.h),
// so tactus-fw's node runs unchanged over UDP or a UART. Raw mode (termios: no echo, no
// line discipline, 8N1), non-blocking. Bytes that are not part of a good frame are counted
// as `rejected` (the decoder's resynchronisation).
#pragma once

#include <cstdint>
#include <string>

#include "common/host_link.h"
#include "hal/datagram_port.h"

namespace tactus::hal {

struct SerialConfig {
  std::string device = "/dev/ttyUSB0";
  std::uint32_t baud = 921600;  // 9600 .. 4000000, one of the standard rates
};

class SerialPort final : public DatagramPort {
 public:
  SerialPort() = default;
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;
  ~SerialPort();

  // "" on success, else what went wrong ("cannot open /dev/ttyUSB0: No such file ...").
  std::string Open(const SerialConfig& config);
  // Takes an open file descriptor (a pty's end, a socket) in raw mode as it is; the port
  // owns it from now on.
  void Adopt(int fd);
  void Close();
  int fd() const { return fd_; }

 private:
  Status DoSend(const std::uint8_t* data, std::size_t length) override;
  Status DoReceive(std::uint8_t* data, std::size_t capacity, std::size_t& length) override;
  const DatagramCounters& DoCounters() const override { return counters_; }

  int fd_ = -1;
  link::FrameDecoder decoder_;
  std::uint32_t corrupt_seen_ = 0, skipped_seen_ = 0;
  DatagramCounters counters_;
};

}  // namespace tactus::hal
