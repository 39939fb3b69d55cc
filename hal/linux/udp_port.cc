#include "hal/linux/udp_port.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace tactus::hal {
namespace {

bool ParseIp(const std::string& text, std::uint32_t& ip) {
  in_addr a{};
  if (inet_pton(AF_INET, text.c_str(), &a) != 1) return false;
  ip = a.s_addr;
  return true;
}

std::string Where(const std::string& address, std::uint16_t port) {
  std::string s = address;
  s += ':';
  s += std::to_string(port);
  return s;
}

}  // namespace

UdpPort::~UdpPort() { Close(); }

void UdpPort::Close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

std::string UdpPort::Open(const UdpConfig& config) {
  Close();
  std::uint32_t bind_ip = 0;
  if (!ParseIp(config.bind_address, bind_ip)) {
    return "not an IPv4 address: '" + config.bind_address + "'";
  }
  if (!ParseIp(config.peer_address, peer_ip_)) {
    return "not an IPv4 address: '" + config.peer_address + "'";
  }
  peer_port_ = config.peer_port;
  allow_count_ = 0;
  allow_[allow_count_++] = peer_ip_;
  for (const std::string& a : config.allow) {
    if (a.empty()) continue;
    std::uint32_t ip = 0;
    if (!ParseIp(a, ip)) return "not an IPv4 address in the allow-list: '" + a + "'";
    if (allow_count_ == allow_.size()) return "the allow-list holds at most 3 more addresses";
    allow_[allow_count_++] = ip;
  }
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) return std::string("cannot open a UDP socket: ") + std::strerror(errno);
  sockaddr_in local{};
  local.sin_family = AF_INET;
  local.sin_addr.s_addr = bind_ip;
  local.sin_port = htons(config.bind_port);
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&local), sizeof local) != 0) {
    const int e = errno;
    Close();
    return "cannot bind " + Where(config.bind_address, config.bind_port) + ": " + std::strerror(e);
  }
  socklen_t len = sizeof local;
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&local), &len);
  local_port_ = ntohs(local.sin_port);
  reply_ip_ = 0;
  reply_port_ = 0;
  return "";
}

Status UdpPort::DoSend(const std::uint8_t* data, std::size_t length) {
  if (fd_ < 0) return Status::kOffline;
  sockaddr_in to{};
  to.sin_family = AF_INET;
  if (peer_port_ != 0) {
    to.sin_addr.s_addr = peer_ip_;
    to.sin_port = htons(peer_port_);
  } else if (reply_port_ != 0) {
    to.sin_addr.s_addr = reply_ip_;
    to.sin_port = reply_port_;
  } else {
    return Status::kBusy;  // nobody to reply to yet
  }
  const ssize_t n =
      ::sendto(fd_, data, length, 0, reinterpret_cast<const sockaddr*>(&to), sizeof to);
  if (n == static_cast<ssize_t>(length)) {
    ++counters_.sent;
    return Status::kOk;
  }
  if (n < 0 && errno == EMSGSIZE) return Status::kInvalidArgument;
  ++counters_.send_busy;  // EAGAIN, ENOBUFS, or a refused port (ECONNREFUSED): dropped
  return Status::kBusy;
}

Status UdpPort::DoReceive(std::uint8_t* data, std::size_t capacity, std::size_t& length) {
  if (fd_ < 0) return Status::kOffline;
  for (;;) {
    sockaddr_in from{};
    socklen_t from_len = sizeof from;
    const ssize_t n =
        ::recvfrom(fd_, data, capacity, MSG_TRUNC, reinterpret_cast<sockaddr*>(&from), &from_len);
    if (n < 0) return Status::kBusy;  // EAGAIN: none waiting (or a transient error)
    bool allowed = false;
    for (std::size_t i = 0; i < allow_count_; ++i) allowed |= from.sin_addr.s_addr == allow_[i];
    if (peer_port_ != 0 && from.sin_addr.s_addr == peer_ip_ && from.sin_port != htons(peer_port_)) {
      // The peer's address but another port: only if that address is allowed separately.
      allowed = false;
      for (std::size_t i = 1; i < allow_count_; ++i) allowed |= from.sin_addr.s_addr == allow_[i];
    }
    if (!allowed) {
      ++counters_.rejected;
      continue;
    }
    if (static_cast<std::size_t>(n) > capacity) {
      ++counters_.truncated;
      continue;
    }
    reply_ip_ = from.sin_addr.s_addr;
    reply_port_ = from.sin_port;
    length = static_cast<std::size_t>(n);
    ++counters_.received;
    return Status::kOk;
  }
}

}  // namespace tactus::hal
