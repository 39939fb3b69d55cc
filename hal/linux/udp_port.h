// UDP as an hal::DatagramPort: non-blocking, bound to loopback unless told otherwise, and
// taking datagrams only from allowed peers (the configured peer by default); others are
// dropped and counted (DatagramCounters::rejected). IPv4.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "hal/datagram_port.h"

namespace tactus::hal {

struct UdpConfig {
  std::string bind_address = "127.0.0.1";  // "0.0.0.0" to listen on every interface
  std::uint16_t bind_port = 0;             // 0: any free port (see UdpPort::local_port)
  std::string peer_address = "127.0.0.1";  // where Send goes
  std::uint16_t peer_port = 0;             // 0: reply to the last allowed sender
  // Sources Receive accepts, besides the peer itself: up to four IPv4 addresses (any port).
  // With no peer port, the peer's address (any port) is allowed.
  std::array<std::string, 4> allow{};
};

class UdpPort final : public DatagramPort {
 public:
  UdpPort() = default;
  UdpPort(const UdpPort&) = delete;
  UdpPort& operator=(const UdpPort&) = delete;
  ~UdpPort();

  // "" on success, else what went wrong ("cannot bind 127.0.0.1:10000: Address in use").
  std::string Open(const UdpConfig& config);
  void Close();
  bool is_open() const { return fd_ >= 0; }
  std::uint16_t local_port() const { return local_port_; }
  int fd() const { return fd_; }  // for poll(): readable when a datagram waits

 private:
  Status DoSend(const std::uint8_t* data, std::size_t length) override;
  Status DoReceive(std::uint8_t* data, std::size_t capacity, std::size_t& length) override;
  const DatagramCounters& DoCounters() const override { return counters_; }

  int fd_ = -1;
  std::uint16_t local_port_ = 0;
  std::uint32_t peer_ip_ = 0;  // network byte order
  std::uint16_t peer_port_ = 0;
  std::array<std::uint32_t, 4> allow_{};
  std::size_t allow_count_ = 0;
  std::uint32_t reply_ip_ = 0;
  std::uint16_t reply_port_ = 0;
  DatagramCounters counters_;
};

}  // namespace tactus::hal
