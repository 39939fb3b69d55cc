#include "hal/linux/unix_port.h"

#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace tactus::hal {
namespace {

bool Address(const std::string& path, sockaddr_un& out) {
  out = sockaddr_un{};
  out.sun_family = AF_UNIX;
  if (path.empty() || path.size() >= sizeof out.sun_path) return false;
  std::memcpy(out.sun_path, path.c_str(), path.size() + 1);
  return true;
}

}  // namespace

UnixPort::~UnixPort() { Close(); }

void UnixPort::Close() {
  if (fd_ >= 0) {
    ::close(fd_);
    ::unlink(path_.c_str());
  }
  fd_ = -1;
}

std::string UnixPort::Open(const UnixPortConfig& config) {
  Close();
  sockaddr_un local{}, peer{};
  if (!Address(config.path, local) || !Address(config.peer_path, peer)) {
    return "a Unix socket path is 1 to " + std::to_string(sizeof local.sun_path - 1) +
           " characters: '" + (Address(config.path, local) ? config.peer_path : config.path) + "'";
  }
  struct stat st {};
  if (::lstat(config.path.c_str(), &st) == 0) {
    if (!S_ISSOCK(st.st_mode))
      return "'" + config.path + "' exists and is not a socket: not replaced";
    ::unlink(config.path.c_str());  // a stale socket from an earlier run
  }
  fd_ = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) return std::string("cannot open a Unix socket: ") + std::strerror(errno);
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&local), sizeof local) != 0) {
    const int e = errno;
    ::close(fd_);
    fd_ = -1;
    return "cannot bind '" + config.path + "': " + std::strerror(e);
  }
  path_ = config.path;
  peer_path_ = config.peer_path;
  return "";
}

Status UnixPort::DoSend(const std::uint8_t* data, std::size_t length) {
  if (fd_ < 0) return Status::kOffline;
  sockaddr_un to{};
  Address(peer_path_, to);
  const ssize_t n =
      ::sendto(fd_, data, length, 0, reinterpret_cast<const sockaddr*>(&to), sizeof to);
  if (n == static_cast<ssize_t>(length)) {
    ++counters_.sent;
    return Status::kOk;
  }
  if (n < 0 && errno == EMSGSIZE) return Status::kInvalidArgument;
  ++counters_.send_busy;  // EAGAIN (the peer's queue full), or no peer bound yet: dropped
  return Status::kBusy;
}

Status UnixPort::DoReceive(std::uint8_t* data, std::size_t capacity, std::size_t& length) {
  if (fd_ < 0) return Status::kOffline;
  for (;;) {
    sockaddr_un from{};
    socklen_t from_len = sizeof from;
    const ssize_t n =
        ::recvfrom(fd_, data, capacity, MSG_TRUNC, reinterpret_cast<sockaddr*>(&from), &from_len);
    if (n < 0) return Status::kBusy;  // EAGAIN: none waiting
    const std::size_t name_len =
        from_len > offsetof(sockaddr_un, sun_path) ? from_len - offsetof(sockaddr_un, sun_path) : 0;
    const std::string sender(from.sun_path, strnlen(from.sun_path, name_len));
    if (sender != peer_path_) {
      ++counters_.rejected;
      continue;
    }
    if (static_cast<std::size_t>(n) > capacity) {
      ++counters_.truncated;
      continue;
    }
    length = static_cast<std::size_t>(n);
    ++counters_.received;
    return Status::kOk;
  }
}

}  // namespace tactus::hal
