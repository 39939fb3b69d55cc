#include "hal/linux/can_link.h"

#include <linux/can/netlink.h>
#include <linux/if_link.h>
#include <linux/netlink.h>
#include <linux/rtnetlink.h>
#include <net/if.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace tactus::hal {
namespace {

constexpr std::size_t kAlign = 4;  // netlink and rtattr alignment
constexpr std::size_t kAttrHeader = 4;

std::size_t Aligned(std::size_t n) { return (n + kAlign - 1) & ~(kAlign - 1); }

template <typename T>
T Read(const std::uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

// Calls visit(type, payload, payload_length) for each attribute in [data, data + length);
// false if one runs past the end or a visit returns false.
template <typename Visit>
bool ForEachAttribute(const std::uint8_t* data, std::size_t length, Visit visit) {
  std::size_t at = 0;
  while (at + kAttrHeader <= length) {
    const auto len = Read<std::uint16_t>(data + at);
    const auto type =
        static_cast<std::uint16_t>(Read<std::uint16_t>(data + at + 2) & NLA_TYPE_MASK);
    if (len < kAttrHeader || at + len > length) return false;
    if (!visit(type, data + at + kAttrHeader, len - kAttrHeader)) return false;
    at += Aligned(len);
  }
  return true;
}

// IFLA_INFO_DATA of a CAN interface: its bit timing.
bool ParseCanData(const std::uint8_t* data, std::size_t length, CanLinkInfo& out) {
  return ForEachAttribute(data, length,
                          [&](std::uint16_t type, const std::uint8_t* p, std::size_t n) {
                            if (type != IFLA_CAN_BITTIMING) return true;
                            if (n < sizeof(can_bittiming)) return false;
                            out.bitrate = Read<std::uint32_t>(p + offsetof(can_bittiming, bitrate));
                            out.has_bitrate = true;
                            return true;
                          });
}

// IFLA_LINKINFO: the kind, and the kind's data.
bool ParseLinkInfo(const std::uint8_t* data, std::size_t length, CanLinkInfo& out) {
  return ForEachAttribute(data, length,
                          [&](std::uint16_t type, const std::uint8_t* p, std::size_t n) {
                            if (type == IFLA_INFO_KIND) {
                              const auto* text = reinterpret_cast<const char*>(p);
                              out.kind.assign(text, strnlen(text, n));
                              return true;
                            }
                            if (type == IFLA_INFO_DATA) return ParseCanData(p, n, out);
                            return true;
                          });
}

}  // namespace

bool ParseCanLinkReply(const std::uint8_t* data, std::size_t length, CanLinkInfo& out) {
  out = CanLinkInfo{};
  if (data == nullptr || length < sizeof(nlmsghdr)) return false;
  const auto total = Read<std::uint32_t>(data);
  const auto type = Read<std::uint16_t>(data + 4);
  const std::size_t info_at = Aligned(sizeof(nlmsghdr));
  const std::size_t attrs_at = info_at + Aligned(sizeof(ifinfomsg));
  if (total > length || total < attrs_at || type != RTM_NEWLINK) return false;
  const auto flags = Read<std::uint32_t>(data + info_at + offsetof(ifinfomsg, ifi_flags));
  out.up = (flags & IFF_UP) != 0;
  return ForEachAttribute(data + attrs_at, total - attrs_at,
                          [&](std::uint16_t t, const std::uint8_t* p, std::size_t n) {
                            return t != IFLA_LINKINFO || ParseLinkInfo(p, n, out);
                          });
}

std::string ReadCanLink(const std::string& interface, CanLinkInfo& out) {
  const unsigned index = ::if_nametoindex(interface.c_str());
  if (index == 0) return "no network interface '" + interface + "' (ip link show)";
  const int fd = ::socket(AF_NETLINK, SOCK_RAW | SOCK_CLOEXEC, NETLINK_ROUTE);
  if (fd < 0) return std::string("cannot open a netlink socket: ") + std::strerror(errno);
  struct {
    nlmsghdr header;
    ifinfomsg info;
  } request{};
  request.header.nlmsg_len = sizeof request;
  request.header.nlmsg_type = RTM_GETLINK;
  request.header.nlmsg_flags = NLM_F_REQUEST;
  request.header.nlmsg_seq = 1;
  request.info.ifi_family = AF_UNSPEC;
  request.info.ifi_index = static_cast<int>(index);
  std::string error;
  if (::send(fd, &request, sizeof request, 0) != static_cast<ssize_t>(sizeof request)) {
    error = std::string("cannot ask the kernel about '") + interface + "': " + std::strerror(errno);
  } else {
    alignas(nlmsghdr) std::uint8_t reply[16384];
    const ssize_t n = ::recv(fd, reply, sizeof reply, 0);
    if (n < 0) {
      error = std::string("no answer from the kernel about '") + interface +
              "': " + std::strerror(errno);
    } else if (!ParseCanLinkReply(reply, static_cast<std::size_t>(n), out)) {
      error = "the kernel's answer about '" + interface + "' does not parse";
    }
  }
  ::close(fd);
  return error;
}

std::string CheckCanLink(const std::string& interface, const CanLinkInfo& info,
                         std::uint32_t bitrate) {
  if (bitrate == 0) return "";
  if (info.kind != "can" && info.kind != "vcan") {
    return "'" + interface + "' is not a CAN interface (its kind: " +
           (info.kind.empty() ? std::string("none") : info.kind) + ")";
  }
  const std::string set = "ip link set " + interface + " down && ip link set " + interface +
                          " type can bitrate " + std::to_string(bitrate) + " && ip link set " +
                          interface + " up";
  if (!info.has_bitrate) {
    // A virtual bus (vcan) carries frames at no rate; a real one that reports none is down
    // and was never given one.
    if (info.kind == "vcan") return "";
    return "'" + interface + "' has no bit rate set (as root: " + set + ")";
  }
  if (info.bitrate != bitrate) {
    return "'" + interface + "' runs at " + std::to_string(info.bitrate) +
           " bit/s, the configuration wants " + std::to_string(bitrate) +
           " (devices.can_bitrate: the F/T board's rate, which tactus ati --set-bitrate sets; "
           "as it ships 250000); the interface, as root: " +
           set;
  }
  if (!info.up) return "'" + interface + "' is down (as root: ip link set " + interface + " up)";
  return "";
}

}  // namespace tactus::hal
