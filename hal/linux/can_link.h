// What a CAN interface is set to, read from the kernel over rtnetlink (RTM_GETLINK): its
// kind (can, vcan, ...), whether it is up, and a real controller's bit rate (a virtual one
// has none). Reading needs no privilege; setting the rate does (`ip link set can0 type can
// bitrate 250000`), so tactus only reads and says what to run (docs/hardware.md).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace tactus::hal {

struct CanLinkInfo {
  std::string kind;           // IFLA_INFO_KIND: "can", "vcan", ...; "" for none (lo, eth0)
  bool up = false;            // IFF_UP
  bool has_bitrate = false;   // a real controller's bit timing was reported
  std::uint32_t bitrate = 0;  // bit/s
};

// Parses one RTM_NEWLINK reply (its netlink header first). false for anything else (an
// error reply, a truncated or malformed message).
bool ParseCanLinkReply(const std::uint8_t* data, std::size_t length, CanLinkInfo& out);

// Asks the kernel about `interface`: "" and `out` filled, else why not.
std::string ReadCanLink(const std::string& interface, CanLinkInfo& out);

// "" when `interface` (as `info` describes it) can carry a bus at `bitrate` bit/s; else one
// line saying what is wrong and the commands that set it right. A virtual interface (no bit
// timing) passes whatever the rate; `bitrate` 0 checks nothing.
std::string CheckCanLink(const std::string& interface, const CanLinkInfo& info,
                         std::uint32_t bitrate);

}  // namespace tactus::hal
