// A DatagramPort on a Unix-domain datagram socket (AF_UNIX, SOCK_DGRAM): the host link
// between tactus and tactus-fw on one machine without the network stack (docs/host_link.md).
// Each end binds its own path; datagrams go to the peer's path, and only datagrams from it
// are taken (others are counted as rejected). Datagram boundaries are kept, as on UDP; the
// socket file's permissions decide who may write to it. Non-blocking.
#pragma once

#include <string>

#include "hal/datagram_port.h"

namespace tactus::hal {

struct UnixPortConfig {
  std::string path;       // this end's socket file (made; a stale socket there is replaced)
  std::string peer_path;  // the other end's
};

class UnixPort final : public DatagramPort {
 public:
  UnixPort() = default;
  UnixPort(const UnixPort&) = delete;
  UnixPort& operator=(const UnixPort&) = delete;
  ~UnixPort();

  // "" on success, else what went wrong (a path too long for a socket address, a file at
  // the path that is not a socket, a refused bind).
  std::string Open(const UnixPortConfig& config);
  // Closes the socket and removes its file.
  void Close();
  int fd() const { return fd_; }  // for poll(): readable when a datagram waits

 private:
  Status DoSend(const std::uint8_t* data, std::size_t length) override;
  Status DoReceive(std::uint8_t* data, std::size_t capacity, std::size_t& length) override;
  const DatagramCounters& DoCounters() const override { return counters_; }

  int fd_ = -1;
  std::string path_, peer_path_;
  DatagramCounters counters_;
};

}  // namespace tactus::hal
