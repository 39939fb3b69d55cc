#include "hal/linux/socketcan_bus.h"

#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "hal/linux/can_link.h"

namespace tactus::hal {

CanBusState ApplyCanErrorFrame(CanBusState state, std::uint32_t can_id, const std::uint8_t* data,
                               CanBusCounters& counters) {
  ++counters.error_frames;
  if ((can_id & CAN_ERR_BUSOFF) != 0) {
    if (state != CanBusState::kBusOff) ++counters.bus_off;
    return CanBusState::kBusOff;
  }
  if ((can_id & CAN_ERR_RESTARTED) != 0) {
    if (state == CanBusState::kBusOff) ++counters.restarts;
    return CanBusState::kActive;
  }
  if ((can_id & CAN_ERR_CRTL) != 0) {
    const std::uint8_t c = data[1];
    if ((c & (CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_PASSIVE)) != 0)
      return CanBusState::kPassive;
    if ((c & (CAN_ERR_CRTL_RX_WARNING | CAN_ERR_CRTL_TX_WARNING)) != 0)
      return CanBusState::kWarning;
    if ((c & CAN_ERR_CRTL_ACTIVE) != 0) return CanBusState::kActive;
  }
  return state;
}

SocketCanBus::~SocketCanBus() { Close(); }

void SocketCanBus::Close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

std::string SocketCanBus::Open(const SocketCanConfig& config) {
  Close();
  if (config.filter_count > config.filters.size()) return "at most 8 CAN filters";
  fd_ = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (fd_ < 0) {
    const int e = errno;
    if (e == EAFNOSUPPORT) {
      return "this kernel has no SocketCAN (AF_CAN): load it with 'modprobe can-raw'";
    }
    return std::string("cannot open a CAN socket: ") + std::strerror(e);
  }
  const unsigned index = ::if_nametoindex(config.interface.c_str());
  if (index == 0) {
    Close();
    return "no CAN interface '" + config.interface + "' (ip link show)";
  }
  if (config.bitrate > 0) {
    CanLinkInfo link;
    std::string problem = ReadCanLink(config.interface, link);
    if (problem.empty()) problem = CheckCanLink(config.interface, link, config.bitrate);
    if (!problem.empty()) {
      Close();
      return problem;
    }
  }
  if (config.filter_count > 0) {
    can_filter f[8];
    for (std::size_t i = 0; i < config.filter_count; ++i) {
      f[i].can_id = config.filters[i].id;
      f[i].can_mask = config.filters[i].mask;
    }
    ::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, f,
                 static_cast<socklen_t>(sizeof(can_filter) * config.filter_count));
  }
  if (config.error_frames) {
    const can_err_mask_t mask = CAN_ERR_BUSOFF | CAN_ERR_RESTARTED | CAN_ERR_CRTL |
                                CAN_ERR_TX_TIMEOUT | CAN_ERR_PROT | CAN_ERR_TRX | CAN_ERR_ACK |
                                CAN_ERR_BUSERROR;
    ::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &mask, sizeof mask);
  }
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = static_cast<int>(index);
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
    const int e = errno;
    Close();
    return "cannot bind to '" + config.interface + "': " + std::strerror(e);
  }
  state_ = CanBusState::kActive;
  return "";
}

void SocketCanBus::UseForTest(int fd, WriteFn write) {
  Close();
  fd_ = fd;
  write_ = write;
  state_ = CanBusState::kActive;
}

Status SocketCanBus::DoSend(const CanFrame& frame) {
  if (frame.len > 8) return Status::kInvalidArgument;
  if (fd_ < 0 || state_ == CanBusState::kBusOff) return Status::kOffline;
  can_frame f{};
  f.can_id = frame.id;
  f.len = frame.len;
  std::memcpy(f.data, frame.data.data(), 8);
  const ssize_t n = write_(fd_, &f, sizeof f);
  if (n == static_cast<ssize_t>(sizeof f)) {
    ++counters_.sent;
    return Status::kOk;
  }
  if (n < 0 && errno == ENETDOWN) return Status::kOffline;
  ++counters_.tx_busy;  // ENOBUFS / EAGAIN: the queue is full; the caller retries
  return Status::kBusy;
}

Status SocketCanBus::DoReceive(CanFrame& frame) {
  if (fd_ < 0) return Status::kOffline;
  for (;;) {
    can_frame f{};
    const ssize_t n = ::read(fd_, &f, sizeof f);
    if (n != static_cast<ssize_t>(sizeof f)) return Status::kBusy;
    if ((f.can_id & CAN_ERR_FLAG) != 0) {
      state_ = ApplyCanErrorFrame(state_, f.can_id, f.data, counters_);
      continue;
    }
    if (state_ == CanBusState::kBusOff) {
      ++counters_.restarts;  // a data frame means the controller is back on the bus
      state_ = CanBusState::kActive;
    }
    frame.id = f.can_id & (CAN_EFF_FLAG | CAN_EFF_MASK);
    frame.len = f.len > 8 ? std::uint8_t{8} : f.len;
    std::memcpy(frame.data.data(), f.data, 8);
    ++counters_.received;
    return Status::kOk;
  }
}

}  // namespace tactus::hal
